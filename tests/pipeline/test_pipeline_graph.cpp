// One pipeline, two drivers: the frames the simulated loop saw on a model-free scenario (contours
// and the probe pose at each acquisition) are fed to the one-process graph (the `estimation` and
// `servo` components in one container, over DDS), one frame at a time. The graph must give the
// simulated loop's s, L and command frame for frame, and end on the same frame.
#include <gtest/gtest.h>

#include <sonoservo/runtime/container.hpp>

#include "../dds/typed_probe.hpp"
#include "../graph/graph_test_support.hpp"
#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/graph/message_conversions.hpp"
#include "sonoservo/sim/servo_simulation.hpp"

namespace sonoservo::pipeline {
namespace {

using namespace std::chrono_literals;
using runtime::Vendor;
using test::Collector;
using test::waitFor;
namespace msgs = sonoservo_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;

// What the sensor delivered at each observation, before normals: the frames both drivers get.
struct SensorFrame {
  Pose world_T_probe;
  std::vector<Contour> sections;
};

class RecordingSensor : public sim::SectionSensor {
 public:
  RecordingSensor(std::unique_ptr<sim::SectionSensor> inner, std::vector<SensorFrame>& log)
      : inner_(std::move(inner)), log_(log) {}
  std::vector<Contour> observe(const Pose& world_T_probe) override {
    auto sections = inner_->observe(world_T_probe);
    log_.push_back({world_T_probe, sections});
    return sections;
  }

