// The servo and command_streamer components in containers on both vendors, driven and observed from
// a participant of the other vendor: commands equal the DDS-free core's, bad input gives a zero
// command and a fault status, the streamer holds the rate, limits acceleration and ramps to zero.
#include "../dds/typed_probe.hpp"
#include "graph_test_support.hpp"

#include <sonoservo/runtime/container.hpp>
#include <sonoservo/runtime/topic_tools.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "message_conversion.hpp"
#include "sonoservo/pipeline/settings_from_config.hpp"
#include "sonoservo/pipeline/target_capture.hpp"
#include "sonoservo/pipeline/scenario_target.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::graph_test {
namespace {

using namespace std::chrono_literals;
using runtime::Vendor;
using test::Collector;
using test::waitFor;
namespace msgs = sonoservo_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;

const std::string kScenario = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_fast.yaml";

std::string vendorLabel(Vendor v) { return v == Vendor::FastDds ? "fastdds" : "cyclonedds"; }
Vendor other(Vendor v) { return v == Vendor::FastDds ? Vendor::CycloneDds : Vendor::FastDds; }

std::unique_ptr<runtime::Container> containerWith(Vendor vendor, int domain, const std::string& type,
                                                  YAML::Node parameters) {
  runtime::TransportOptions transport;
  transport.vendor = vendor;
  transport.domain = domain;
  auto c = std::make_unique<runtime::Container>(runtime::ContainerOptions{"control", transport});
  c->load({type, type, parameters, type == "command_streamer", {}});
  c->configureAll();
  c->activateAll();
  return c;
}

msgs::NormalField_ fieldOf(const Contour& c, std::uint32_t sequence, std::chrono::system_clock::time_point stamp) {
  msgs::NormalField_ f;
  f.header().stamp(graph::toTimeMsg(stamp));
  f.header().frame_id("probe");
  f.frame_sequence(sequence);
  f.section_id(0);
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    msgs::Point2_ p;
    p.x(c.points[i].x());
    p.y(c.points[i].y());
    f.points().push_back(p);
    gm::Vector3_ n;
    n.x(c.normals[i].x());
    n.y(c.normals[i].y());
    n.z(c.normals[i].z());
    f.normals().push_back(n);
  }
  return f;
}

class ServoComponent : public ::testing::TestWithParam<Vendor> {};

