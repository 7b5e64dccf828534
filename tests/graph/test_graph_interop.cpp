// Interop with plain vendor programs against a running graph: a Cyclone DDS C program and a Fast
// DDS C++ program, each generated from idl/ by its vendor's own tool and sharing no code with the
// project (tools/interop/interop_*_graph), read rt/probe/image and rt/robot/cmd_twist from the graph
// of bringup/sim.launch.yaml (one Fast DDS container, started as `sonoservo container`, no mission)
// and publish a target pose on rt/servo/target; the servo must obey it: the plain program exits 0
// only when rt/servo/status reports that target reached.
#include <gtest/gtest.h>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "graph_test_support.hpp"
#include "sonoservo/launch/child_process.hpp"

namespace {

using sonoservo::graph_test::graphDomain;
using sonoservo::launch::ChildProcess;

/// The plain programs find the loopback profiles of bringup/dds through the environment they inherit.
void useLoopbackProfiles() {
  setenv("CYCLONEDDS_URI", "file://" SONOSERVO_BRINGUP_DDS_DIR "/cyclonedds_loopback.xml", 1);
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", SONOSERVO_BRINGUP_DDS_DIR "/fastdds_loopback.xml", 1);
}

/// The quaternion (x, y, z, w) of a rotation vector.
std::vector<std::string> quaternionOf(double tx, double ty, double tz) {
  const double angle = std::sqrt(tx * tx + ty * ty + tz * tz);
  const double s = angle > 0 ? std::sin(angle / 2) / angle : 0.5;
  return {std::to_string(tx * s), std::to_string(ty * s), std::to_string(tz * s), std::to_string(std::cos(angle / 2))};
}

struct PlainProgram {
  const char* name;
  const char* path;
  int domainIndex;
};

class PlainProgramAgainstTheGraph : public ::testing::TestWithParam<PlainProgram> {};

TEST_P(PlainProgramAgainstTheGraph, ReadsImagesAndCommandsAndTheServoObeysItsTarget) {
  const PlainProgram program = GetParam();
  const std::string domain = std::to_string(graphDomain(program.domainIndex));
  useLoopbackProfiles();
  auto graph = ChildProcess::spawn({SONOSERVO_EXECUTABLE, "container", SONOSERVO_BRINGUP_DIR "/sim.launch.yaml",
                                    "--name", "sim", "--scenario", SONOSERVO_TEST_SCENARIO, "--domain", domain});
  // The target of tests/graph/scenarios/ellipsoid_fast.yaml, sent by the plain program with id 7.
  std::vector<std::string> args{program.path, domain, "7", "-0.002", "0.003", "0.004"};
  for (const auto& q : quaternionOf(-0.15, 0.2, -0.2)) args.push_back(q);
  args.push_back("1.0e-3");
  args.push_back("60");
  auto plain = ChildProcess::spawn(args);
  EXPECT_EQ(plain.waitFor(std::chrono::seconds(75)), std::optional<int>(0))
      << program.name << ": did not see 25 images, 100 commands and its target reached within 60 s";
  graph.stop(std::chrono::seconds(10));
}

INSTANTIATE_TEST_SUITE_P(Vendors, PlainProgramAgainstTheGraph,
                         ::testing::Values(PlainProgram{"cyclone_c", SONOSERVO_INTEROP_CYCLONE_GRAPH, 14},
                                           PlainProgram{"fastdds_cpp", SONOSERVO_INTEROP_FASTDDS_GRAPH, 15}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
