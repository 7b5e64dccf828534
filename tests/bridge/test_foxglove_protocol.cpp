// The Foxglove WebSocket protocol pieces (components/bridge/foxglove_protocol.hpp): the server's
// messages as the spec lays them out, and client requests parsed or refused with a reason.
#include <sonoservo/bridge/foxglove_protocol.hpp>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace sonoservo::bridge {
namespace {

using nlohmann::json;

TEST(FoxgloveProtocol, AdvertiseNamesCdrAndRos2msg) {
  const auto j = json::parse(advertiseJson({{7, "/probe/image", "sensor_msgs/msg/Image", "uint32 height\n"}}));
  EXPECT_EQ(j["op"], "advertise");
  ASSERT_EQ(j["channels"].size(), 1u);
  EXPECT_EQ(j["channels"][0]["id"], 7);
  EXPECT_EQ(j["channels"][0]["topic"], "/probe/image");
  EXPECT_EQ(j["channels"][0]["encoding"], "cdr");
  EXPECT_EQ(j["channels"][0]["schemaEncoding"], "ros2msg");
  EXPECT_EQ(j["channels"][0]["schema"], "uint32 height\n");
  EXPECT_EQ(json::parse(serverInfoJson("s", "1"))["op"], "serverInfo");
  EXPECT_EQ(json::parse(statusJson(2, "bad"))["level"], 2);
  EXPECT_EQ(json::parse(unadvertiseJson({1, 2}))["channelIds"], json::array({1, 2}));
}

TEST(FoxgloveProtocol, MessageDataFrameIsLittleEndian) {
  const std::vector<std::uint8_t> payload{0, 1, 2};
  const auto f = messageDataFrame(0x01020304u, 0x1122334455667788ull, payload);
  ASSERT_EQ(f.size(), 1u + 4 + 8 + 3);
  EXPECT_EQ(f[0], 0x01);
  EXPECT_EQ(f[1], 0x04);
  EXPECT_EQ(f[4], 0x01);
  EXPECT_EQ(f[5], 0x88);
  EXPECT_EQ(f[12], 0x11);
  EXPECT_EQ(f[13], 0);
  EXPECT_EQ(f[15], 2);
}

TEST(FoxgloveProtocol, ParsesSubscribeAndUnsubscribe) {
  const auto op =
      parseClientOp(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})");
  const auto& s = std::get<Subscribe>(op);
  ASSERT_EQ(s.subscriptions.size(), 2u);
  EXPECT_EQ(s.subscriptions[1].id, 1u);
  EXPECT_EQ(s.subscriptions[1].channelId, 5u);
  const auto u = std::get<Unsubscribe>(parseClientOp(R"({"op":"unsubscribe","subscriptionIds":[0,1]})"));
  EXPECT_EQ(u.subscriptionIds, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(std::get<OtherOp>(parseClientOp(R"({"op":"getParameters","parameterNames":[]})")).op, "getParameters");
}

TEST(FoxgloveProtocol, RefusesMalformedRequestsWithAReason) {
  const std::vector<std::pair<std::string, std::string>> bad{
      {"not json", "not a JSON object"},
      {"[1,2]", "not a JSON object"},
      {R"({"subscriptions":[]})", "no string 'op'"},
      {R"({"op":"subscribe"})", "needs an array 'subscriptions'"},
      {R"({"op":"subscribe","subscriptions":[{"id":"x","channelId":1}]})", "integer 'id'"},
      {R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})", "outside uint32"},
      {R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":4294967296}]})", "outside uint32"},
      {R"({"op":"unsubscribe","subscriptionIds":[1.5]})", "uint32"},
  };
  for (const auto& [text, reason] : bad) {
    try {
      parseClientOp(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ProtocolError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << text << ": " << e.what();
    }
  }
  std::string many = R"({"op":"unsubscribe","subscriptionIds":[)";
  for (int i = 0; i < 1100; ++i) many.append(i ? "," : "").append(std::to_string(i));
  many += "]}";
  EXPECT_THROW(parseClientOp(many), ProtocolError);
  EXPECT_THROW(parseClientOp(std::string(70000, ' ')), ProtocolError);
}

}  // namespace
}  // namespace sonoservo::bridge
