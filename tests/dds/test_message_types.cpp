// The generated types have ROS 2's DDS names and ROS 2's wire layout (checked against CDR bytes
// written out by hand from the CDR rules, not against the generator's own output).
#include "dds_test_support.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <tuple>

namespace sonoservo::test {
namespace {

using Bytes = std::vector<uint8_t>;

template <class T>
Bytes serialize(const T& message) {
  auto support = runtime::messageType<T>().createTypeSupport();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support->getSerializedSizeProvider(const_cast<T*>(&message))());
  EXPECT_TRUE(support->serialize(const_cast<T*>(&message), &payload));
  return Bytes(payload.data, payload.data + payload.length);
}

void appendU32(Bytes& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void appendDouble(Bytes& b, double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, 8);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<uint8_t>(bits >> (8 * i)));
}
void appendString(Bytes& b, const std::string& s) {
  appendU32(b, static_cast<uint32_t>(s.size() + 1));
  b.insert(b.end(), s.begin(), s.end());
  b.push_back(0);
}
void alignTo(Bytes& b, size_t n) {
  while ((b.size() - 4) % n) b.push_back(0);
}  // CDR aligns after the 4-byte encapsulation
const Bytes kEncapsulationCdrLe = {0x00, 0x01, 0x00, 0x00};

TEST(MessageTypes, DdsTypeNamesFollowTheRos2Rule) {
  const std::regex ros2Name(R"([a-z_]+::msg::dds_::[A-Z][A-Za-z0-9]*_)");
  std::apply(
      [&](auto... messages) {
        auto check = [&](auto message) {
          using T = decltype(message);
          const auto& type = runtime::messageType<T>();
          EXPECT_TRUE(std::regex_match(type.ddsTypeName, ros2Name)) << type.ddsTypeName;
          EXPECT_EQ(type.createTypeSupport()->getName(), type.ddsTypeName) << "fastddsgen registers another name";
        };
        (check(messages), ...);
      },
      runtime::AllMessages{});
}

TEST(MessageTypes, HeaderHasTheRos2WireLayout) {
  stdm::Header_ header;
  header.stamp().sec(-2);
  header.stamp().nanosec(500);
  header.frame_id("probe");
  Bytes expected = kEncapsulationCdrLe;
  appendU32(expected, static_cast<uint32_t>(-2));  // int32 sec
  appendU32(expected, 500);                        // uint32 nanosec
  appendString(expected, "probe");                 // string frame_id
  EXPECT_EQ(serialize(header), expected);
}

TEST(MessageTypes, ImageHasTheRos2WireLayout) {
  sm::Image_ image;
  image.header().stamp().sec(1);
  image.header().frame_id("p");
  image.height(2);
  image.width(3);
  image.encoding("mono8");
  image.is_bigendian(0);
  image.step(3);
  image.data({1, 2, 3, 4, 5, 6});
  Bytes expected = kEncapsulationCdrLe;
  appendU32(expected, 1);
  appendU32(expected, 0);
  appendString(expected, "p");
  alignTo(expected, 4);
  appendU32(expected, 2);
  appendU32(expected, 3);
  appendString(expected, "mono8");
  expected.push_back(0);  // uint8 is_bigendian
  alignTo(expected, 4);
  appendU32(expected, 3);  // uint32 step
  appendU32(expected, 6);
  for (uint8_t v = 1; v <= 6; ++v) expected.push_back(v);
  EXPECT_EQ(serialize(image), expected);
}

TEST(MessageTypes, TwistStampedHasTheRos2WireLayout) {
  gm::TwistStamped_ twist;
  twist.header().frame_id("");
  twist.twist().linear().x(0.5);
  twist.twist().angular().z(-0.25);
  Bytes expected = kEncapsulationCdrLe;
  appendU32(expected, 0);
  appendU32(expected, 0);
  appendString(expected, "");
  alignTo(expected, 8);
  for (double v : {0.5, 0.0, 0.0, 0.0, 0.0, -0.25}) appendDouble(expected, v);
  EXPECT_EQ(serialize(twist), expected);
}

// Received bytes are decoded through the runtime's BoundedPubSubType (message_type.hpp). Found by
// fuzz_cdr_*: a payload whose encapsulation byte is not 0 made the generated deserialize() throw
// BadParamException through the DDS listener (the container terminated).
Bytes garbageEncapsulation() { return Bytes{0x23, 0x00, 0x01, 0x00, 0x00, 0x00, 0xf1, 0x53}; }

bool decode(const runtime::MessageType& type, Bytes bytes, void* sample) {
  auto support = type.createTypeSupport();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<uint32_t>(bytes.size());
  return support->deserialize(&payload, sample);
}

TEST(MessageTypes, MalformedPayloadsAreRefusedNotThrown) {
  geometry_msgs::msg::dds_::PoseStamped_ pose;
  EXPECT_FALSE(decode(runtime::messageType<geometry_msgs::msg::dds_::PoseStamped_>(), garbageEncapsulation(), &pose));
  sonoservo_msgs::msg::dds_::Contour_ contour;
  Bytes truncated = serialize(contour);
  truncated.resize(truncated.size() / 2);
  EXPECT_FALSE(decode(runtime::messageType<sonoservo_msgs::msg::dds_::Contour_>(), truncated, &contour));
  // A sequence length far beyond the bytes present: refused before any resize.
  contour.section_id(0xabcdef12);  // a marker: `points` (u32 length) follows section_id
  Bytes claim = serialize(contour);
  const Bytes marker{0x12, 0xef, 0xcd, 0xab};
  const auto at = std::search(claim.begin(), claim.end(), marker.begin(), marker.end());
  ASSERT_NE(at, claim.end());
  for (int i = 0; i < 4; ++i) *(at + 4 + i) = 0xff;
  EXPECT_FALSE(decode(runtime::messageType<sonoservo_msgs::msg::dds_::Contour_>(), claim, &contour));
}

TEST(MessageTypes, PayloadsAboveTheTypeLimitAreRefused) {
  const auto& type = runtime::messageType<sonoservo_msgs::msg::dds_::Contour_>();
  EXPECT_EQ(type.maxPayloadBytes, runtime::kMaxPayloadBytes);
  EXPECT_EQ(runtime::messageType<sensor_msgs::msg::dds_::Image_>().maxPayloadBytes, runtime::kMaxImagePayloadBytes);
  sonoservo_msgs::msg::dds_::Contour_ contour;
  contour.points(std::vector<sonoservo_msgs::msg::dds_::Point2_>(runtime::kMaxPayloadBytes / 16 + 1));
  const Bytes big = serialize(contour);
  ASSERT_GT(big.size(), runtime::kMaxPayloadBytes);
  EXPECT_FALSE(runtime::payloadWithinLimit(type, big.size()));
  sonoservo_msgs::msg::dds_::Contour_ out;
  EXPECT_FALSE(decode(type, big, &out));
  contour.points(std::vector<sonoservo_msgs::msg::dds_::Point2_>(1000));
  EXPECT_TRUE(decode(type, serialize(contour), &out));
  EXPECT_EQ(out.points().size(), 1000u);
}

}  // namespace
}  // namespace sonoservo::test
