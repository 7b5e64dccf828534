// Component runtime: registration by name, parameter errors at load, lifecycle gating, in-process
// delivery without serialisation, and a mixed-vendor graph of containers.
#include "typed_probe.hpp"

#include <sonoservo/runtime/component_registry.hpp>
#include <sonoservo/runtime/container.hpp>

#include <gtest/gtest.h>

namespace sonoservo::test {
namespace {

using namespace std::chrono_literals;
using runtime::Component;
using runtime::ComponentOptions;
using runtime::ComponentSpec;
using runtime::Container;
using runtime::ContainerOptions;
using runtime::LifecycleState;
using Twist = geometry_msgs::msg::dds_::TwistStamped_;

/// Publishes on demand from the test thread.
class TwistSource : public Component {
 public:
  explicit TwistSource(const ComponentOptions& options)
      : Component(options),
        publisher_(context().createPublisher<Twist>(
            options.parameters.declare<std::string>("topic", "test/twist", runtime::check::notEmpty()),
            runtime::qos::stream())) {}
  bool send(const std::shared_ptr<const Twist>& twist) { return publisher_.publish(twist); }
  int matchedReaders() const { return publisher_.matchedReaders(); }

 private:
  runtime::Publisher<Twist> publisher_;
};

/// Keeps every sample it is given (the pointers, to check for in-process zero copy).
class TwistRecorder : public Component {
 public:
  explicit TwistRecorder(const ComponentOptions& options)
      : Component(options),
        subscription_(context().createSubscription<Twist>(
            options.parameters.declare<std::string>("topic", "test/twist"), runtime::qos::stream(),
            [this](const std::shared_ptr<const Twist>& twist) {
              std::lock_guard lock(mutex_);
              received_.push_back(twist);
            })) {}
  std::vector<std::shared_ptr<const Twist>> received() const {
    std::lock_guard lock(mutex_);
    return received_;
  }
  int matchedWriters() const { return subscription_.matchedWriters(); }

 private:
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<const Twist>> received_;
  runtime::Subscription<Twist> subscription_;
};

/// Scales linear.x by `gain` and republishes: a thin component as the real ones will be.
class TwistScaler : public Component {
 public:
  explicit TwistScaler(const ComponentOptions& options)
      : Component(options),
        gain_(options.parameters.declare<double>("gain", 2.0, runtime::check::positive<double>())),
        output_(context().createPublisher<Twist>(options.parameters.declare<std::string>("output", "test/scaled"),
                                                 runtime::qos::stream())),
        input_(context().createSubscription<Twist>(options.parameters.declare<std::string>("input", "test/twist"),
                                                   runtime::qos::stream(),
                                                   [this](const std::shared_ptr<const Twist>& twist) {
                                                     auto scaled = std::make_shared<Twist>(*twist);
                                                     scaled->twist().linear().x(twist->twist().linear().x() * gain_);
                                                     output_.publish(std::shared_ptr<const Twist>(std::move(scaled)));
                                                   })) {}

  bool connected() const { return output_.matchedReaders() >= 1 && input_.matchedWriters() >= 1; }

 private:
  double gain_;
  runtime::Publisher<Twist> output_;
  runtime::Subscription<Twist> input_;
};

}  // namespace
}  // namespace sonoservo::test

SONOSERVO_REGISTER_COMPONENT(sonoservo::test::TwistSource, "test_twist_source")
SONOSERVO_REGISTER_COMPONENT(sonoservo::test::TwistRecorder, "test_twist_recorder")
SONOSERVO_REGISTER_COMPONENT(sonoservo::test::TwistScaler, "test_twist_scaler")