TEST_P(ServoComponent, CommandsAsTheCoreAndFaultsOnBadInput) {
  const Vendor vendor = GetParam();
  const int domain = graphDomain(vendor == Vendor::FastDds ? 0 : 1);
  YAML::Node parameters;
  parameters["scenario"] = kScenario;
  parameters["frame_timeout"] = 60.0;  // frames come one by one here; the watchdog has its own test
  parameters["abandon_after_silence"] = 120.0;
  auto container = containerWith(vendor, domain, "servo", parameters);
  auto probe = test::transportFor(other(vendor), domain, "servo_probe");
  Collector<gm::TwistStamped_> commands(*probe, "rt/servo/cmd_twist", runtime::qos::stream());
  Collector<msgs::ServoStatus_> status(*probe, "rt/servo/status", runtime::qos::latched());
  Collector<msgs::ServoFeatures_> features(*probe, "rt/servo/features", runtime::qos::stream());
  auto targets =
      probe->createWriter("rt/servo/target", runtime::messageType<msgs::ServoTarget_>(), runtime::qos::latched());
  auto normals =
      probe->createWriter("rt/estimation/normals", runtime::messageType<msgs::NormalField_>(), runtime::qos::stream());
  ASSERT_TRUE(waitFor([&] {
    return normals->matchedReaders() >= 1 && targets->matchedReaders() >= 1 && commands.reader->matchedWriters() >= 1 &&
           status.reader->matchedWriters() >= 1 && features.reader->matchedWriters() >= 1;
  }));
  // The IDLE status comes first (latched).
  ASSERT_TRUE(waitFor([&] { return status.count() >= 1; }));
  EXPECT_EQ(status.first().state(), sonoservo_msgs::msg::ServoStatus_Constants::STATE_IDLE);

  const config::Scenario scenario = config::loadScenarioFile(kScenario);
  const auto captured = pipeline::captureScenarioTarget(scenario, 0, {}).desired;
  msgs::ServoTarget_ target;
  target.target_id(0);
  target.s_star(std::vector<double>(captured.s_star.data(), captured.s_star.data() + captured.s_star.size()));
  target.tolerance(scenario.servo.control.tolerance);
  targets->write(&target);
  ASSERT_TRUE(waitFor([&] {
    std::lock_guard l(status.mutex);
    return status.received.back().state() == sonoservo_msgs::msg::ServoStatus_Constants::STATE_SERVOING;
  }));

  phantom::SliceOptions options;
  options.points = scenario.servo.contour_points;
  const Contour section = phantom::slice(scenario.world.phantom, scenario.world.start_pose, options).front();
  auto good = fieldOf(section, 1, std::chrono::system_clock::now());
  normals->write(&good);
  ASSERT_TRUE(waitFor([&] { return commands.count() >= 1 && features.count() >= 1; }));
  pipeline::ServoStateMachine core(pipeline::servoSettings(scenario));
  core.setTarget({0, captured.s_star, scenario.servo.control.tolerance});
  const Twist expected = core.onFrame({1, {section}}).command;
  EXPECT_GT(expected.norm(), 0.0);
  EXPECT_LT((graph::fromTwistMsg(commands.first().twist()) - expected).norm(), 1e-15);
  EXPECT_EQ(commands.first().header().stamp().sec(), good.header().stamp().sec());  // tied to the frame
  EXPECT_EQ(commands.first().header().stamp().nanosec(), good.header().stamp().nanosec());
  const auto f = features.first();
  EXPECT_EQ(f.rows(), 5u);
  EXPECT_EQ(f.cols(), 6u);
  EXPECT_EQ(f.interaction_matrix().size(), 30u);
  EXPECT_EQ(f.names().at(2), "alpha");
  EXPECT_EQ(f.frame_sequence(), 1u);

  auto lastCommandIsZeroAfter = [&](std::size_t count) {
    if (!waitFor([&] { return commands.count() > count; })) return false;
    std::lock_guard l(commands.mutex);
    return graph::fromTwistMsg(commands.received.back().twist()).isZero(0);
  };
  auto lastFault = [&] {
    std::lock_guard l(status.mutex);
    const auto& s = status.received.back();
    return s.state() == sonoservo_msgs::msg::ServoStatus_Constants::STATE_FAULT ? s.fault_reason() : std::string();
  };
  // NaN in a point.
  auto nan = good;
  nan.frame_sequence(2);
  nan.header().stamp(graph::nowMsg());
  nan.points()[7].x(std::nan(""));
  std::size_t before = commands.count();
  normals->write(&nan);
  EXPECT_TRUE(lastCommandIsZeroAfter(before));
  ASSERT_TRUE(waitFor([&] { return !lastFault().empty(); }));
  EXPECT_NE(lastFault().find("finite"), std::string::npos) << lastFault();

  // Stale frame (2 s old), then points and normals of different sizes: zero command, fault.
  auto stale = good;
  stale.frame_sequence(3);
  stale.header().stamp(graph::toTimeMsg(std::chrono::system_clock::now() - 2s));
  before = commands.count();
  normals->write(&stale);
  EXPECT_TRUE(lastCommandIsZeroAfter(before));
  ASSERT_TRUE(waitFor([&] { return lastFault().find("stale") != std::string::npos; })) << lastFault();
  // Stamped 2 s in the future: refused too (it would otherwise look fresh for ever).
  auto future = good;
  future.frame_sequence(30);
  future.header().stamp(graph::toTimeMsg(std::chrono::system_clock::now() + 2s));
  before = commands.count();
  normals->write(&future);
  EXPECT_TRUE(lastCommandIsZeroAfter(before));
  ASSERT_TRUE(waitFor([&] { return lastFault().find("future") != std::string::npos; })) << lastFault();
  auto mismatched = good;
  mismatched.frame_sequence(4);
  mismatched.header().stamp(graph::nowMsg());
  mismatched.points().pop_back();
  before = commands.count();
  normals->write(&mismatched);
  EXPECT_TRUE(lastCommandIsZeroAfter(before));
  ASSERT_TRUE(waitFor([&] { return lastFault().find("points but") != std::string::npos; })) << lastFault();

  // A good frame again: servoing resumes.
  auto again = good;
  again.frame_sequence(5);
  again.header().stamp(graph::nowMsg());
  before = commands.count();
  normals->write(&again);
  ASSERT_TRUE(waitFor([&] { return commands.count() > before; }));
  ASSERT_TRUE(waitFor([&] {
    std::lock_guard l(status.mutex);
    return status.received.back().state() == sonoservo_msgs::msg::ServoStatus_Constants::STATE_SERVOING;
  }));
}

