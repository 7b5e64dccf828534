#pragma once
// A typed test reader on the raw transport: keeps copies of what it receives and the events it saw.
#include "dds_test_support.hpp"

#include <mutex>
#include <vector>

namespace sonoservo::test {

struct EventLog {
  mutable std::mutex mutex;
  std::vector<runtime::TransportEvent> events;
  runtime::EventHandler handler() {
    return [this](const runtime::TransportEvent& e) {
      std::lock_guard l(mutex);
      events.push_back(e);
    };
  }
  int countOf(runtime::TransportEvent::Kind kind) const {
    std::lock_guard l(mutex);
    int n = 0;
    for (const auto& e : events) n += e.kind == kind;
    return n;
  }
  std::vector<runtime::TransportEvent> snapshot() const {
    std::lock_guard l(mutex);
    return events;
  }
};

template <class T>
struct Collector {
  mutable std::mutex mutex;
  std::vector<T> received;
  EventLog events;
  std::unique_ptr<runtime::RawReader> reader;

  Collector(runtime::Transport& transport, const std::string& topic, const runtime::QosProfile& qos) {
    reader = transport.createReader(
        topic, runtime::messageType<T>(), qos,
        [this](void* sample, const runtime::SampleMeta&) {
          std::lock_guard l(mutex);
          received.push_back(*static_cast<const T*>(sample));
        },
        events.handler());
  }
  size_t count() const {
    std::lock_guard l(mutex);
    return received.size();
  }
  T first() const {
    std::lock_guard l(mutex);
    return received.front();
  }
};

inline std::unique_ptr<runtime::Transport> transportFor(runtime::Vendor vendor, int domain, const std::string& name) {
  runtime::TransportOptions options;
  options.vendor = vendor;
  options.domain = domain;
  options.participantName = name;
  return runtime::makeTransport(options);
}

struct VendorPair {
  runtime::Vendor writer;
  runtime::Vendor reader;
  int index;  ///< distinguishes the domains of the four pairs
};
inline std::string pairName(const VendorPair& p) {
  auto n = [](runtime::Vendor v) { return v == runtime::Vendor::FastDds ? "Fast" : "Cyclone"; };
  return std::string(n(p.writer)) + "To" + n(p.reader);
}
inline const VendorPair kVendorPairs[] = {
    {runtime::Vendor::FastDds, runtime::Vendor::FastDds, 0},
    {runtime::Vendor::CycloneDds, runtime::Vendor::CycloneDds, 1},
    {runtime::Vendor::FastDds, runtime::Vendor::CycloneDds, 2},
    {runtime::Vendor::CycloneDds, runtime::Vendor::FastDds, 3},
};

}  // namespace sonoservo::test
