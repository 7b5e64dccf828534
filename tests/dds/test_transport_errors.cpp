// Bad input to the transport is a clear exception naming the problem.
#include "typed_probe.hpp"

#include <gtest/gtest.h>

namespace sonoservo::test {
namespace {

using Twist = geometry_msgs::msg::dds_::TwistStamped_;
using Image = sensor_msgs::msg::dds_::Image_;

std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "";
}

TEST(TransportErrors, BadOptionsAreRejectedBeforeDdsIsTouched) {
  EXPECT_NE(messageOf([] { runtime::parseVendor("opensplice"); }).find("opensplice"), std::string::npos);
  runtime::TransportOptions options;
  options.domain = 233;
  EXPECT_NE(messageOf([&] { runtime::makeTransport(options); }).find("domain"), std::string::npos);
  options.domain = 0;
  options.participantName.clear();
  EXPECT_THROW(runtime::makeTransport(options), std::invalid_argument);
}

TEST(TransportErrors, BadQosNamesTheField) {
  runtime::QosProfile qos = runtime::qos::stream();
  qos.depth = 0;
  EXPECT_NE(messageOf([&] { qos.validate(); }).find("depth"), std::string::npos);
  qos = runtime::qos::stream();
  qos.deadline = runtime::Nanoseconds(-1);
  EXPECT_NE(messageOf([&] { qos.validate(); }).find("deadline"), std::string::npos);
  EXPECT_THROW(runtime::qos::command(0.0), std::invalid_argument);
  EXPECT_THROW(runtime::qos::command(std::nan("")), std::invalid_argument);
  EXPECT_THROW(runtime::qosProfileByName("fastest"), std::invalid_argument);
}

class TransportErrorsPerVendor : public ::testing::TestWithParam<runtime::Vendor> {};

TEST_P(TransportErrorsPerVendor, BadTopicsAndTypeClashesAreRejected) {
  auto transport = transportFor(GetParam(), testDomain(37 + (GetParam() == runtime::Vendor::CycloneDds)), "errors");
  EXPECT_NE(messageOf([&] {
              transport->createWriter("rt/probe::image", runtime::messageType<Twist>(), runtime::qos::stream());
            }).find("invalid topic name"),
            std::string::npos);
  EXPECT_THROW(transport->createWriter("", runtime::messageType<Twist>(), runtime::qos::stream()),
               std::invalid_argument);
  runtime::QosProfile badQos = runtime::qos::stream();
  badQos.depth = -3;
  EXPECT_THROW(transport->createWriter("rt/x", runtime::messageType<Twist>(), badQos), std::invalid_argument);
  EXPECT_THROW(transport->createReader("rt/x", runtime::messageType<Twist>(), runtime::qos::stream(), {}),
               std::invalid_argument);
  auto writer = transport->createWriter("rt/probe/image", runtime::messageType<Image>(), runtime::qos::image());
  const auto clash = messageOf(
      [&] { transport->createWriter("rt/probe/image", runtime::messageType<Twist>(), runtime::qos::image()); });
  EXPECT_NE(clash.find("already carries sensor_msgs::msg::dds_::Image_"), std::string::npos) << clash;
}

INSTANTIATE_TEST_SUITE_P(Vendors, TransportErrorsPerVendor,
                         ::testing::Values(runtime::Vendor::FastDds, runtime::Vendor::CycloneDds),
                         [](const auto& info) { return std::string(runtime::vendorName(info.param)); });

}  // namespace
}  // namespace sonoservo::test
