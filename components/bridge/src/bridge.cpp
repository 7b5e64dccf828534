#include <sonoservo/bridge/bridge.hpp>

#include <sonoservo/bridge/foxglove_protocol.hpp>
#include <sonoservo/bridge/web_assets.hpp>
#include <sonoservo/bridge/websocket_server.hpp>
#include <sonoservo/msgs/ros2_schema.hpp>
#include <sonoservo/runtime/raw_message.hpp>
#include <sonoservo/runtime/topic_tools.hpp>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <set>

namespace sonoservo::bridge {

void BridgeOptions::validate() const {
  transport.validate();
  if (port < 0 || port > 65535)
    throw std::invalid_argument("bridge: port " + std::to_string(port) + " outside 0..65535");
  if (maxClientBufferBytes < (1u << 16)) throw std::invalid_argument("bridge: client buffer below 64 KiB");
  runtime::NetworkOptions n;
  n.interfaceAddress = address;
  n.validate();  // an IPv4 address
}

namespace {

std::uint64_t wallNs() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

std::string rosTopic(const std::string& dds) { return dds.starts_with("rt/") ? dds.substr(2) : "/" + dds; }

struct Channel {
  ChannelInfo info;
  std::string ddsTopic;
  const runtime::MessageType* type = nullptr;
  runtime::QosProfile offered;
  std::set<std::pair<std::uint64_t, std::uint32_t>> subscribers;  // (connection, its subscription id)
  std::unique_ptr<runtime::RawReader> reader;                     // while anyone subscribes
  bool subscribedBy(std::uint64_t client) const {
    const auto it = subscribers.lower_bound({client, 0});
    return it != subscribers.end() && it->first == client;
  }
};

}  // namespace

struct Bridge::Impl {
  explicit Impl(BridgeOptions o)
      : options(std::move(o)), watcher(options.transport), transport(runtime::makeTransport(options.transport)) {
    WebSocketHandlers h;
    h.onOpen = [this](std::uint64_t c) { onOpen(c); };
    h.onClose = [this](std::uint64_t c) { onClose(c); };
    h.onText = [this](std::uint64_t c, const std::string& text) { onText(c, text); };
    h.onHttp = [](const std::string& path) { return webAsset(path); };
    server = std::make_unique<WebSocketServer>(options.address, options.port, kSubprotocol,
                                               options.maxClientBufferBytes, std::move(h));
    server->start();  // now that `server` is set: the handlers use it
  }
  ~Impl() {
    // Readers first (no more forward() once they are gone; destroyed without the lock, they wait
    // for a running callback), then the server.
    std::map<std::uint32_t, std::unique_ptr<Channel>> gone;
    {
      std::lock_guard<std::mutex> lock(mutex);
      gone.swap(channels);
    }
    gone.clear();
    server.reset();
  }

  BridgeOptions options;
  runtime::TopicWatcher watcher;
  std::unique_ptr<runtime::Transport> transport;
  std::unique_ptr<WebSocketServer> server;
  // Guards channels and clients. Never held while a reader is created or destroyed: DDS calls
  // forward() (which takes it) from its own threads with its own locks held, and Cyclone may
  // deliver a latched sample on the thread that creates the reader.
  mutable std::mutex mutex;
  std::map<std::uint32_t, std::unique_ptr<Channel>> channels;  // by channel id
  std::set<std::string> known;                                 // DDS topics advertised or refused
  std::set<std::uint64_t> clients;
  std::uint32_t nextChannel = 1;
  std::atomic<std::uint64_t> forwarded{0};
  const std::string sessionId = std::to_string(wallNs());

  std::vector<ChannelInfo> infos() const {
    std::vector<ChannelInfo> out;
    for (const auto& [id, c] : channels) out.push_back(c->info);
    return out;
  }

  void onOpen(std::uint64_t client) {
    server->sendText(client, serverInfoJson("sonoservo bridge", sessionId));
    std::lock_guard<std::mutex> lock(mutex);
    clients.insert(client);
    server->sendText(client, advertiseJson(infos()));
  }

  void onClose(std::uint64_t client) {
    std::vector<std::unique_ptr<runtime::RawReader>> idle;
    {
      std::lock_guard<std::mutex> lock(mutex);
      clients.erase(client);
      for (auto& [id, c] : channels) {
        std::erase_if(c->subscribers, [&](const auto& s) { return s.first == client; });
        if (c->subscribers.empty() && c->reader) idle.push_back(std::move(c->reader));
      }
    }
  }  // idle readers destroyed here, without the lock

  void onText(std::uint64_t client, const std::string& text) {
    std::vector<std::unique_ptr<runtime::RawReader>> idle;
    std::vector<std::uint32_t> needReader;
    try {
      const ClientOp op = parseClientOp(text);
      std::lock_guard<std::mutex> lock(mutex);
      if (const auto* s = std::get_if<Subscribe>(&op)) {
        for (const auto& e : s->subscriptions)
          if (subscribe(client, e.id, e.channelId)) needReader.push_back(e.channelId);
      } else if (const auto* u = std::get_if<Unsubscribe>(&op)) {
        for (const auto id : u->subscriptionIds) unsubscribe(client, id, idle);
      } else {
        server->sendText(client,
                         statusJson(1, "op '" + std::get<OtherOp>(op).op + "' is not supported (read-only bridge)"));
      }
    } catch (const ProtocolError& e) {
      server->sendText(client, statusJson(2, e.what()));
    }
    for (const auto id : needReader) startReader(client, id);
  }

