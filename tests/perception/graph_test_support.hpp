#pragma once
// Helpers for the graph component tests (perception and robot): domains 190-199 (base 150 + 40..49,
// moved by SONOSERVO_TEST_DOMAIN_BASE like tests/dds), vendors, bounded waits, a thread-safe
// sample collector and a periodic publisher thread.
#include <sonoservo/test/test_domain.hpp>
#include <sonoservo/runtime/container.hpp>
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace sonoservo::test {

/// index 0..9 -> offsets 40..49 of test_domain.hpp (190..199 with the default base).
inline int graphTestDomain(int index) { return testDomain(40 + index); }

inline std::string vendorLabel(runtime::Vendor vendor) {
  return vendor == runtime::Vendor::FastDds ? "fastdds" : "cyclonedds";
}

inline runtime::ContainerOptions containerOptions(runtime::Vendor vendor, int domain, const std::string& name) {
  runtime::ContainerOptions options;
  options.name = name;
  options.transport.vendor = vendor;
  options.transport.domain = domain;
  options.transport.participantName = name;
  return options;
}

inline std::unique_ptr<runtime::Transport> testTransport(runtime::Vendor vendor, int domain, const std::string& name) {
  runtime::TransportOptions options;
  options.vendor = vendor;
  options.domain = domain;
  options.participantName = name;
  return runtime::makeTransport(options);
}

inline bool waitUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout = std::chrono::seconds(15)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

/// Keeps every sample of one topic with its arrival time.
template <class T>
class Collector {
 public:
  struct Entry {
    T sample;
    std::chrono::steady_clock::time_point arrival;
  };
  Collector(runtime::Transport& transport, const std::string& topic, const runtime::QosProfile& qos)
      : reader_(transport.createReader(
            topic, runtime::messageType<T>(), qos, [this](void* sample, const runtime::SampleMeta&) {
              std::lock_guard lock(mutex_);
              entries_.push_back({std::move(*static_cast<T*>(sample)), std::chrono::steady_clock::now()});
            })) {}
  std::vector<Entry> entries() const {
    std::lock_guard lock(mutex_);
    return entries_;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return entries_.size();
  }
  void clear() {
    std::lock_guard lock(mutex_);
    entries_.clear();
  }
  int matchedWriters() const { return reader_->matchedWriters(); }

 private:
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
  std::unique_ptr<runtime::RawReader> reader_;
};

/// Calls `make()` and writes its sample every `period` on its own thread until stopped.
template <class T>
class PeriodicWriter {
 public:
  PeriodicWriter(runtime::Transport& transport, const std::string& topic, const runtime::QosProfile& qos)
      : writer_(transport.createWriter(topic, runtime::messageType<T>(), qos)) {}
  ~PeriodicWriter() { stop(); }
  void start(std::chrono::microseconds period, std::function<T()> make) {
    stop();
    running_ = true;
    thread_ = std::thread([this, period, make = std::move(make)] {
      auto next = std::chrono::steady_clock::now();
      while (running_) {
        const T sample = make();
        writer_->write(&sample);
        ++written_;
        next += period;
        std::this_thread::sleep_until(next);
      }
    });
  }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  void writeOnce(const T& sample) { writer_->write(&sample); }
  int matchedReaders() const { return writer_->matchedReaders(); }
  std::uint64_t written() const { return written_.load(); }

 private:
  std::unique_ptr<runtime::RawWriter> writer_;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> written_{0};
  std::thread thread_;
};

class VendorTest : public ::testing::TestWithParam<runtime::Vendor> {};

inline std::string vendorParamName(const ::testing::TestParamInfo<runtime::Vendor>& info) {
  return vendorLabel(info.param);
}

}  // namespace sonoservo::test
