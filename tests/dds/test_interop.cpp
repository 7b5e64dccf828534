// Interop with programs that share no code with the project: a plain Cyclone C program (idlc) and
// a plain Fast DDS program (fastddsgen), each built from idl/ and run as a separate process with the
// loopback profile from bringup/dds. Each echoes rt/interop/to_plain -> rt/interop/from_plain with
// linear.x doubled and a vendor prefix on frame_id; the project writes with either vendor.
#include "typed_probe.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace sonoservo::test {
namespace {

using namespace std::chrono_literals;
using Twist = geometry_msgs::msg::dds_::TwistStamped_;

/// A child process killed (SIGTERM) and reaped on destruction.
class ChildProcess {
 public:
  ChildProcess(const std::string& program, const std::vector<std::string>& arguments) {
    std::vector<std::string> environment;
    for (char** e = environ; *e; ++e) environment.emplace_back(*e);
    environment.push_back("CYCLONEDDS_URI=file://" SONOSERVO_BRINGUP_DDS_DIR "/cyclonedds_loopback.xml");
    environment.push_back("FASTRTPS_DEFAULT_PROFILES_FILE=" SONOSERVO_BRINGUP_DDS_DIR "/fastdds_loopback.xml");
    std::vector<char*> envp, argv;
    for (auto& e : environment) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::vector<std::string> all{program};
    all.insert(all.end(), arguments.begin(), arguments.end());
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, program.c_str(), nullptr, nullptr, argv.data(), envp.data()) != 0) pid_ = -1;
  }
  ~ChildProcess() { (void)terminate(); }
  bool running() const { return pid_ > 0; }
  /// SIGTERM, then the exit status (-1 if it did not exit normally).
  int terminate() {
    if (pid_ <= 0) return -1;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
};

struct InteropCase {
  const char* program;
  const char* prefix;
  runtime::Vendor projectVendor;
  int domainIndex;
};

class PlainVendorProgram : public ::testing::TestWithParam<InteropCase> {};

TEST_P(PlainVendorProgram, EchoesWhatTheProjectPublishes) {
  const InteropCase c = GetParam();
  const int domain = testDomain(c.domainIndex);
  ChildProcess plain(c.program, {std::to_string(domain), "60"});
  ASSERT_TRUE(plain.running()) << "could not start " << c.program;

  auto transport = transportFor(c.projectVendor, domain, "interop_project");
  auto writer = transport->createWriter("rt/interop/to_plain", runtime::messageType<Twist>(), runtime::qos::stream());
  Collector<Twist> replies(*transport, "rt/interop/from_plain", runtime::qos::stream());
  ASSERT_TRUE(waitFor([&] { return writer->matchedReaders() == 1 && replies.reader->matchedWriters() == 1; }, 30s))
      << "the plain program never matched";

  Twist request = makeSample<Twist>(8);
  request.header().frame_id("probe");
  request.twist().linear().x(0.125);
  // The plain reader may match a little after our writer sees it: repeat until the first echo.
  ASSERT_TRUE(waitFor(
      [&] {
        writer->write(&request);
        return waitFor([&] { return replies.count() >= 1; }, 200ms);
      },
      30s))
      << "no echo from the plain program";

  Twist expected = request;
  expected.header().frame_id(std::string(c.prefix) + "probe");
  expected.twist().linear().x(0.25);
  EXPECT_TRUE(replies.first() == expected) << "the echo differs from the request beyond the documented changes";
  EXPECT_EQ(plain.terminate(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Programs, PlainVendorProgram,
    ::testing::Values(InteropCase{SONOSERVO_INTEROP_CYCLONE_ECHO, "cyclone_c:", runtime::Vendor::FastDds, 21},
                      InteropCase{SONOSERVO_INTEROP_CYCLONE_ECHO, "cyclone_c:", runtime::Vendor::CycloneDds, 22},
                      InteropCase{SONOSERVO_INTEROP_FASTDDS_ECHO, "fastdds:", runtime::Vendor::FastDds, 23},
                      InteropCase{SONOSERVO_INTEROP_FASTDDS_ECHO, "fastdds:", runtime::Vendor::CycloneDds, 24}),
    [](const auto& info) {
      const bool cyclonePlain = std::string(info.param.prefix) == "cyclone_c:";
      return std::string(cyclonePlain ? "PlainCycloneC" : "PlainFastDds") + "_Project" +
             (info.param.projectVendor == runtime::Vendor::FastDds ? "Fast" : "Cyclone");
    });

}  // namespace
}  // namespace sonoservo::test