// No frames at all: one zero command and a "no frames" fault after frame_timeout, servoing again on
// the next frame, abandoned after abandon_after_silence.
TEST_P(ServoComponent, SilenceGivesAZeroCommandAndAFaultThenResumesOrAbandons) {
  const Vendor vendor = GetParam();
  const int domain = graphDomain(vendor == Vendor::FastDds ? 5 : 6);
  YAML::Node parameters;
  parameters["scenario"] = kScenario;
  parameters["frame_timeout"] = 0.2;
  parameters["abandon_after_silence"] = 1.5;
  auto container = containerWith(vendor, domain, "servo", parameters);
  auto probe = test::transportFor(other(vendor), domain, "servo_silence_probe");
  Collector<gm::TwistStamped_> commands(*probe, "rt/servo/cmd_twist", runtime::qos::stream());
  Collector<msgs::ServoStatus_> status(*probe, "rt/servo/status", runtime::qos::latched());
  auto targets =
      probe->createWriter("rt/servo/target", runtime::messageType<msgs::ServoTarget_>(), runtime::qos::latched());
  auto normals =
      probe->createWriter("rt/estimation/normals", runtime::messageType<msgs::NormalField_>(), runtime::qos::stream());
  ASSERT_TRUE(waitFor([&] {
    return normals->matchedReaders() >= 1 && targets->matchedReaders() >= 1 && commands.reader->matchedWriters() >= 1 &&
           status.reader->matchedWriters() >= 1;
  }));
  const config::Scenario scenario = config::loadScenarioFile(kScenario);
  const auto captured = pipeline::captureScenarioTarget(scenario, 0, {}).desired;
  msgs::ServoTarget_ target;
  target.target_id(0);
  target.s_star(std::vector<double>(captured.s_star.data(), captured.s_star.data() + captured.s_star.size()));
  targets->write(&target);
  phantom::SliceOptions options;
  options.points = scenario.servo.contour_points;
  const Contour section = phantom::slice(scenario.world.phantom, scenario.world.start_pose, options).front();
  auto lastStatus = [&] {
    std::lock_guard l(status.mutex);
    return status.received.empty() ? msgs::ServoStatus_() : status.received.back();
  };
  auto lastCommand = [&] {
    std::lock_guard l(commands.mutex);
    return graph::fromTwistMsg(commands.received.back().twist());
  };
  const std::uint8_t kFault = sonoservo_msgs::msg::ServoStatus_Constants::STATE_FAULT;
  const std::uint8_t kServoing = sonoservo_msgs::msg::ServoStatus_Constants::STATE_SERVOING;
  for (std::uint32_t round = 1; round <= 2; ++round) {
    auto frame = fieldOf(section, round, std::chrono::system_clock::now());
    const std::size_t before = commands.count();
    normals->write(&frame);
    ASSERT_TRUE(waitFor([&] { return commands.count() > before && lastStatus().state() == kServoing; }));
    EXPECT_GT(lastCommand().norm(), 0.0);
    // Silence: the fault names it, the last command is zero, and it is no abandonment (yet).
    ASSERT_TRUE(waitFor([&] { return lastStatus().fault_reason().find("no frames") != std::string::npos; }, 3s))
        << lastStatus().fault_reason();
    EXPECT_EQ(lastStatus().state(), kFault);
    EXPECT_EQ(lastStatus().fault_reason().find("abandoned"), std::string::npos);
    ASSERT_TRUE(waitFor([&] { return lastCommand().isZero(0); }));
  }
  ASSERT_TRUE(waitFor([&] { return lastStatus().fault_reason().starts_with("abandoned: no frames"); }, 5s))
      << lastStatus().fault_reason();
}

