// Multi-host deployment without a second host: two network namespaces joined by a veth pair that
// the test creates and removes itself. A DDS publisher in one namespace and a reader in the other
// must meet through unicast discovery on the veth addresses, for all four vendor pairs, and a
// participant left at the default (loopback only) must not see anything across the link.
// Needs root (CAP_NET_ADMIN) and `ip` (iproute2). Skips only when not root; as root, a namespace
// or link that cannot be made is a failure (a broken setup must not pass as "skipped").
#include <sonoservo/test/test_domain.hpp>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

int run(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Waits until the link reports carrier ("state UP"): Fast DDS filters out interfaces that are
/// not running yet, which a participant started right after `ip link set up` would hit.
bool waitForCarrier(const std::string& ns, const std::string& dev) {
  const std::string command = "ip -n " + ns + " -o link show dev " + dev;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string output;
    if (FILE* pipe = popen(command.c_str(), "r")) {
      char buffer[512];
      while (fgets(buffer, sizeof buffer, pipe)) output += buffer;
      pclose(pipe);
    }
    if (output.find("state UP") != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

/// A process started in a namespace; SIGKILLed and reaped on destruction.
class NamespacedProcess {
 public:
  NamespacedProcess(const std::string& ns, std::vector<std::string> command) {
    command.insert(command.begin(), {"ip", "netns", "exec", ns});
    std::vector<char*> argv;
    for (auto& a : command) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawnp(&pid_, "ip", nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~NamespacedProcess() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    int status;
    waitpid(pid_, &status, 0);
  }
  /// Exit status, or -1 if it did not end within the timeout.
  int wait(std::chrono::seconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};

using sonoservo::test::testDomain;  // offsets 76-79 (test_domain.hpp)

class TwoHosts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "needs root (CAP_NET_ADMIN) to create network namespaces";
    const std::string tag = std::to_string(getpid() % 100000);
    hostA_ = "sonoservo_a" + tag;
    hostB_ = "sonoservo_b" + tag;
    const std::string vethA = "ssva" + tag, vethB = "ssvb" + tag;
    const std::string subnet = "10.231.0.";  // private to this pair of namespaces
    addressA_ = subnet + "1";
    addressB_ = subnet + "2";
    // As root the namespaces must be made: a failure here is a failure, not a skip.
    ASSERT_EQ(run({"ip", "netns", "add", hostA_}), 0) << "`ip netns add` failed as root (iproute2 missing?)";
    created_ = true;
    ASSERT_EQ(run({"ip", "netns", "add", hostB_}), 0);
    ASSERT_EQ(
        run({"ip", "link", "add", vethA, "netns", hostA_, "type", "veth", "peer", "name", vethB, "netns", hostB_}), 0);
    for (const auto& [ns, dev, address] :
         {std::tuple{hostA_, vethA, addressA_}, std::tuple{hostB_, vethB, addressB_}}) {
      ASSERT_EQ(run({"ip", "-n", ns, "addr", "add", address + "/24", "dev", dev}), 0);
      ASSERT_EQ(run({"ip", "-n", ns, "link", "set", dev, "up"}), 0);
      ASSERT_EQ(run({"ip", "-n", ns, "link", "set", "lo", "up"}), 0);
    }
    ASSERT_TRUE(waitForCarrier(hostA_, vethA) && waitForCarrier(hostB_, vethB)) << "veth pair never came up";
  }
  void TearDown() override {
    if (!created_) return;
    run({"ip", "netns", "del", hostA_});  // deleting a namespace also removes its end of the veth pair
    run({"ip", "netns", "del", hostB_});
  }

  std::string hostA_, hostB_, addressA_, addressB_;
  bool created_ = false;
};

struct VendorPair {
  const char* publisher;
  const char* reader;
};

class TwoHostsVendors : public TwoHosts, public ::testing::WithParamInterface<VendorPair> {};

TEST_P(TwoHostsVendors, PosesAndImagesCrossTheLinkThroughUnicastPeers) {
  const auto [publisherVendor, readerVendor] = GetParam();
  const std::string domain = std::to_string(testDomain(76));
  NamespacedProcess publisher(hostA_, {SONOSERVO_NETNS_PEER, "publish", publisherVendor, domain, addressA_, addressB_});
  ASSERT_TRUE(publisher.started());
  NamespacedProcess reader(hostB_,
                           {SONOSERVO_NETNS_PEER, "expect", readerVendor, domain, addressB_, addressA_, "20", "30"});
  ASSERT_TRUE(reader.started());
  EXPECT_EQ(reader.wait(std::chrono::seconds(40)), 0)
      << publisherVendor << " in one namespace -> " << readerVendor << " in the other: fewer than 20 poses and "
      << "20 intact 640x480 images arrived within 30 s";
}

INSTANTIATE_TEST_SUITE_P(AllVendorPairs, TwoHostsVendors,
                         ::testing::Values(VendorPair{"fastdds", "fastdds"}, VendorPair{"cyclonedds", "cyclonedds"},
                                           VendorPair{"fastdds", "cyclonedds"}, VendorPair{"cyclonedds", "fastdds"}),
                         [](const auto& info) {
                           return std::string(info.param.publisher) + "_to_" + info.param.reader;
                         });

TEST_F(TwoHosts, DefaultLoopbackParticipantSeesNothingFromTheOtherHost) {
  const std::string domain = std::to_string(testDomain(77));
  NamespacedProcess publisher(hostA_, {SONOSERVO_NETNS_PEER, "publish", "fastdds", domain, addressA_, addressB_});
  NamespacedProcess reader(hostB_, {SONOSERVO_NETNS_PEER, "expect", "fastdds", domain, "loopback", "-", "1", "4"});
  ASSERT_TRUE(publisher.started() && reader.started());
  EXPECT_EQ(reader.wait(std::chrono::seconds(15)), 1) << "a loopback-only participant must not receive across hosts";
}

#ifdef SONOSERVO_EXECUTABLE
// The servo graph split over two hosts: perception (Fast DDS) on A; control (Cyclone DDS), robot
// (Fast DDS) and the mission on B. Images never cross (they stay in the perception container); the
// pose, normals and commands do. The target must be reached as on one host.
TEST_F(TwoHosts, ServoGraphSplitOverTwoHostsReachesItsTarget) {
  const std::string domain = std::to_string(testDomain(78));
  const std::string out = ::testing::TempDir() + "sonoservo_netns_" + std::to_string(getpid());
  NamespacedProcess perception(
      hostA_, {SONOSERVO_EXECUTABLE, "container", SONOSERVO_NETNS_DIR "/host_a.launch.yaml", "--name", "perception",
               "--domain", domain, "--interface", addressA_, "--peer", addressB_});
  ASSERT_TRUE(perception.started());
  NamespacedProcess launch(
      hostB_, {SONOSERVO_EXECUTABLE, "launch", SONOSERVO_NETNS_DIR "/host_b.launch.yaml", "--domain", domain,
               "--interface", addressB_, "--peer", addressA_, "--out", out, "--no-plots", "--timeout", "60"});
  ASSERT_TRUE(launch.started());
  EXPECT_EQ(launch.wait(std::chrono::seconds(90)), 0) << "the split graph did not reach its target; see " << out;
  std::ifstream summary(out + "/summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  EXPECT_NE(text.str().find("\"converged\": true"), std::string::npos) << text.str();
  std::filesystem::remove_all(out);
}
#endif

}  // namespace
