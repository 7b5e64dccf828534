#pragma once
// The Foxglove WebSocket protocol (subprotocol `foxglove.websocket.v1`, the subset a read-only
// bridge needs): the server's JSON messages (serverInfo, advertise, unadvertise, status), its binary
// Message Data frame, and the client's subscribe / unsubscribe requests. Pure functions, no sockets.
// Error policy: a malformed or oversized client message throws ProtocolError (the bridge answers
// with a status message and keeps the connection).
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace sonoservo::bridge {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";
inline constexpr std::size_t kMaxClientMessageBytes = 64 * 1024;
inline constexpr std::size_t kMaxSubscriptionsPerRequest = 1024;

class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A channel as advertised: a ROS 2 topic, cdr messages, its ros2msg schema.
struct ChannelInfo {
  std::uint32_t id = 0;
  std::string topic;       ///< "/probe/image"
  std::string schemaName;  ///< "sensor_msgs/msg/Image"
  std::string schema;      ///< ros2msg text (dependencies concatenated)
};

std::string serverInfoJson(const std::string& name, const std::string& sessionId);
std::string advertiseJson(const std::vector<ChannelInfo>& channels);
std::string unadvertiseJson(const std::vector<std::uint32_t>& channelIds);
/// level: 0 info, 1 warning, 2 error.
std::string statusJson(int level, const std::string& message);

/// Message Data: opcode 0x01, subscription id (uint32 LE), receive time (uint64 ns LE), payload.
std::vector<std::uint8_t> messageDataFrame(std::uint32_t subscriptionId, std::uint64_t receiveTimeNs,
                                           std::span<const std::uint8_t> payload);

struct Subscribe {
  struct Entry {
    std::uint32_t id;
    std::uint32_t channelId;
  };
  std::vector<Entry> subscriptions;
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscriptionIds;
};
struct OtherOp {
  std::string op;  ///< an op this server does not implement (answered with a status warning)
};
using ClientOp = std::variant<Subscribe, Unsubscribe, OtherOp>;

/// Parses a client's text message; throws ProtocolError (not JSON, no `op`, wrong field types,
/// ids out of uint32, more than kMaxSubscriptionsPerRequest entries, above kMaxClientMessageBytes).
ClientOp parseClientOp(const std::string& text);

}  // namespace sonoservo::bridge
