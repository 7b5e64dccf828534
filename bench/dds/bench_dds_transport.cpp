// One-way latency of the transport for the graph's payloads in the four writer -> reader vendor
// pairs (UDP loopback, one process, two participants), and in-container delivery (shared pointer
// through the intra-process bus and the component's executor) against the same hop over DDS.
// Each iteration writes one sample and waits until the reader's callback has it, so a figure
// includes serialisation, transport, deserialisation and the wake-up of the waiting thread.
// Counters p50_us / p99_us / max_us are per-iteration percentiles. BM_CrossProcessRoundTrip pings a
// child process (this executable run with --pong VENDOR DOMAIN) and reports RTT / 2.
#include <sonoservo/runtime/component_registry.hpp>
#include <sonoservo/runtime/container.hpp>
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <benchmark/benchmark.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <thread>

extern char** environ;

namespace {

using namespace sonoservo::runtime;
using Clock = std::chrono::steady_clock;
using Twist = geometry_msgs::msg::dds_::TwistStamped_;
using Image = sensor_msgs::msg::dds_::Image_;

/// Waits for the sample whose header.stamp.sec equals the expected sequence number.
class Arrivals {
 public:
  void arrived(int32_t sequence) {
    {
      std::lock_guard lock(mutex_);
      last_ = sequence;
    }
    changed_.notify_one();
  }
  bool waitFor(int32_t sequence, std::chrono::milliseconds timeout = std::chrono::milliseconds(2000)) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return last_ >= sequence; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int32_t last_ = -1;
};

void reportPercentiles(benchmark::State& state, std::vector<double>& micros, int lost) {
  if (micros.empty()) return;
  std::sort(micros.begin(), micros.end());
  auto at = [&](double q) { return micros[static_cast<size_t>(q * (micros.size() - 1))]; };
  state.counters["p50_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = micros.back();
  state.counters["lost"] = lost;
}

template <class T>
T payload();
template <>
Twist payload<Twist>() {
  return Twist();
}
template <>
Image payload<Image>() {
  Image image;
  image.width(640);
  image.height(480);
  image.step(640);
  image.encoding("mono8");
  image.data(std::vector<uint8_t>(640 * 480, 128));
  return image;
}

bool waitUntil(const std::function<bool()>& done) {
  const auto end = Clock::now() + std::chrono::seconds(20);
  while (!done()) {
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

/// Matching is seen at different moments on the two ends: ping (sequence 0) until the far end answers.
template <class T>
bool warmUp(RawWriter& writer, T& sample, Arrivals& arrivals) {
  sample.header().stamp().sec(0);
  return waitUntil([&] {
    writer.write(&sample);
    return arrivals.waitFor(0, std::chrono::milliseconds(200));
  });
}

template <class T>
void BM_DdsOneWay(benchmark::State& state) {
  const auto writerVendor = static_cast<Vendor>(state.range(0));
  const auto readerVendor = static_cast<Vendor>(state.range(1));
  const int domain = 180 + static_cast<int>(state.range(0) * 2 + state.range(1)) + (std::is_same_v<T, Image> ? 4 : 0);
  TransportOptions options;
  options.domain = domain;
  options.vendor = writerVendor;
  auto writerSide = makeTransport(options);
  options.vendor = readerVendor;
  auto readerSide = makeTransport(options);
  Arrivals arrivals;
  auto reader = readerSide->createReader(
      "rt/bench/payload", messageType<T>(), qos::stream(),
      [&](void* sample, const SampleMeta&) { arrivals.arrived(static_cast<T*>(sample)->header().stamp().sec()); });
  auto writer = writerSide->createWriter("rt/bench/payload", messageType<T>(), qos::stream());
  if (!waitUntil([&] { return writer->matchedReaders() == 1 && reader->matchedWriters() == 1; })) {
    state.SkipWithError("no match");
    return;
  }
  T sample = payload<T>();
  if (!warmUp(*writer, sample, arrivals)) {
    state.SkipWithError("no first delivery");
    return;
  }
  std::vector<double> micros;
  int lost = 0;
  int32_t sequence = 0;
  for (auto _ : state) {
    sample.header().stamp().sec(++sequence);
    const auto start = Clock::now();
    writer->write(&sample);
    if (!arrivals.waitFor(sequence)) ++lost;
    micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  reportPercentiles(state, micros, lost);
  state.SetLabel(std::string(vendorName(writerVendor)) + "->" + std::string(vendorName(readerVendor)));
}

// In-container delivery: a component publishes, another component's callback receives.
class BenchSink : public Component {
 public:
  explicit BenchSink(const ComponentOptions& options)
      : Component(options),
        subscription_(context().createSubscription<Image>(
            "bench/local", qos::stream(),
            [this](const std::shared_ptr<const Image>& image) { arrivals->arrived(image->header().stamp().sec()); })) {}
  static inline Arrivals* arrivals = nullptr;

 private:
  Subscription<Image> subscription_;
};

class BenchSource : public Component {
 public:
  explicit BenchSource(const ComponentOptions& options)
      : Component(options), publisher_(context().createPublisher<Image>("bench/local", qos::stream())) {}
  Publisher<Image> publisher_;
  bool connected(int readers) const { return publisher_.matchedReaders() >= readers; }
};

/// range(0) = 1: both components in one container (in-process); 0: in two containers (DDS).
void BM_ComponentHop(benchmark::State& state) {
  const bool sameContainer = state.range(0) == 1;
  const auto vendor = static_cast<Vendor>(state.range(1));
  ContainerOptions options;
  options.transport.vendor = vendor;
  // A fresh domain for every run (repetitions included): a second pair of Fast DDS containers
  // on the domain of the pair just destroyed, in the same process, did not match within the wait
  // (2026-12-17, repetitions 2 and 3 of BM_ComponentHop/0/0).
  static int runs = 0;
  options.transport.domain = 150 + runs++ % 28;  // 150..177: below the other benchmarks' domains
  Container first(options);
  Container second(options);
  Arrivals arrivals;
  BenchSink::arrivals = &arrivals;
  auto& source = dynamic_cast<BenchSource&>(first.load({"bench_source", "source", {}}));
  (sameContainer ? first : second).load({"bench_sink", "sink", {}});
  for (Container* c : {&first, &second}) {
    c->configureAll();
    c->activateAll();
  }
  if (!waitUntil([&] { return source.connected(1); })) {
    state.SkipWithError("no match");
    return;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Image image = payload<Image>();
  std::vector<double> micros;
  int lost = 0;
  int32_t sequence = 0;
  for (auto _ : state) {
    auto sample = std::make_shared<Image>(image);  // a producer makes a fresh frame each time
    sample->header().stamp().sec(++sequence);
    const auto start = Clock::now();
    source.publisher_.publish(std::shared_ptr<const Image>(std::move(sample)));
    if (!arrivals.waitFor(sequence)) ++lost;
    micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  reportPercentiles(state, micros, lost);
  state.SetLabel(std::string(sameContainer ? "in-process " : "dds ") + std::string(vendorName(vendor)) + " 640x480");
}

// Cross-process round trip: this process pings, a child process (this executable with --pong) echoes.
// Same-vendor pairs then really go over UDP loopback; one-way is reported as RTT / 2.
std::string selfPath;

int runPong(Vendor vendor, int domain) {
  TransportOptions options;
  options.vendor = vendor;
  options.domain = domain;
  options.participantName = "bench_pong";
  auto transport = makeTransport(options);
  auto twistBack = transport->createWriter("rt/bench/pong_twist", messageType<Twist>(), qos::stream());
  auto imageBack = transport->createWriter("rt/bench/pong_image", messageType<Image>(), qos::stream());
  auto twistIn = transport->createReader("rt/bench/ping_twist", messageType<Twist>(), qos::stream(),
                                         [&](void* sample, const SampleMeta&) { twistBack->write(sample); });
  auto imageIn = transport->createReader("rt/bench/ping_image", messageType<Image>(), qos::stream(),
                                         [&](void* sample, const SampleMeta&) { imageBack->write(sample); });
  for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));  // until the parent kills us
}

template <class T>
void BM_CrossProcessRoundTrip(benchmark::State& state) {
  const auto pingVendor = static_cast<Vendor>(state.range(0));
  const auto pongVendor = static_cast<Vendor>(state.range(1));
  const bool image = std::is_same_v<T, Image>;
  const int domain = 200 + static_cast<int>(state.range(0) * 2 + state.range(1)) + (image ? 4 : 0);
  std::string vendorArg(vendorName(pongVendor)), domainArg = std::to_string(domain), pongFlag = "--pong";
  char* argv[] = {selfPath.data(), pongFlag.data(), vendorArg.data(), domainArg.data(), nullptr};
  pid_t child = -1;
  if (posix_spawn(&child, selfPath.c_str(), nullptr, nullptr, argv, environ) != 0) {
    state.SkipWithError("cannot start the pong process");
    return;
  }
  {
    TransportOptions options;
    options.vendor = pingVendor;
    options.domain = domain;
    auto transport = makeTransport(options);
    const std::string suffix = image ? "image" : "twist";
    Arrivals arrivals;
    auto reader = transport->createReader(
        "rt/bench/pong_" + suffix, messageType<T>(), qos::stream(),
        [&](void* sample, const SampleMeta&) { arrivals.arrived(static_cast<T*>(sample)->header().stamp().sec()); });
    auto writer = transport->createWriter("rt/bench/ping_" + suffix, messageType<T>(), qos::stream());
    if (!waitUntil([&] { return writer->matchedReaders() == 1 && reader->matchedWriters() == 1; })) {
      state.SkipWithError("no match with the pong process");
    } else {
      T sample = payload<T>();
      if (!warmUp(*writer, sample, arrivals)) state.SkipWithError("no first echo");
      std::vector<double> micros;
      int lost = 0;
      int32_t sequence = 0;
      for (auto _ : state) {
        sample.header().stamp().sec(++sequence);
        const auto start = Clock::now();
        writer->write(&sample);
        if (!arrivals.waitFor(sequence)) ++lost;
        micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count() / 2.0);
      }
      reportPercentiles(state, micros, lost);  // one-way = RTT / 2
      state.SetLabel(std::string(vendorName(pingVendor)) + "<->" + std::string(vendorName(pongVendor)) +
                     " other process, one-way=RTT/2");
    }
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
}

void vendorPairs(benchmark::internal::Benchmark* b) {
  for (int w : {0, 1})
    for (int r : {0, 1}) b->Args({w, r});
}

}  // namespace

SONOSERVO_REGISTER_COMPONENT(BenchSink, "bench_sink")
SONOSERVO_REGISTER_COMPONENT(BenchSource, "bench_source")

BENCHMARK_TEMPLATE(BM_DdsOneWay, Twist)->Apply(vendorPairs)->UseRealTime()->Iterations(2000);
BENCHMARK_TEMPLATE(BM_DdsOneWay, Image)->Apply(vendorPairs)->UseRealTime()->Iterations(1000);
BENCHMARK(BM_ComponentHop)->Args({1, 0})->Args({0, 0})->Args({1, 1})->Args({0, 1})->UseRealTime()->Iterations(1000);

BENCHMARK_TEMPLATE(BM_CrossProcessRoundTrip, Twist)->Apply(vendorPairs)->UseRealTime()->Iterations(2000);
BENCHMARK_TEMPLATE(BM_CrossProcessRoundTrip, Image)->Apply(vendorPairs)->UseRealTime()->Iterations(1000);

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--pong") == 0) return runPong(parseVendor(argv[2]), std::atoi(argv[3]));
  selfPath = "/proc/self/exe";
  char resolved[4096];
  const ssize_t length = readlink("/proc/self/exe", resolved, sizeof resolved - 1);
  if (length > 0) selfPath.assign(resolved, static_cast<std::size_t>(length));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
