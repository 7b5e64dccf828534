// `sonoservo bridge` in front of a running mixed graph: the Foxglove WebSocket client of npm
// (@foxglove/ws-protocol) subscribes and decodes, and the live page, in headless chromium, shows
// the image, the contours and plots that move (tests/node/bridge_client.mjs, live_page.mjs).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sonoservo/test/test_domain.hpp>

#include <filesystem>

#include "../dds/dds_test_support.hpp"
#include "../graph/graph_process_support.hpp"

namespace sonoservo {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using graph_test::freshDir;
using graph_test::runLogged;
using graph_test::slurp;

const std::string kExe = SONOSERVO_EXECUTABLE;
const fs::path kNodeTools = SONOSERVO_NODE_TOOLS;

/// `sonoservo ARGS` in the background, interrupted at the end of its scope.
struct Background : graph_test::Background {
  Background(const std::vector<std::string>& args, const fs::path& log) : graph_test::Background(kExe, args, log) {}
};

/// The port the bridge printed ("... on ws://127.0.0.1:PORT ...").
int bridgePort(const fs::path& log) {
  int port = 0;
  test::waitFor(
      [&] {
        const std::string text = slurp(log);
        const auto at = text.find("ws://127.0.0.1:");
        if (at == std::string::npos) return false;
        port = std::stoi(text.substr(at + 15));
        return true;
      },
      15s);
  return port;
}

TEST(BridgeGraph, FoxgloveClientAndLivePageSeeTheRunningGraph) {
  const fs::path dir = freshDir("bridge");
  const std::string domain = std::to_string(test::testDomain(81));
  const std::string scenario = std::string(SONOSERVO_TEST_SCENARIO_DIR) + "/ellipsoid_long_running.yaml";
  Background graph({"launch", std::string(SONOSERVO_BRINGUP_DIR) + "/sim_mixed.launch.yaml", "--scenario", scenario,
                    "--domain", domain, "--out", (dir / "graph").string(), "--no-plots"},
                   dir / "graph.log");
  Background bridge({"bridge", "--port", "0", "--domain", domain, "--vendor", "cyclonedds"}, dir / "bridge.log");
  const int port = bridgePort(dir / "bridge.log");
  ASSERT_GT(port, 0) << slurp(dir / "bridge.log");
  const std::string ws = "ws://127.0.0.1:" + std::to_string(port);

  ASSERT_EQ(runLogged(SONOSERVO_NODE,
                      {(kNodeTools / "bridge_client.mjs").string(), ws, "4", "/robot/cmd_twist", "/probe/image",
                       "/servo/status", "/servo/features", "/probe/geometry"},
                      dir / "client.json"),
            0)
      << slurp(dir / "client.json").substr(0, 4000) << slurp(dir / "bridge.log");
  const auto client = nlohmann::json::parse(slurp(dir / "client.json"));
  EXPECT_EQ(client["serverInfo"]["name"], "sonoservo bridge");
  const auto& topics = client["topics"];
  // 4 s of subscription: ~2000 commands at 500 Hz and ~100 images at 25 Hz, decoded by the npm library.
  EXPECT_GT(topics["/robot/cmd_twist"]["count"].get<int>(), 1000);
  EXPECT_GT(topics["/probe/image"]["count"].get<int>(), 50);
  EXPECT_EQ(topics["/probe/image"]["schema"], "sensor_msgs/msg/Image");
  EXPECT_EQ(topics["/probe/image"]["first"]["encoding"], "mono8");
  EXPECT_GT(topics["/probe/geometry"]["first"]["width_px"].get<int>(), 0);  // latched: reached a late client
  EXPECT_EQ(topics["/servo/status"]["count"].get<int>() > 0, true);
  bool refused = false;  // the malformed subscribe got an error status, the connection lived on
  for (const auto& s : client["statuses"])
    refused = refused || (s["level"] == 2 && s["message"].get<std::string>().find("integer 'id'") != std::string::npos);
  EXPECT_TRUE(refused) << client["statuses"].dump();

  ASSERT_EQ(runLogged(SONOSERVO_NODE,
                      {(kNodeTools / "live_page.mjs").string(), "http://127.0.0.1:" + std::to_string(port) + "/", "3",
                       dir.string()},
                      dir / "page.json"),
            0)
      << slurp(dir / "page.json").substr(0, 6000);
  const auto page = nlohmann::json::parse(slurp(dir / "page.json"));
  EXPECT_GT(page["second"]["live"]["framesDrawn"].get<int>(), page["first"]["live"]["framesDrawn"].get<int>());
  EXPECT_NE(page["second"]["status"].get<std::string>().find("state servoing"), std::string::npos)
      << page["second"]["status"];
  EXPECT_TRUE(fs::file_size(dir / "live_1.png") > 10000 && fs::file_size(dir / "live_2.png") > 10000);
}

}  // namespace
}  // namespace sonoservo
