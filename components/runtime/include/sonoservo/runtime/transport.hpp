#pragma once
// Vendor-neutral DDS transport: one participant on one domain, creating type-erased writers and
// readers for fastddsgen message classes. Fast DDS carries them natively; Cyclone DDS carries their
// fastcdr bytes on a topic made from the idlc descriptor (research dds-feasibility §6), so a Fast
// container and a Cyclone container exchange the same C++ objects.
//
// Threading: a reader's SampleHandler and every EventHandler run on the vendor's listener thread;
// the sample pointer is valid only during the call (copy or move out what you keep).
#include <sonoservo/runtime/message_type.hpp>
#include <sonoservo/runtime/qos.hpp>
#include <sonoservo/runtime/vendor.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sonoservo::runtime {

/// Where DDS traffic goes. Both vendors use exactly one interface and unicast discovery through
/// the listed peers, never multicast. The default keeps everything on 127.0.0.1 (research §0); a
/// graph split across hosts names each host's own address and the other hosts as peers.
struct NetworkOptions {
  std::string interfaceAddress = "127.0.0.1";  ///< IPv4 address of the one interface to use
  /// Hosts (IPv4) where other participants may run. The interface's own address is always added,
  /// so participants on the same host find each other.
  std::vector<std::string> peers;
  bool isLoopback() const { return interfaceAddress == "127.0.0.1" && peers.empty(); }
  /// Peers plus the interface itself, without duplicates, in order.
  std::vector<std::string> discoveryPeers() const;
  /// Throws std::invalid_argument naming the bad address.
  void validate() const;
};

struct TransportOptions {
  Vendor vendor = Vendor::FastDds;
  int domain = 0;  ///< DDS domain id, [0, 232]; graphs on different domains never meet
  std::string participantName = "sonoservo";
  NetworkOptions network;  ///< default: all traffic on 127.0.0.1, unicast discovery, no multicast
  /// Throws std::invalid_argument naming the bad option.
  void validate() const;
};

struct SampleMeta {
  std::int64_t sourceTimestampNs = 0;   ///< writer's clock at write()
  std::uint64_t publicationHandle = 0;  ///< identifies the writer (compare with RawWriter::handle())
};

struct TransportEvent {
  enum class Kind {
    Matched,            ///< count = current number of matched peers
    DeadlineMissed,     ///< reader: requested deadline missed; writer: offered deadline missed
    IncompatibleQos,    ///< policy = name of the last incompatible policy (e.g. "RELIABILITY")
    LivelinessChanged,  ///< reader: count = alive writers
    LivelinessLost,     ///< writer failed to assert its liveliness
    SampleLost,
  };
  Kind kind;
  std::string topic;
  bool onReader = true;
  int count = 0;
  std::string policy;
};
std::string_view eventKindName(TransportEvent::Kind kind);

/// The handler may move out of *sample (it is the reader's scratch object, refilled by the next take).
using SampleHandler = std::function<void(void* sample, const SampleMeta& meta)>;
using EventHandler = std::function<void(const TransportEvent& event)>;

class RawWriter {
 public:
  virtual ~RawWriter() = default;
  /// Publishes a sample of the writer's MessageType (pointer to the generated class). Thread-safe.
  virtual void write(const void* sample) = 0;
  virtual int matchedReaders() const = 0;
  virtual std::uint64_t handle() const = 0;
  /// Reliable writers: blocks until every matched reader acknowledged what was written, or the
  /// timeout; true when all did (best-effort writers return true at once). Call before destroying a
  /// writer whose last samples must arrive (a player that exits after its last message).
  virtual bool waitForAcknowledgments(std::chrono::milliseconds timeout) = 0;
};

class RawReader {
 public:
  virtual ~RawReader() = default;
  virtual int matchedWriters() const = 0;
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual Vendor vendor() const = 0;
  virtual int domain() const = 0;
  /// Incompatible QoS is always logged to stderr (loudly) and also passed to `onEvent`.
  virtual std::unique_ptr<RawWriter> createWriter(const std::string& topic, const MessageType& type,
                                                  const QosProfile& qos, EventHandler onEvent = {}) = 0;
  virtual std::unique_ptr<RawReader> createReader(const std::string& topic, const MessageType& type,
                                                  const QosProfile& qos, SampleHandler onSample,
                                                  EventHandler onEvent = {}) = 0;
};

/// Creates the participant; throws std::runtime_error (naming vendor and domain) if DDS refuses.
std::unique_ptr<Transport> makeTransport(const TransportOptions& options);

/// Throws std::invalid_argument unless the name is a portable DDS topic name: non-empty, letters,
/// digits, '_' and '/' (ROS 2 style "rt/probe/image"), not starting with a digit.
void validateTopicName(const std::string& topic);

/// Name of a DDS QoS policy id (standard numbering, same in Fast DDS and Cyclone), e.g. 4 -> "DEADLINE".
std::string qosPolicyName(int policyId);

/// Logs an incompatible-QoS event to stderr in a form nobody overlooks.
void reportIncompatibleQos(Vendor vendor, const TransportEvent& event);

}  // namespace sonoservo::runtime