namespace sonoservo::test {
namespace {

ContainerOptions containerOn(runtime::Vendor vendor, int domainIndex, const std::string& name) {
  ContainerOptions options;
  options.name = name;
  options.transport.vendor = vendor;
  options.transport.domain = testDomain(domainIndex);
  options.transport.participantName = name;
  return options;
}

std::shared_ptr<const Twist> twistWithX(double x) {
  auto twist = std::make_shared<Twist>(makeSample<Twist>(1));
  twist->twist().linear().x(x);
  return twist;
}

TEST(Components, LoadErrorsNameTheProblem) {
  Container container(containerOn(runtime::Vendor::FastDds, 16, "errors"));
  try {
    container.load({"no_such_component", "x", {}});
    FAIL() << "unknown type accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("test_twist_scaler"), std::string::npos) << "registered types not listed";
  }
  EXPECT_THROW(container.load({"test_twist_scaler", "bad_gain", YAML::Load("{gain: -2}")}), runtime::ParameterError);
  try {
    container.load({"test_twist_scaler", "typo", YAML::Load("{gian: 2}")});
    FAIL() << "misspelt parameter accepted";
  } catch (const runtime::ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("'gian'"), std::string::npos) << error.what();
  }
  container.load({"test_twist_scaler", "ok", {}});
  EXPECT_THROW(container.load({"test_twist_scaler", "ok", {}}), std::invalid_argument) << "duplicate name accepted";
  EXPECT_EQ(container.componentNames(), std::vector<std::string>{"ok"});
}

TEST(Components, LifecycleFollowsRos2ManagedNodes) {
  Container container(containerOn(runtime::Vendor::CycloneDds, 17, "lifecycle"));
  Component& scaler = container.load({"test_twist_scaler", "scaler", {}});
  EXPECT_EQ(scaler.state(), LifecycleState::Unconfigured);
  EXPECT_THROW(scaler.activate(), runtime::LifecycleError);
  container.configureAll();
  EXPECT_EQ(scaler.state(), LifecycleState::Inactive);
  container.activateAll();
  EXPECT_EQ(scaler.state(), LifecycleState::Active);
  container.deactivateAll();
  EXPECT_EQ(scaler.state(), LifecycleState::Inactive);
  container.shutdownAll();
  EXPECT_EQ(scaler.state(), LifecycleState::Finalized);
  EXPECT_THROW(scaler.configure(), runtime::LifecycleError);
}

TEST(Components, InProcessDeliveryIsZeroCopyGatedAndNotDuplicated) {
  Container container(containerOn(runtime::Vendor::FastDds, 18, "local"));
  auto& source = dynamic_cast<TwistSource&>(container.load({"test_twist_source", "source", {}}));
  auto& recorder = dynamic_cast<TwistRecorder&>(container.load({"test_twist_recorder", "recorder", {}}));
  container.configureAll();
  // Another process's reader on the same topic forces the DDS write too: the local recorder must
  // still get each sample once (its DDS reader drops samples of local writers).
  auto remote = transportFor(runtime::Vendor::CycloneDds, testDomain(18), "remote");
  std::atomic<int> remoteCount{0};
  auto remoteReader = remote->createReader("rt/test/twist", runtime::messageType<Twist>(), runtime::qos::stream(),
                                           [&](void*, const runtime::SampleMeta&) { ++remoteCount; });
  ASSERT_TRUE(waitFor([&] { return source.matchedReaders() >= 2 && remoteReader->matchedWriters() >= 1; }));

  EXPECT_FALSE(source.send(twistWithX(0.1))) << "an inactive component published";
  container.activateAll();
  const auto first = twistWithX(1.0);
  const auto second = twistWithX(2.0);
  ASSERT_TRUE(source.send(first));
  ASSERT_TRUE(source.send(second));
  ASSERT_TRUE(waitFor([&] { return recorder.received().size() >= 2 && remoteCount >= 2; }));
  std::this_thread::sleep_for(300ms);  // a duplicate via DDS would arrive by now
  const auto received = recorder.received();
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(received[0].get(), first.get()) << "in-process delivery copied or serialised the sample";
  EXPECT_EQ(received[1].get(), second.get());
  EXPECT_EQ(remoteCount.load(), 2);
}

TEST(Components, SamplesWaitWhileInactiveAndArriveOnActivation) {
  Container container(containerOn(runtime::Vendor::CycloneDds, 19, "mailbox"));
  auto& recorder = dynamic_cast<TwistRecorder&>(container.load({"test_twist_recorder", "recorder", {}}));
  container.configureAll();
  auto other = transportFor(runtime::Vendor::FastDds, testDomain(19), "other");
  auto writer = other->createWriter("rt/test/twist", runtime::messageType<Twist>(), runtime::qos::stream());
  ASSERT_TRUE(waitFor([&] { return writer->matchedReaders() == 1 && recorder.matchedWriters() == 1; }));
  const Twist sent = *twistWithX(3.0);
  writer->write(&sent);
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(recorder.received().empty()) << "callback ran while inactive";
  container.activateAll();
  ASSERT_TRUE(waitFor([&] { return recorder.received().size() == 1; }));
  EXPECT_TRUE(*recorder.received()[0] == sent);
}

TEST(Components, MixedVendorGraphOfContainers) {
  // perception-like container on Fast DDS, control-like container on Cyclone DDS.
  Container fast(containerOn(runtime::Vendor::FastDds, 20, "fast_side"));
  Container cyclone(containerOn(runtime::Vendor::CycloneDds, 20, "cyclone_side"));
  auto& source = dynamic_cast<TwistSource&>(fast.load({"test_twist_source", "source", {}}));
  auto& recorder =
      dynamic_cast<TwistRecorder&>(fast.load({"test_twist_recorder", "recorder", YAML::Load("{topic: test/scaled}")}));
  auto& scaler = dynamic_cast<TwistScaler&>(cyclone.load({"test_twist_scaler", "scaler", YAML::Load("{gain: 4.0}")}));
  for (Container* c : {&fast, &cyclone}) {
    c->configureAll();
    c->activateAll();
  }
  // Both ends of both hops matched (a volatile reader that matched late would miss the sample).
  ASSERT_TRUE(
      waitFor([&] { return source.matchedReaders() >= 1 && recorder.matchedWriters() >= 1 && scaler.connected(); }));
  ASSERT_TRUE(source.send(twistWithX(0.25)));
  ASSERT_TRUE(waitFor([&] { return recorder.received().size() >= 1; }));
  EXPECT_DOUBLE_EQ(recorder.received()[0]->twist().linear().x(), 1.0);
  EXPECT_TRUE(recorder.received()[0]->header() == twistWithX(0)->header()) << "other fields must pass unchanged";
}

}  // namespace
}  // namespace sonoservo::test