  /// Records the subscription; true when its channel has no reader yet. Mutex held.
  bool subscribe(std::uint64_t client, std::uint32_t subscription, std::uint32_t channelId) {
    const auto it = channels.find(channelId);
    if (it == channels.end()) {
      server->sendText(client, statusJson(2, "subscribe: unknown channel " + std::to_string(channelId)));
      return false;
    }
    for (const auto& [id, c] : channels)
      if (c->subscribers.contains({client, subscription})) {
        server->sendText(client,
                         statusJson(2, "subscribe: subscription id " + std::to_string(subscription) + " in use"));
        return false;
      }
    Channel& c = *it->second;
    if (c.subscribedBy(client)) {  // the protocol allows one subscription per channel and client
      server->sendText(client, statusJson(2, "subscribe: already subscribed to channel " + std::to_string(channelId)));
      return false;
    }
    c.subscribers.insert({client, subscription});
    return !c.reader;
  }

  /// Creates a channel's reader without the mutex, then installs it (or drops it if everyone left).
  void startReader(std::uint64_t client, std::uint32_t channelId) {
    std::string topic;
    const runtime::MessageType* type = nullptr;
    runtime::QosProfile q;  // the writer's reliability and durability (latched state reaches late clients)
    {
      std::lock_guard<std::mutex> lock(mutex);
      const auto it = channels.find(channelId);
      if (it == channels.end() || it->second->reader) return;
      topic = it->second->ddsTopic;
      type = it->second->type;
      q.reliability = it->second->offered.reliability;
      q.durability = it->second->offered.durability;
      q.depth = 5;
    }
    std::unique_ptr<runtime::RawReader> reader;
    try {
      reader = transport->createReader(topic, runtime::rawMessageType(*type), q,
                                       [this, channelId](void* sample, const runtime::SampleMeta&) {
                                         forward(channelId, static_cast<runtime::RawSample*>(sample)->cdr);
                                       });
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex);
      if (const auto it = channels.find(channelId); it != channels.end())
        std::erase_if(it->second->subscribers, [&](const auto& s) { return s.first == client; });
      server->sendText(client, statusJson(2, std::string("subscription failed: ") + e.what()));
      return;
    }
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = channels.find(channelId);
    if (it != channels.end() && !it->second->subscribers.empty() && !it->second->reader)
      it->second->reader = std::move(reader);
    // else nobody wants it any more (or another call installed one): `reader`, declared before the
    // lock, is destroyed after the lock is released.
  }

  void unsubscribe(std::uint64_t client, std::uint32_t subscription,
                   std::vector<std::unique_ptr<runtime::RawReader>>& idle) {  // mutex held
    for (auto& [id, c] : channels) {
      if (!c->subscribers.erase({client, subscription})) continue;
      if (c->subscribers.empty() && c->reader) idle.push_back(std::move(c->reader));
    }
  }

  void forward(std::uint32_t channelId, const std::vector<std::uint8_t>& cdr) {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = channels.find(channelId);
    if (it == channels.end()) return;
    const std::uint64_t now = wallNs();
    for (const auto& [client, subscription] : it->second->subscribers)
      if (server->sendBinary(client, messageDataFrame(subscription, now, cdr))) ++forwarded;
  }

  void poll() {
    std::vector<ChannelInfo> added;
    for (const auto& t : watcher.topics()) {
      if (!t.offered || !t.name.starts_with("rt/")) continue;
      std::lock_guard<std::mutex> lock(mutex);
      if (known.contains(t.name)) continue;
      known.insert(t.name);
      const auto* type = runtime::findMessageType(t.typeName);
      const auto* schema = msgs::findRos2SchemaByDdsType(t.typeName);
      if (!type || !schema) continue;  // not a type of idl/: not advertised
      auto c = std::make_unique<Channel>();
      c->info = {nextChannel++, rosTopic(t.name), std::string(schema->name), std::string(schema->definition)};
      c->ddsTopic = t.name;
      c->type = type;
      c->offered = *t.offered;
      added.push_back(c->info);
      channels[c->info.id] = std::move(c);
    }
    if (added.empty()) return;
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto client : clients) server->sendText(client, advertiseJson(added));
  }
};

Bridge::Bridge(BridgeOptions options) {
  options.validate();
  impl_ = std::make_unique<Impl>(std::move(options));
}

Bridge::~Bridge() = default;

int Bridge::port() const { return impl_->server->port(); }

void Bridge::poll() { impl_->poll(); }

BridgeStats Bridge::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return {impl_->clients.size(), impl_->channels.size(), impl_->forwarded.load(), impl_->server->dropped()};
}

}  // namespace sonoservo::bridge
