// runtime::Logger: line format, level filter, and the throttle that keeps stream-rate problems
// readable (first occurrence at once, then one line per period with the repeats counted).
#include <sonoservo/runtime/logger.hpp>

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

namespace sonoservo::runtime {
namespace {

using namespace std::chrono_literals;

struct Captured {
  std::vector<std::string> lines;
  std::chrono::steady_clock::time_point now{};
  Logger make(LogLevel minimum = LogLevel::Debug) {
    return Logger(
        "servo", minimum, [this](const std::string& line) { lines.push_back(line); }, [this] { return now; });
  }
};

TEST(Logger, OneLineWithLevelAndName) {
  Captured c;
  Logger log = c.make();
  log.info("target 1 reached");
  log.error("callback failed: x");
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_EQ(c.lines[0], "[info] [servo] target 1 reached\n");
  EXPECT_EQ(c.lines[1], "[error] [servo] callback failed: x\n");
}

TEST(Logger, DropsLinesBelowItsLevel) {
  Captured c;
  Logger log = c.make(LogLevel::Warn);
  log.debug("d");
  log.info("i");
  log.throttled(LogLevel::Info, "k", "i");
  log.warn("w");
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0], "[warn] [servo] w\n");
}

TEST(Logger, ThrottleReportsFirstThenOncePerPeriodWithTheRepeats) {
  Captured c;
  Logger log = c.make();
  for (int frame = 0; frame < 100; ++frame) {  // 100 bad frames at 25 Hz: 4 s
    log.throttled(LogLevel::Warn, "bad frame", "bad frame " + std::to_string(frame));
    c.now += 40ms;
  }
  // frame 0 at t=0; then the first frame at or after 1 s, 2 s, 3 s (frames 25, 50, 75).
  ASSERT_EQ(c.lines.size(), 4u);
  EXPECT_EQ(c.lines[0], "[warn] [servo] bad frame 0\n");
  EXPECT_EQ(c.lines[1], "[warn] [servo] bad frame 25 (24 more since the last report)\n");
  EXPECT_EQ(c.lines[3], "[warn] [servo] bad frame 75 (24 more since the last report)\n");
}

TEST(Logger, KeysAreThrottledApart) {
  Captured c;
  Logger log = c.make();
  log.throttled(LogLevel::Warn, "a", "a1");
  log.throttled(LogLevel::Warn, "b", "b1");
  log.throttled(LogLevel::Warn, "a", "a2");  // within the period of a: left out
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_EQ(c.lines[1], "[warn] [servo] b1\n");
}

TEST(Logger, LinesOfManyThreadsStayWhole) {
  std::vector<std::string> lines;
  std::mutex mutex;
  Logger log("robot", LogLevel::Info, [&](const std::string& line) {
    std::lock_guard lock(mutex);  // the sink sees one complete line per call
    lines.push_back(line);
  });
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&log, t] {
      for (int i = 0; i < 200; ++i) log.info("thread " + std::to_string(t));
    });
  for (auto& thread : threads) thread.join();
  ASSERT_EQ(lines.size(), 800u);
  for (const auto& line : lines) EXPECT_EQ(line.rfind("[info] [robot] thread ", 0), 0u) << line;
}

}  // namespace
}  // namespace sonoservo::runtime
