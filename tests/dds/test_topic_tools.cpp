// topic list / hz building blocks: discovery of a graph's topics from either vendor, type lookup,
// and rate statistics (closed form on synthetic arrivals; a live stream at a known rate).
#include "typed_probe.hpp"

#include <sonoservo/runtime/message_format.hpp>
#include <sonoservo/runtime/topic_tools.hpp>

#include <gtest/gtest.h>
#include <cstdlib>
#include <fstream>
#include <future>
#include <set>
#include <thread>
#include <yaml-cpp/yaml.h>

namespace sonoservo::test {
namespace {

using namespace std::chrono_literals;
using Twist = geometry_msgs::msg::dds_::TwistStamped_;
using Image = sensor_msgs::msg::dds_::Image_;

TEST(TopicTools, RateOfEvenArrivalsIsExact) {
  std::vector<std::chrono::steady_clock::time_point> arrivals;
  const auto start = std::chrono::steady_clock::time_point{} + 1s;
  for (int i = 0; i < 11; ++i) arrivals.push_back(start + i * 2ms);  // 500 Hz
  const auto stats = runtime::rateOf(arrivals);
  EXPECT_EQ(stats.samples, 11u);
  EXPECT_NEAR(stats.rateHz, 500.0, 1e-9);
  EXPECT_NEAR(stats.meanPeriod, 0.002, 1e-12);
  EXPECT_NEAR(stats.stddevPeriod, 0.0, 1e-12);
}

TEST(TopicTools, RateOfUnevenArrivalsMatchesHandComputation) {
  const auto t0 = std::chrono::steady_clock::time_point{};
  const auto stats = runtime::rateOf({t0, t0 + 10ms, t0 + 40ms});  // periods 10 ms, 30 ms
  EXPECT_NEAR(stats.meanPeriod, 0.020, 1e-12);
  EXPECT_NEAR(stats.minPeriod, 0.010, 1e-12);
  EXPECT_NEAR(stats.maxPeriod, 0.030, 1e-12);
  EXPECT_NEAR(stats.stddevPeriod, 0.010, 1e-12);
  EXPECT_NEAR(stats.rateHz, 2 / 0.040, 1e-9);
  EXPECT_EQ(runtime::rateOf({t0}).rateHz, 0.0);
}

TEST(TopicTools, FindsEveryIdlTypeByName) {
  ASSERT_NE(runtime::findMessageType("sensor_msgs::msg::dds_::Image_"), nullptr);
  EXPECT_EQ(runtime::findMessageType("sensor_msgs::msg::dds_::Image_")->ddsTypeName, "sensor_msgs::msg::dds_::Image_");
  EXPECT_EQ(runtime::findMessageType("no::such::Type_"), nullptr);
}

TEST(TopicTools, FormatsSamplesAsYamlThatReadsBackToTheFields) {
  const auto twist = makeSample<Twist>(2);
  const YAML::Node parsed = YAML::Load(runtime::formatMessage(runtime::messageType<Twist>(), &twist));
  EXPECT_EQ(parsed["header"]["frame_id"].as<std::string>(), twist.header().frame_id());
  EXPECT_EQ(parsed["header"]["stamp"]["sec"].as<int>(), twist.header().stamp().sec());
  EXPECT_DOUBLE_EQ(parsed["twist"]["linear"]["x"].as<double>(), twist.twist().linear().x());
  EXPECT_DOUBLE_EQ(parsed["twist"]["angular"]["z"].as<double>(), twist.twist().angular().z());

  const auto image = makeImage(1, 4, 2);
  const YAML::Node imageYaml = YAML::Load(runtime::formatMessage(runtime::messageType<Image>(), &image));
  EXPECT_EQ(imageYaml["is_bigendian"].as<int>(), 0) << "uint8 printed as a character";
  EXPECT_EQ(imageYaml["data"].as<std::string>().rfind("8 bytes: " + std::to_string(image.data()[0]), 0), 0u)
      << imageYaml["data"].as<std::string>();

  const auto features = makeSample<sonoservo_msgs::msg::dds_::ServoFeatures_>(1);
  const YAML::Node f = YAML::Load(runtime::formatMessage(runtime::messageType<decltype(features)>(), &features));
  EXPECT_EQ(f["interaction_matrix"].as<std::vector<double>>(), features.interaction_matrix());
  EXPECT_EQ(f["names"].as<std::vector<std::string>>(), features.names());

  runtime::MessageType unknown{"no::such::Type_", {}};
  EXPECT_THROW(runtime::formatMessage(unknown, &twist), std::invalid_argument);
}

TEST(TopicTools, EveryMessageTypeFormatsAsOneYamlMapping) {
  // Every IDL type: the text is one YAML mapping whose top-level keys are the IDL's fields, and
  // the same sample always gives the same text (SONOSERVO_FORMAT_DUMP=<dir> writes them out).
  std::apply(
      [](auto... messages) {
        auto check = [](auto message) {
          using T = decltype(message);
          const T sample = makeSample<T>(3);
          const std::string text = runtime::formatMessage(runtime::messageType<T>(), &sample);
          const YAML::Node parsed = YAML::Load(text);
          EXPECT_TRUE(parsed.IsMap()) << runtime::messageType<T>().ddsTypeName << ":\n" << text;
          EXPECT_EQ(runtime::formatMessage(runtime::messageType<T>(), &sample), text);
          if (const char* dir = std::getenv("SONOSERVO_FORMAT_DUMP")) {
            std::ofstream(std::string(dir) + "/" + runtime::messageType<T>().ddsTypeName + ".yaml") << text;
          }
        };
        (check(messages), ...);
      },
      runtime::AllMessages{});
}

TEST(TopicTools, EchoPrintsWhatAnotherVendorPublishes) {
  const int domain = testDomain(34);
  auto graph = transportFor(runtime::Vendor::FastDds, domain, "graph");
  auto tool = transportFor(runtime::Vendor::CycloneDds, domain, "echo");
  auto writer = graph->createWriter("rt/servo/status", runtime::messageType<sonoservo_msgs::msg::dds_::ServoStatus_>(),
                                    runtime::qos::latched());
  std::mutex mutex;
  std::vector<std::string> printed;
  auto echo =
      runtime::echoTopic(*tool, "rt/servo/status", *runtime::findMessageType("sonoservo_msgs::msg::dds_::ServoStatus_"),
                         [&](const std::string& yaml) {
                           std::lock_guard l(mutex);
                           printed.push_back(yaml);
                         });
  ASSERT_TRUE(waitFor([&] { return writer->matchedReaders() == 1 && echo->matchedWriters() == 1; }));
  const auto status = makeSample<sonoservo_msgs::msg::dds_::ServoStatus_>(3);
  writer->write(&status);
  ASSERT_TRUE(waitFor([&] {
    std::lock_guard l(mutex);
    return !printed.empty();
  }));
  std::lock_guard l(mutex);
  const YAML::Node parsed = YAML::Load(printed.front());
  EXPECT_EQ(parsed["fault_reason"].as<std::string>(), "contour lost");
  EXPECT_EQ(parsed["iteration"].as<unsigned>(), status.iteration());
}

class TopicListing : public ::testing::TestWithParam<VendorPair> {};

TEST_P(TopicListing, ListsTheGraphsTopicsWithTypesAndCounts) {
  const VendorPair pair = GetParam();  // writer = graph vendor, reader = tool vendor
  const int domain = testDomain(25 + pair.index);
  auto graph = transportFor(pair.writer, domain, "graph");
  auto image = graph->createWriter("rt/probe/image", runtime::messageType<Image>(), runtime::qos::image());
  auto command = graph->createReader("rt/robot/cmd_twist", runtime::messageType<Twist>(), runtime::qos::command(),
                                     [](void*, const runtime::SampleMeta&) {});
  runtime::TransportOptions tool;
  tool.vendor = pair.reader;
  tool.domain = domain;
  tool.participantName = "topic_list";
  const auto topics = runtime::discoverTopics(tool, 3000ms);
  auto find = [&](const std::string& name) -> const runtime::DiscoveredTopic* {
    for (const auto& t : topics)
      if (t.name == name) return &t;
    return nullptr;
  };
  const auto* imageTopic = find("rt/probe/image");
  const auto* commandTopic = find("rt/robot/cmd_twist");
  ASSERT_NE(imageTopic, nullptr);
  ASSERT_NE(commandTopic, nullptr);
  EXPECT_EQ(imageTopic->typeName, "sensor_msgs::msg::dds_::Image_");
  EXPECT_EQ(imageTopic->writers, 1);
  EXPECT_EQ(imageTopic->readers, 0);
  EXPECT_EQ(commandTopic->typeName, "geometry_msgs::msg::dds_::TwistStamped_");
  EXPECT_EQ(commandTopic->readers, 1);
  for (const auto& t : topics) EXPECT_EQ(t.name.find("sertype_probe"), std::string::npos) << t.name;
}

INSTANTIATE_TEST_SUITE_P(VendorPairs, TopicListing, ::testing::ValuesIn(kVendorPairs),
                         [](const auto& info) { return pairName(info.param); });

// A tool that listens while a Cyclone graph starts sees the graph's topics and nothing else: the
// runtime's sertype lookup (cyclone_sertype_probe.hpp) must not announce any endpoint on the
// graph's domain. The Fast DDS listener records every endpoint it ever discovers, also one that is
// deleted a millisecond later (the lookup's endpoints were, until they moved to a private domain).
TEST(TopicListingAtStartUp, ShowsNothingButTheGraphWhileACycloneGraphStarts) {
  const int domain = testDomain(39);
  runtime::TransportOptions tool;
  tool.vendor = runtime::Vendor::FastDds;
  tool.domain = domain;
  tool.participantName = "topic_list";
  auto listing = std::async(std::launch::async, [&] { return runtime::discoverTopics(tool, 5000ms); });
  std::this_thread::sleep_for(1500ms);  // the tool's participant is up before the graph's
  auto graph = transportFor(runtime::Vendor::CycloneDds, domain, "graph");
  auto image = graph->createWriter("rt/probe/image", runtime::messageType<Image>(), runtime::qos::image());
  auto twist = graph->createWriter("rt/servo/cmd_twist", runtime::messageType<Twist>(), runtime::qos::command());
  auto command = graph->createReader("rt/robot/cmd_twist", runtime::messageType<Twist>(), runtime::qos::command(),
                                     [](void*, const runtime::SampleMeta&) {});
  std::set<std::string> names;
  for (const auto& t : listing.get()) names.insert(t.name);
  EXPECT_EQ(names, (std::set<std::string>{"rt/probe/image", "rt/robot/cmd_twist", "rt/servo/cmd_twist"}));
}

TEST(TopicTools, MeasuresTheRateOfALiveStream) {
  const int domain = testDomain(29);
  auto graph = transportFor(runtime::Vendor::CycloneDds, domain, "graph");
  auto tool = transportFor(runtime::Vendor::FastDds, domain, "hz");
  auto writer = graph->createWriter("rt/robot/cmd_twist", runtime::messageType<Twist>(), runtime::qos::command(100.0));
  std::atomic<bool> stop{false};
  std::thread publisher([&] {  // 100 Hz on an absolute schedule
    Twist twist;
    auto next = std::chrono::steady_clock::now();
    while (!stop) {
      next += 10ms;
      std::this_thread::sleep_until(next);
      writer->write(&twist);
    }
  });
  // Let discovery finish before measuring.
  std::this_thread::sleep_for(1500ms);
  const auto stats = runtime::measureRate(*tool, "rt/robot/cmd_twist", runtime::messageType<Twist>(), 2000ms);
  stop = true;
  publisher.join();
  ASSERT_GT(stats.samples, 50u) << "the tool's reader did not receive the stream";
  EXPECT_NEAR(stats.rateHz, 100.0, 15.0);  // loose: a loaded 2-core VM delays the sleeping publisher
}

}  // namespace
}  // namespace sonoservo::test
