#include <sonoservo/runtime/transport.hpp>

#include "cyclone_transport.hpp"
#include "fastdds_transport.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <sonoservo/runtime/logger.hpp>
#include <stdexcept>

namespace sonoservo::runtime {

void TransportOptions::validate() const {
  // 232 is the largest domain whose RTPS ports (7400 + 250 * domain + ...) fit in 16 bits.
  if (domain < 0 || domain > 232)
    throw std::invalid_argument("DDS domain must be in [0, 232], got " + std::to_string(domain));
  if (participantName.empty()) throw std::invalid_argument("participant name must not be empty");
  network.validate();
}

namespace {
bool isIPv4Address(const std::string& text) {
  in_addr parsed{};
  return inet_pton(AF_INET, text.c_str(), &parsed) == 1;
}
}  // namespace

void NetworkOptions::validate() const {
  if (!isIPv4Address(interfaceAddress))
    throw std::invalid_argument("DDS interface must be an IPv4 address (e.g. 127.0.0.1), got '" + interfaceAddress +
                                "'");
  for (const auto& peer : peers)
    if (!isIPv4Address(peer)) throw std::invalid_argument("DDS peer must be an IPv4 address, got '" + peer + "'");
}

std::vector<std::string> NetworkOptions::discoveryPeers() const {
  std::vector<std::string> all = peers;
  all.push_back(interfaceAddress);
  std::vector<std::string> unique;
  for (const auto& peer : all)
    if (std::find(unique.begin(), unique.end(), peer) == unique.end()) unique.push_back(peer);
  return unique;
}

void validateTopicName(const std::string& topic) {
  const bool wellFormed = !topic.empty() && !std::isdigit(static_cast<unsigned char>(topic[0])) &&
                          std::all_of(topic.begin(), topic.end(), [](char c) {
                            return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/';
                          });
  if (!wellFormed)
    throw std::invalid_argument("invalid topic name '" + topic +
                                "' (use letters, digits, '_' and '/', e.g. rt/probe/image)");
}

std::string_view eventKindName(TransportEvent::Kind kind) {
  switch (kind) {
    case TransportEvent::Kind::Matched: return "matched";
    case TransportEvent::Kind::DeadlineMissed: return "deadline missed";
    case TransportEvent::Kind::IncompatibleQos: return "incompatible QoS";
    case TransportEvent::Kind::LivelinessChanged: return "liveliness changed";
    case TransportEvent::Kind::LivelinessLost: return "liveliness lost";
    case TransportEvent::Kind::SampleLost: return "sample lost";
  }
  return "unknown";
}

std::string qosPolicyName(int policyId) {
  // DDS 1.4 QosPolicyId_t numbering; both vendors use it (checked by static_asserts in their TUs).
  static const char* const names[] = {"INVALID",
                                      "USER_DATA",
                                      "DURABILITY",
                                      "PRESENTATION",
                                      "DEADLINE",
                                      "LATENCY_BUDGET",
                                      "OWNERSHIP",
                                      "OWNERSHIP_STRENGTH",
                                      "LIVELINESS",
                                      "TIME_BASED_FILTER",
                                      "PARTITION",
                                      "RELIABILITY",
                                      "DESTINATION_ORDER",
                                      "HISTORY",
                                      "RESOURCE_LIMITS",
                                      "ENTITY_FACTORY",
                                      "WRITER_DATA_LIFECYCLE",
                                      "READER_DATA_LIFECYCLE",
                                      "TOPIC_DATA",
                                      "GROUP_DATA",
                                      "TRANSPORT_PRIORITY",
                                      "LIFESPAN",
                                      "DURABILITY_SERVICE",
                                      "DATA_REPRESENTATION",
                                      "TYPE_CONSISTENCY_ENFORCEMENT"};
  if (policyId >= 0 && policyId < static_cast<int>(std::size(names))) return names[policyId];
  return "POLICY_" + std::to_string(policyId);
}

void reportIncompatibleQos(Vendor vendor, const TransportEvent& event) {
  runtimeLogger().error("*** INCOMPATIBLE QoS on topic '" + event.topic + "' (" + std::string(vendorName(vendor)) +
                        " " + (event.onReader ? "reader" : "writer") + "): policy " + event.policy + ", " +
                        std::to_string(event.count) +
                        " incompatible peer(s) - this endpoint will NOT receive/deliver data from/to them ***");
}

std::unique_ptr<Transport> makeTransport(const TransportOptions& options) {
  options.validate();
  if (options.vendor == Vendor::FastDds) return std::make_unique<FastDdsTransport>(options);
  return std::make_unique<CycloneTransport>(options);
}

}  // namespace sonoservo::runtime
