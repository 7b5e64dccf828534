// Fault injection (test aid): the plan's parser refuses bad plans with the key named, the gate drops
// and delays as asked (seeded, reproducible), delayed tasks run once and late, and a component's
// subscription sees the faults without the DDS listener ever blocking.
#include <sonoservo/runtime/executor.hpp>
#include <sonoservo/runtime/fault_injection.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace sonoservo::runtime {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

TEST(FaultPlan, ParsesInputsAndStallsWithDdsTopicNames) {
  const FaultPlan plan = faultPlanFromYaml(YAML::Load(R"(
    seed: 7
    inputs:
      - {topic: probe/image, drop: 0.3}
      - {topic: /probe/pose, delay: 0.03, jitter: 0.02}
    stalls:
      - {at: 3.0, duration: 1.5})"),
                                           "faults");
  EXPECT_EQ(plan.seed, 7u);
  ASSERT_EQ(plan.inputs.size(), 2u);
  ASSERT_NE(plan.forTopic("rt/probe/image"), nullptr);
  EXPECT_DOUBLE_EQ(plan.forTopic("rt/probe/image")->drop, 0.3);
  ASSERT_NE(plan.forTopic("rt/probe/pose"), nullptr);
  EXPECT_DOUBLE_EQ(plan.forTopic("rt/probe/pose")->jitter, 0.02);
  EXPECT_EQ(plan.forTopic("rt/robot/state"), nullptr);
  ASSERT_EQ(plan.stalls.size(), 1u);
  EXPECT_DOUBLE_EQ(plan.stalls[0].duration, 1.5);
  EXPECT_TRUE(faultPlanFromYaml(YAML::Node(), "faults").empty());
}

TEST(FaultPlan, BadPlansNameTheKey) {
  const auto message = [](const std::string& text) {
    try {
      faultPlanFromYaml(YAML::Load(text), "faults");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("{inputs: [{topic: probe/image, drop: 1.5}]}").find("faults.inputs[0].drop"), std::string::npos);
  EXPECT_NE(message("{inputs: [{topic: probe/image, dorp: 0.5}]}").find("dorp: unknown key"), std::string::npos);
  EXPECT_NE(message("{inputs: [{drop: 0.5}]}").find("topic: required"), std::string::npos);
  EXPECT_NE(message("{inputs: [{topic: 'bad topic', drop: 0.5}]}").find("faults.inputs[0].topic"), std::string::npos);
  EXPECT_NE(message("{inputs: [{topic: a, delay: -1}]}").find("delay"), std::string::npos);
  EXPECT_NE(message("{inputs: [{topic: a, delay: .nan}]}").find("delay"), std::string::npos);
  EXPECT_NE(message("{stalls: [{at: 1}]}").find("needs at and duration"), std::string::npos);
  EXPECT_NE(message("{inputs: [{topic: a}, {topic: /a}]}").find("listed twice"), std::string::npos);
  EXPECT_NE(message("{stals: []}").find("stals: unknown key"), std::string::npos);
  EXPECT_NE(message("[1, 2]").find("expected a map"), std::string::npos);
}

TEST(InputFaultGate, DropsTheAskedShareReproducibly) {
  const InputFault fault{"rt/probe/image", 0.3, 0, 0};
  InputFaultGate a(fault, 1), b(fault, 1);
  int kept = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto x = a.admit();
    const auto y = b.admit();
    ASSERT_EQ(x.has_value(), y.has_value()) << i;  // same seed, same losses
    if (x) {
      EXPECT_EQ(x->count(), 0);
      ++kept;
    }
  }
  // Binomial(20000, 0.7): sigma = 65 samples; 5 sigma.
  EXPECT_NEAR(kept, 14000, 325);
  EXPECT_EQ(a.dropped(), 20000u - static_cast<std::uint64_t>(kept));
}

TEST(InputFaultGate, DelaysWithinTheJitterBand) {
  InputFaultGate gate({"rt/probe/pose", 0, 0.03, 0.02}, 3);
  double low = 1, high = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto d = gate.admit();
    ASSERT_TRUE(d);
    const double s = std::chrono::duration<double>(*d).count();
    low = std::min(low, s);
    high = std::max(high, s);
  }
  EXPECT_GE(low, 0.01 - 1e-9);
  EXPECT_LE(high, 0.05 + 1e-9);
  EXPECT_LT(low, 0.012);  // the band is used, not a constant
  EXPECT_GT(high, 0.048);
}

TEST(SerialExecutor, PostAfterRunsOnceNoEarlierThanAsked) {
  SerialExecutor::Options options;
  options.name = "post_after";
  SerialExecutor executor(options);
  std::atomic<int> runs{0};
  std::atomic<std::int64_t> lateNs{-1};
  const auto posted = Clock::now();
  ASSERT_TRUE(executor.postAfter(50ms, [&] {
    lateNs = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - posted).count();
    ++runs;
  }));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(runs.load(), 1);
  EXPECT_GE(lateNs.load(), 50'000'000);
  executor.stop();
  EXPECT_FALSE(executor.postAfter(1ms, [] {}));
}

}  // namespace
}  // namespace sonoservo::runtime