// Beside a real scanner and arm the servo gets a file without a world (no phantom, no probe): it
// configures from the servo's keys, refuses a target given as a pose (only a phantom turns a pose
// into s*) and servoes to an s* target exactly as the core does.
TEST(ServoComponentServoFile, RunsWithoutAWorld) {
  const int domain = graphDomain(14);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "sonoservo_servo_only.yaml";
  {
    std::ofstream out(file);
    out << "targets: [{pose: [0, 0, 0.002, 0, 0.1, 0]}]\nfeatures: [xg, yg, alpha, sqrt_a, l1]\n"
           "control: {gain: 0.7, period: 0.04, max_iterations: 100, tolerance: 1.0e-5}\n";
  }
  YAML::Node parameters;
  parameters["scenario"] = file.string();
  parameters["frame_timeout"] = 60.0;
  parameters["abandon_after_silence"] = 120.0;
  auto container = containerWith(Vendor::FastDds, domain, "servo", parameters);
  auto probe = test::transportFor(Vendor::CycloneDds, domain, "servo_file_probe");
  Collector<gm::TwistStamped_> commands(*probe, "rt/servo/cmd_twist", runtime::qos::stream());
  Collector<msgs::ServoStatus_> status(*probe, "rt/servo/status", runtime::qos::latched());
  auto targets =
      probe->createWriter("rt/servo/target", runtime::messageType<msgs::ServoTarget_>(), runtime::qos::latched());
  auto normals =
      probe->createWriter("rt/estimation/normals", runtime::messageType<msgs::NormalField_>(), runtime::qos::stream());
  ASSERT_TRUE(waitFor([&] {
    return normals->matchedReaders() >= 1 && targets->matchedReaders() >= 1 && commands.reader->matchedWriters() >= 1 &&
           status.reader->matchedWriters() >= 1;
  }));
  auto last = [&] {
    std::lock_guard l(status.mutex);
    return status.received.empty() ? msgs::ServoStatus_() : status.received.back();
  };
  msgs::ServoTarget_ as_pose;
  as_pose.target_id(0);
  as_pose.has_pose(true);
  as_pose.pose(graph::toPoseMsg(Pose::fromVector(std::array<double, 6>{0, 0, 0.002, 0, 0.1, 0})));
  targets->write(&as_pose);
  ASSERT_TRUE(waitFor([&] { return last().fault_reason().find("needs the scenario's phantom") != std::string::npos; }))
      << last().fault_reason();

  // s* and the frames come from the simulation here, the servo does not know it.
  const config::Scenario world = config::loadScenarioFile(kScenario);
  const auto captured =
      pipeline::captureTarget(world.world.phantom, Pose::fromVector(std::array<double, 6>{0, 0, 0.002, 0, 0.1, 0}),
                              FeatureSet::fromNames({"xg", "yg", "alpha", "sqrt_a", "l1"}), 400);
  msgs::ServoTarget_ target;
  target.target_id(0);
  target.s_star(std::vector<double>(captured.s_star.data(), captured.s_star.data() + captured.s_star.size()));
  targets->write(&target);
  ASSERT_TRUE(waitFor([&] { return last().state() == sonoservo_msgs::msg::ServoStatus_Constants::STATE_SERVOING; }));
  phantom::SliceOptions options;
  options.points = 400;
  const Contour section = phantom::slice(world.world.phantom, world.world.start_pose, options).front();
  auto frame = fieldOf(section, 1, std::chrono::system_clock::now());
  normals->write(&frame);
  ASSERT_TRUE(waitFor([&] { return commands.count() >= 1; }));
  pipeline::ServoStateMachine core(
      pipeline::servoSettings(config::loadScenarioFile(file.string(), config::ScenarioPart::Servo)));
  core.setTarget({0, captured.s_star, 1.0e-5});
  const Twist expected = core.onFrame({1, {section}}).command;
  EXPECT_GT(expected.norm(), 0.0);
  EXPECT_LT((graph::fromTwistMsg(commands.first().twist()) - expected).norm(), 1e-15);
  std::filesystem::remove(file);
}

INSTANTIATE_TEST_SUITE_P(BothVendors, ServoComponent, ::testing::Values(Vendor::FastDds, Vendor::CycloneDds),
                         [](const auto& info) { return vendorLabel(info.param); });

class StreamerComponent : public ::testing::TestWithParam<Vendor> {};

