#pragma once
// Building blocks for `sonoservo topic list | echo | hz` against a running graph of either vendor.
// Readers made here are best effort + volatile + no deadline, which matches every writer profile.
#include <sonoservo/runtime/message_type.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sonoservo::runtime {

struct DiscoveredTopic {
  std::string name;      ///< DDS topic name, e.g. "rt/probe/image"
  std::string typeName;  ///< DDS type name
  int writers = 0;
  int readers = 0;
  /// QoS offered by the first writer seen (reliability, durability, deadline, lifespan, liveliness
  /// lease; depth is not announced in discovery and stays 1); empty while no writer was seen.
  std::optional<QosProfile> offered;
};

/// A participant that only listens to discovery, for as long as it lives (record's topic finder).
class TopicWatcher {
 public:
  explicit TopicWatcher(const TransportOptions& options);  ///< throws std::runtime_error if DDS refuses
  ~TopicWatcher();
  TopicWatcher(const TopicWatcher&) = delete;
  TopicWatcher& operator=(const TopicWatcher&) = delete;
  /// Every topic seen so far, sorted by name.
  std::vector<DiscoveredTopic> topics();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Joins the domain with `options` (vendor, domain) for `listenFor` and reports every topic seen in
/// discovery, sorted by name (writers/readers of both vendors; the tool's own probe topics excluded).
std::vector<DiscoveredTopic> discoverTopics(const TransportOptions& options, std::chrono::milliseconds listenFor);

/// The MessageType of a type in idl/ by DDS type name, or nullptr (a type the project does not know).
const MessageType* findMessageType(std::string_view ddsTypeName);

/// Reader QoS that matches any writer: best effort, volatile, keep last `depth`, no deadline.
QosProfile observerQos(int depth = 10);

struct RateStatistics {
  std::size_t samples = 0;
  double rateHz = 0.0;        ///< (samples - 1) / (last - first)
  double meanPeriod = 0.0;    ///< s
  double minPeriod = 0.0;     ///< s
  double maxPeriod = 0.0;     ///< s
  double stddevPeriod = 0.0;  ///< s (population)
};

/// Statistics of arrival times (ascending); fewer than 2 arrivals give zero periods and rate.
RateStatistics rateOf(const std::vector<std::chrono::steady_clock::time_point>& arrivals);

/// Subscribes to `topic` for `window` and measures the arrival rate at this reader.
RateStatistics measureRate(Transport& transport, const std::string& topic, const MessageType& type,
                           std::chrono::milliseconds window);

}  // namespace sonoservo::runtime