 private:
  std::unique_ptr<sim::SectionSensor> inner_;
  std::vector<SensorFrame>& log_;
};

// The pose travels as a quaternion, rounded at 1e-16, into the estimators' odometry: s is exact
// (points only), L and the command agree to that rounding carried through the recursive estimates.
// Measured on ellipsoid_curved_line (both vendors alike, the rounding is deterministic): L within
// 1.1e-9 relative (a start-up frame; 3.9e-10 while servoing), commands within 1.03e-12 m/s, rad/s.
constexpr double kInteractionBound = 2e-9;
constexpr double kCommandBound = 2e-12;

double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(a.norm(), 1e-300);
}

class PipelineGraph : public ::testing::TestWithParam<Vendor> {};

TEST_P(PipelineGraph, GivesTheSimulatedLoopsFeaturesInteractionAndCommandsFrameForFrame) {
  const std::string path = std::string(SONOSERVO_SCENARIO_DIR) + "/ellipsoid_curved_line.yaml";
  estimation_sim::registerNormalSources();
  const config::Scenario scenario = config::loadScenarioFile(path);
  ASSERT_NE(scenario.servo.normals, config::NormalSource::Model) << "the test is about the model-free stage";
  std::vector<SensorFrame> frames;
  sim::Perception perception = sim::makeDefaultPerception(scenario);
  perception.sensor = std::make_unique<RecordingSensor>(std::move(perception.sensor), frames);
  const results::RunResult sim = sim::runScenario(scenario, perception);
  ASSERT_TRUE(sim.ok) << sim.error;
  ASSERT_EQ(frames.size(), sim.trace.size() + 1);  // the first observation is the start pose's picture
  frames.erase(frames.begin());

  const Vendor vendor = GetParam();
  const int domain = graph_test::graphDomain(vendor == Vendor::FastDds ? 18 : 19);
  runtime::TransportOptions transport;
  transport.vendor = vendor;
  transport.domain = domain;
  runtime::Container container(runtime::ContainerOptions{"pipeline", transport});
  YAML::Node estimation, servo;
  estimation["scenario"] = path;
  servo["scenario"] = path;
  servo["frame_timeout"] = 60.0;  // frames come one at a time, as fast as the graph answers
  servo["abandon_after_silence"] = 120.0;
  container.load({"estimation", "estimation", estimation});
  container.load({"servo", "servo", servo});
  container.configureAll();
  container.activateAll();

  auto probe = test::transportFor(vendor, domain, "pipeline_probe");
  Collector<gm::TwistStamped_> commands(*probe, "rt/servo/cmd_twist", runtime::qos::stream());
  Collector<msgs::ServoFeatures_> features(*probe, "rt/servo/features", runtime::qos::stream());
  Collector<msgs::ServoStatus_> status(*probe, "rt/servo/status", runtime::qos::latched());
  auto target =
      probe->createWriter("rt/servo/target", runtime::messageType<msgs::ServoTarget_>(), runtime::qos::latched());
  auto contours =
      probe->createWriter("rt/segmentation/contour", runtime::messageType<msgs::Contour_>(), runtime::qos::stream());
  auto poses = probe->createWriter("rt/probe/pose", runtime::messageType<gm::PoseStamped_>(), runtime::qos::stream());
  ASSERT_TRUE(waitFor([&] {
    return contours->matchedReaders() >= 1 && poses->matchedReaders() >= 1 && target->matchedReaders() >= 1 &&
           commands.reader->matchedWriters() >= 1 && features.reader->matchedWriters() >= 1;
  }));
  msgs::ServoTarget_ t;
  t.target_id(0);
  const Eigen::VectorXd& s_star = sim.targets.at(0).desired_features;
  t.s_star(std::vector<double>(s_star.data(), s_star.data() + s_star.size()));
  target->write(&t);
  ASSERT_TRUE(waitFor([&] {
    std::lock_guard l(status.mutex);
    return !status.received.empty() &&
           status.received.back().state() == sonoservo_msgs::msg::ServoStatus_Constants::STATE_SERVOING;
  }));

  const int sections = scenario.servo.featureSet().sections();
  double worst_L = 0, worst_command = 0;
  int compared_L = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const auto stamp = graph::toTimeMsg(std::chrono::system_clock::now());
    gm::PoseStamped_ pose;
    pose.header().stamp(stamp);
    pose.pose(graph::toPoseMsg(frames[k].world_T_probe));
    poses->write(&pose);
    for (int id = 0; id < sections; ++id) {
      msgs::Contour_ c;
      c.header().stamp(stamp);
      c.frame_sequence(static_cast<std::uint32_t>(k));
      c.section_id(static_cast<std::uint32_t>(id));
      c.points(graph::toPointMsgs(frames[k].sections.at(id).points));
      c.quality(1.0);
      contours->write(&c);
    }
    ASSERT_TRUE(waitFor([&] { return commands.count() > k; })) << "no command for frame " << k;
    const results::TraceRow& row = sim.trace[k];
    const Twist command = [&] {
      std::lock_guard l(commands.mutex);
      return graph::fromTwistMsg(commands.received.at(k).twist());
    }();
    worst_command = std::max(worst_command, (command - row.velocity).norm());
    ASSERT_LT((command - row.velocity).norm(), kCommandBound)
        << "frame " << k << " (" << row.status << "): graph " << command.transpose() << ", sim "
        << row.velocity.transpose();
    if (row.interaction.size() == 0) continue;
    ASSERT_TRUE(waitFor([&] {
      std::lock_guard l(features.mutex);
      return !features.received.empty() && features.received.back().frame_sequence() == k;
    })) << "no features for frame "
        << k;
    const msgs::ServoFeatures_ f = [&] {
      std::lock_guard l(features.mutex);
      return features.received.back();
    }();
    const Eigen::VectorXd s = Eigen::Map<const Eigen::VectorXd>(f.s().data(), static_cast<Eigen::Index>(f.s().size()));
    // s comes from the contour points alone, which DDS carries exactly: bit for bit.
    ASSERT_EQ(s, row.s) << "frame " << k;
    const Eigen::MatrixXd L = Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(
        f.interaction_matrix().data(), f.rows(), f.cols());
    worst_L = std::max(worst_L, relativeDifference(L, row.interaction));
    ++compared_L;
    ASSERT_LT(relativeDifference(L, row.interaction), kInteractionBound) << "frame " << k << " (" << row.status << ")";
  }
  std::cerr << "frames " << frames.size() << ", L compared on " << compared_L << ": worst relative difference "
            << worst_L << ", worst command difference " << worst_command << " m/s|rad/s\n";
  EXPECT_GT(compared_L, static_cast<int>(frames.size()) / 2);
  ASSERT_TRUE(waitFor([&] {
    std::lock_guard l(status.mutex);
    return status.received.back().state() == sonoservo_msgs::msg::ServoStatus_Constants::STATE_FINISHED;
  }));
  std::lock_guard l(status.mutex);
  EXPECT_EQ(static_cast<int>(status.received.back().iteration()), sim.targets.at(0).iterations);
  EXPECT_EQ(commands.count(), frames.size()) << "one command per frame, none after the last";
}

INSTANTIATE_TEST_SUITE_P(Vendors, PipelineGraph, ::testing::Values(Vendor::FastDds, Vendor::CycloneDds),
                         [](const auto& info) { return info.param == Vendor::FastDds ? "FastDds" : "CycloneDds"; });

}  // namespace
}  // namespace sonoservo::pipeline