TEST_P(StreamerComponent, HoldsTheRateLimitsAccelerationAndRampsToZero) {
  const Vendor vendor = GetParam();
  const int domain = graphDomain(vendor == Vendor::FastDds ? 2 : 3);
  YAML::Node parameters;
  parameters["rate"] = 500.0;
  parameters["timeout"] = 0.1;
  parameters["max_linear_acceleration"] = 1.0;
  parameters["max_angular_acceleration"] = 10.0;
  auto container = containerWith(vendor, domain, "command_streamer", parameters);
  auto probe = test::transportFor(other(vendor), domain, "streamer_probe");
  struct Arrival {
    std::chrono::steady_clock::time_point at;
    Twist twist;
  };
  std::mutex mutex;
  std::vector<Arrival> arrivals;
  auto reader =
      probe->createReader("rt/robot/cmd_twist", runtime::messageType<gm::TwistStamped_>(), runtime::qos::command(500.0),
                          [&](void* sample, const runtime::SampleMeta&) {
                            const auto* m = static_cast<const gm::TwistStamped_*>(sample);
                            std::lock_guard l(mutex);
                            arrivals.push_back({std::chrono::steady_clock::now(), graph::fromTwistMsg(m->twist())});
                          });
  auto writer =
      probe->createWriter("rt/servo/cmd_twist", runtime::messageType<gm::TwistStamped_>(), runtime::qos::stream());
  ASSERT_TRUE(waitFor([&] { return reader->matchedWriters() >= 1 && writer->matchedReaders() >= 1; }));
  std::this_thread::sleep_for(200ms);
  Twist v;
  v << 0.01, 0, 0, 0, 0, 0.2;
  gm::TwistStamped_ command;
  command.twist(graph::toTwistMsg(v));
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 25; ++k) {  // 1 s of 25 Hz servo commands
    command.header().stamp(graph::nowMsg());
    writer->write(&command);
    std::this_thread::sleep_until(start + (k + 1) * 40ms);
  }
  const auto stopped = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(400ms);
  std::vector<Arrival> got;
  {
    std::lock_guard l(mutex);
    got = arrivals;
  }
  std::vector<std::chrono::steady_clock::time_point> during;
  double peak = 0;
  double worst_step = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (got[i].at >= start && got[i].at < stopped) during.push_back(got[i].at);
    peak = std::max(peak, got[i].twist[5]);
    if (i > 0) worst_step = std::max(worst_step, std::abs(got[i].twist[5] - got[i - 1].twist[5]));
  }
  const auto rate = runtime::rateOf(during);
  EXPECT_GT(rate.rateHz, 450.0);
  EXPECT_LT(rate.rateHz, 550.0);
  EXPECT_NEAR(peak, 0.2, 1e-12);  // the command is reached ...
  // ... within the acceleration limit per sample (10 rad/s^2 over one 2 ms period, plus a missed tick).
  EXPECT_LT(worst_step, 10.0 * 0.002 * 2.5);
  ASSERT_FALSE(got.empty());
  EXPECT_TRUE(got.back().twist.isZero(0)) << got.back().twist.transpose();  // ramped to zero after the timeout
}

INSTANTIATE_TEST_SUITE_P(BothVendors, StreamerComponent, ::testing::Values(Vendor::FastDds, Vendor::CycloneDds),
                         [](const auto& info) { return vendorLabel(info.param); });

TEST(ControlComponents, BadParametersNameTheParameter) {
  runtime::TransportOptions transport;
  transport.domain = graphDomain(4);
  runtime::Container c(runtime::ContainerOptions{"control", transport});
  YAML::Node rate;
  rate["rate"] = 5000.0;
  try {
    c.load({"command_streamer", "streamer", rate, false, {}});
    FAIL() << "a rate of 5 kHz was accepted";
  } catch (const runtime::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("rate"), std::string::npos) << e.what();
  }
  YAML::Node missing;
  missing["scenario"] = "/nonexistent/scenario.yaml";
  auto& servo = c.load({"servo", "servo", missing, false, {}});  // the scenario is read at configure
  EXPECT_EQ(servo.state(), runtime::LifecycleState::Unconfigured);
  try {
    c.configureAll();
    FAIL() << "a missing scenario was accepted";
  } catch (const runtime::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario"), std::string::npos) << e.what();
  }
  EXPECT_THROW(c.load({"servo", "servo2", YAML::Node(), false, {}}), runtime::ParameterError);  // scenario is required
}

// Under force control the servo's law leaves the force axis out (METHOD 10.4): the graph's servo
// configures with such a scenario (the robot's force loop drives that axis).
TEST(ControlComponents, ServoConfiguresUnderForceControl) {
  runtime::TransportOptions transport;
  transport.domain = graphDomain(7);
  runtime::Container c(runtime::ContainerOptions{"control_force", transport});
  YAML::Node parameters;
  parameters["scenario"] = SONOSERVO_SCENARIO_DIR "/ellipsoid_contact_force.yaml";
  auto& servo = c.load({"servo", "servo", parameters, false, {}});
  EXPECT_NO_THROW(c.configureAll());
  EXPECT_EQ(servo.state(), runtime::LifecycleState::Inactive);
  c.shutdownAll();
}

// Motion compensation needs the probe's measured twist, which the graph's frames do not carry: the
// servo refuses the shipped breathing scenario (compensation: periodic) at configure, naming the key.
TEST(ControlComponents, ServoRefusesMotionCompensation) {
  runtime::TransportOptions transport;
  transport.domain = graphDomain(7);
  runtime::Container c(runtime::ContainerOptions{"control_compensation", transport});
  YAML::Node parameters;
  parameters["scenario"] = SONOSERVO_SCENARIO_DIR "/ellipsoid_breathing.yaml";
  auto& servo = c.load({"servo", "servo", parameters, false, {}});
  try {
    c.configureAll();
    FAIL() << "compensation was accepted";
  } catch (const runtime::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("compensation"), std::string::npos) << e.what();
  }
  EXPECT_EQ(servo.state(), runtime::LifecycleState::Unconfigured);
  c.shutdownAll();
}

}  // namespace
}  // namespace sonoservo::graph_test
