// A command writer process is SIGKILLed: the reader (either vendor) must report the lost
// liveliness (after the 500 ms lease) and the missed deadline (after 5 periods), in all four
// writer -> reader vendor pairs. The stop of a robot must come from the deadline (much earlier).
#include "typed_probe.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace sonoservo::test {
namespace {

using namespace std::chrono_literals;
using Kind = runtime::TransportEvent::Kind;
using Twist = geometry_msgs::msg::dds_::TwistStamped_;

class LivelinessAcrossVendors : public ::testing::TestWithParam<VendorPair> {};

TEST_P(LivelinessAcrossVendors, KilledWriterIsReportedNotAliveAndLate) {
  const VendorPair pair = GetParam();
  const int domain = testDomain(30 + pair.index);
  auto readerSide = transportFor(pair.reader, domain, "command_reader");
  Collector<Twist> reader(*readerSide, "rt/robot/cmd_twist", runtime::qos::command(100.0));

  std::string vendor(runtime::vendorName(pair.writer));
  std::string domainText = std::to_string(domain);
  std::string program = SONOSERVO_COMMAND_WRITER;
  char* argv[] = {program.data(), vendor.data(), domainText.data(), nullptr};
  pid_t child = -1;
  ASSERT_EQ(posix_spawn(&child, program.c_str(), nullptr, nullptr, argv, environ), 0);
  auto reap = [&] {
    kill(child, SIGKILL);
    int status;
    waitpid(child, &status, 0);
  };

  auto aliveWriters = [&] {
    int alive = -1;
    for (const auto& e : reader.events.snapshot())
      if (e.kind == Kind::LivelinessChanged) alive = e.count;
    return alive;
  };
  if (!waitFor([&] { return reader.count() >= 20 && aliveWriters() == 1; }, 30s)) {
    reap();
    FAIL() << "the writer process never delivered a live stream";
  }
  const int deadlineMissesBefore = reader.events.countOf(Kind::DeadlineMissed);
  const auto killedAt = std::chrono::steady_clock::now();
  reap();

  EXPECT_TRUE(waitFor([&] { return reader.events.countOf(Kind::DeadlineMissed) > deadlineMissesBefore; }, 5s))
      << "no deadline miss after the writer died";
  EXPECT_TRUE(waitFor([&] { return aliveWriters() == 0; }, 5s)) << "liveliness loss not reported";
  const double secondsToLiveliness = std::chrono::duration<double>(std::chrono::steady_clock::now() - killedAt).count();
  EXPECT_GT(secondsToLiveliness, 0.3) << "liveliness reported before the 500 ms lease could expire";
}

INSTANTIATE_TEST_SUITE_P(VendorPairs, LivelinessAcrossVendors, ::testing::ValuesIn(kVendorPairs),
                         [](const auto& info) { return pairName(info.param); });

}  // namespace
}  // namespace sonoservo::test
