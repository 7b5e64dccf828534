#include <sonoservo/bridge/foxglove_protocol.hpp>

#include <nlohmann/json.hpp>

namespace sonoservo::bridge {

using nlohmann::json;

std::string serverInfoJson(const std::string& name, const std::string& sessionId) {
  return json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", json::array()},
              {"metadata", json::object()},
              {"sessionId", sessionId}}
      .dump();
}

std::string advertiseJson(const std::vector<ChannelInfo>& channels) {
  json list = json::array();
  for (const auto& c : channels)
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", "cdr"},
                    {"schemaName", c.schemaName},
                    {"schema", c.schema},
                    {"schemaEncoding", "ros2msg"}});
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string unadvertiseJson(const std::vector<std::uint32_t>& channelIds) {
  return json{{"op", "unadvertise"}, {"channelIds", channelIds}}.dump();
}

std::string statusJson(int level, const std::string& message) {
  return json{{"op", "status"}, {"level", level}, {"message", message}}.dump();
}

std::vector<std::uint8_t> messageDataFrame(std::uint32_t subscriptionId, std::uint64_t receiveTimeNs,
                                           std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> frame;
  frame.reserve(1 + 4 + 8 + payload.size());
  frame.push_back(0x01);
  for (int i = 0; i < 4; ++i) frame.push_back(static_cast<std::uint8_t>(subscriptionId >> (8 * i)));
  for (int i = 0; i < 8; ++i) frame.push_back(static_cast<std::uint8_t>(receiveTimeNs >> (8 * i)));
  frame.insert(frame.end(), payload.begin(), payload.end());
  return frame;
}

namespace {

std::uint32_t idField(const json& entry, const char* key, const char* op) {
  if (!entry.is_object() || !entry.contains(key) || !entry[key].is_number_integer())
    throw ProtocolError(std::string(op) + ": every entry needs an integer '" + key + "'");
  const auto value = entry[key].get<std::int64_t>();
  if (value < 0 || value > 0xffffffffLL) throw ProtocolError(std::string(op) + ": '" + key + "' outside uint32");
  return static_cast<std::uint32_t>(value);
}

const json& arrayField(const json& message, const char* key, const char* op) {
  if (!message.contains(key) || !message[key].is_array())
    throw ProtocolError(std::string(op) + ": needs an array '" + key + "'");
  if (message[key].size() > kMaxSubscriptionsPerRequest)
    throw ProtocolError(std::string(op) + ": more than " + std::to_string(kMaxSubscriptionsPerRequest) + " entries");
  return message[key];
}

}  // namespace

ClientOp parseClientOp(const std::string& text) {
  if (text.size() > kMaxClientMessageBytes)
    throw ProtocolError("client message of " + std::to_string(text.size()) + " bytes (limit " +
                        std::to_string(kMaxClientMessageBytes) + ")");
  const json message = json::parse(text, nullptr, false);
  if (message.is_discarded() || !message.is_object()) throw ProtocolError("client message is not a JSON object");
  if (!message.contains("op") || !message["op"].is_string()) throw ProtocolError("client message has no string 'op'");
  const std::string op = message["op"].get<std::string>();
  if (op == "subscribe") {
    Subscribe s;
    for (const auto& e : arrayField(message, "subscriptions", "subscribe"))
      s.subscriptions.push_back({idField(e, "id", "subscribe"), idField(e, "channelId", "subscribe")});
    return s;
  }
  if (op == "unsubscribe") {
    Unsubscribe u;
    for (const auto& e : arrayField(message, "subscriptionIds", "unsubscribe")) {
      if (!e.is_number_integer() || e.get<std::int64_t>() < 0 || e.get<std::int64_t>() > 0xffffffffLL)
        throw ProtocolError("unsubscribe: subscription ids must be uint32");
      u.subscriptionIds.push_back(static_cast<std::uint32_t>(e.get<std::int64_t>()));
    }
    return u;
  }
  return OtherOp{op};
}

}  // namespace sonoservo::bridge
