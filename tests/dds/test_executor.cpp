// SerialExecutor: order, exceptions, timers, and independence of executors (a slow component must
// not delay another component's high-rate timer).
#include <sonoservo/runtime/executor.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <set>
#include <vector>

namespace sonoservo::runtime {
namespace {

using namespace std::chrono_literals;

SerialExecutor::Options named(const std::string& name) {
  SerialExecutor::Options options;
  options.name = name;
  return options;
}

TEST(SerialExecutor, RunsPostedTasksInOrderOnOneThread) {
  SerialExecutor executor(named("order"));
  std::vector<int> seen;
  std::set<std::thread::id> threads;
  for (int i = 0; i < 100; ++i)
    executor.post([&, i] {
      seen.push_back(i);
      threads.insert(std::this_thread::get_id());
    });
  executor.runSync([] {});
  ASSERT_EQ(seen.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(seen[i], i);
  EXPECT_EQ(threads.size(), 1u);
  EXPECT_EQ(threads.count(std::this_thread::get_id()), 0u);
}

TEST(SerialExecutor, RunSyncRethrowsAndTheExecutorSurvives) {
  SerialExecutor executor(named("throws"));
  EXPECT_THROW(executor.runSync([] { throw std::runtime_error("boom"); }), std::runtime_error);
  bool ran = false;
  executor.runSync([&] { ran = true; });
  EXPECT_TRUE(ran);
}

TEST(SerialExecutor, ThrowingCallbackIsReportedNotFatal) {
  std::promise<std::string> reported;
  SerialExecutor::Options options = named("reports");
  options.onError = [&](const std::string& what) { reported.set_value(what); };
  SerialExecutor executor(options);
  executor.post([] { throw std::runtime_error("segmentation failed"); });
  auto message = reported.get_future();
  ASSERT_EQ(message.wait_for(10s), std::future_status::ready);
  EXPECT_EQ(message.get(), "segmentation failed");
}

TEST(SerialExecutor, CancelledTimerStopsFiring) {
  SerialExecutor executor(named("cancel"));
  std::atomic<int> ticks{0};
  const auto id = executor.addTimer(1ms, [&] { ++ticks; });
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (ticks < 5 && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(1ms);
  ASSERT_GE(ticks.load(), 5);
  executor.cancelTimer(id);
  executor.runSync([] {});  // a tick in flight finishes before this
  const int after = ticks;
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(ticks.load(), after);
}

TEST(SerialExecutor, SlowWorkOnOneExecutorDoesNotStallAnothersTimer) {
  SerialExecutor segmentation(named("slow"));
  SerialExecutor streamer(named("streamer"));
  std::atomic<bool> slowRunning{false};
  std::atomic<int> ticksDuringSlowWork{0};
  streamer.addTimer(2ms, [&] {
    if (slowRunning) ++ticksDuringSlowWork;
  });
  segmentation.runSync([&] {
    slowRunning = true;
    std::this_thread::sleep_for(400ms);  // a 400 ms segmentation step
    slowRunning = false;
  });
  // 200 ticks are due; even a heavily loaded 2-core VM delivers far more than 20.
  EXPECT_GT(ticksDuringSlowWork.load(), 20);
}

TEST(SerialExecutor, RejectsNonPositiveTimerPeriods) {
  SerialExecutor executor(named("bad"));
  EXPECT_THROW(executor.addTimer(0ms, [] {}), std::invalid_argument);
}

TEST(SerialExecutor, PostAfterStopIsRefused) {
  SerialExecutor executor(named("stopped"));
  executor.stop();
  EXPECT_FALSE(executor.post([] {}));
  EXPECT_THROW(executor.runSync([] {}), std::runtime_error);
}

}  // namespace
}  // namespace sonoservo::runtime
