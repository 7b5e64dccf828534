#include <sonoservo/recording/recorder.hpp>

#include <sonoservo/msgs/ros2_schema.hpp>
#include <sonoservo/recording/ros2_layout.hpp>
#include <sonoservo/runtime/raw_message.hpp>
#include <sonoservo/runtime/topic_tools.hpp>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <thread>

namespace sonoservo::recording {

void RecorderOptions::validate() const {
  transport.validate();
  writer.validate();
  if (topics.empty() && !all) throw std::invalid_argument("record: name --topics or give --all");
  if (!topics.empty() && all) throw std::invalid_argument("record: --topics and --all exclude each other");
  if (queueBytes < (std::size_t{1} << 20)) throw std::invalid_argument("record: queue below 1 MiB");
  for (const auto& t : topics) runtime::validateTopicName(ddsTopicName(t));
}

namespace {

std::uint64_t wallNs() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

struct Subscription;

struct Pending {
  Subscription* from;
  std::uint16_t channel;
  std::uint32_t sequence;
  std::uint64_t logTime, publishTime;
  std::vector<std::uint8_t> cdr;
};

/// One subscribed topic: its reader and its counters.
struct Subscription {
  std::string rosTopic, rosType;
  std::uint16_t channel = 0;
  std::atomic<std::uint32_t> sequence{0};
  std::atomic<std::uint64_t> written{0};
  std::atomic<int> lost{0};
  std::unique_ptr<runtime::RawReader> reader;
};

/// Reader QoS that matches the writer and misses nothing it will deliver: its reliability and
/// durability (a transient-local writer's history reaches us), a deep history, no deadline.
runtime::QosProfile recordingQos(const runtime::QosProfile& offered) {
  runtime::QosProfile q;
  q.reliability = offered.reliability;
  q.durability = offered.durability;
  q.depth = 1000;
  return q;
}

}  // namespace

struct Recorder::Impl {
  explicit Impl(RecorderOptions o)
      : options(std::move(o)),
        writer(options.output, options.writer),
        watcher(options.transport),
        transport(runtime::makeTransport(options.transport)) {
    for (const auto& t : options.topics) wanted.insert(ddsTopicName(t));
    writerThread = std::thread([this] { drain(); });
  }

  RecorderOptions options;
  std::mutex fileMutex;  // guards writer (channels are added from poll(), messages from the drain thread)
  mcap::Writer writer;
  runtime::TopicWatcher watcher;
  std::unique_ptr<runtime::Transport> transport;
  std::set<std::string> wanted;
  std::map<std::string, std::unique_ptr<Subscription>> subscriptions;  // by DDS topic
  std::map<std::string, std::uint16_t> schemaIds;                      // by DDS type
  std::map<std::string, std::string> skipped;                          // DDS topic -> reason

  mutable std::mutex queueMutex;
  std::condition_variable queueReady;
  std::deque<Pending> queue;
  std::size_t queuedBytes = 0;
  bool stopping = false, stopped = false;
  std::uint64_t messages = 0, bytes = 0, dropped = 0;
  std::string error;
  std::thread writerThread;

  void enqueue(Subscription& s, void* sample, const runtime::SampleMeta& meta) {
    auto& cdr = static_cast<runtime::RawSample*>(sample)->cdr;
    const std::uint64_t now = wallNs();
    const std::uint64_t published =
        meta.sourceTimestampNs > 0 ? static_cast<std::uint64_t>(meta.sourceTimestampNs) : now;
    std::lock_guard lock(queueMutex);
    if (stopping || !error.empty() || queuedBytes + cdr.size() > options.queueBytes) {
      if (!stopping) ++dropped;
      return;
    }
    queuedBytes += cdr.size();
    queue.push_back({&s, s.channel, s.sequence++, now, published, std::move(cdr)});
    queueReady.notify_one();
  }

  void drain() {
    for (;;) {
      Pending item;
      {
        std::unique_lock lock(queueMutex);
        queueReady.wait(lock, [&] { return stopping || !queue.empty(); });
        if (queue.empty()) return;  // stopping and drained
        item = std::move(queue.front());
        queue.pop_front();
        queuedBytes -= item.cdr.size();
      }
      try {
        std::lock_guard file(fileMutex);
        writer.write(item.channel, item.sequence, item.logTime, item.publishTime, item.cdr);
        std::lock_guard lock(queueMutex);
        ++messages;
        bytes += item.cdr.size();
        ++item.from->written;
      } catch (const std::exception& e) {  // WriteError (full disk), or bad_alloc: stop, keep the file valid
        std::string why = e.what();
        if (!dynamic_cast<const mcap::WriteError*>(&e)) {
          std::lock_guard file(fileMutex);
          try {
            writer.close();  // closes at what is on disk
          } catch (const std::exception& closing) {
            why += std::string("; closing: ") + closing.what();
          }
        }
        std::lock_guard file(fileMutex);
        std::lock_guard lock(queueMutex);
        error = why;
        messages = writer.stats().messages;  // what the file holds (the lost chunk is not counted)
        queue.clear();
        queuedBytes = 0;
        return;
      }
    }
  }

  void subscribe(const runtime::DiscoveredTopic& t) {
    const auto* type = runtime::findMessageType(t.typeName);
    const auto* schema = msgs::findRos2SchemaByDdsType(t.typeName);
    if (!type || !schema) {
      skipped[t.name] = "type '" + t.typeName + "' is not one of idl/";
      return;
    }
    auto s = std::make_unique<Subscription>();
    s->rosTopic = ros2TopicName(t.name);
    s->rosType = std::string(schema->name);
    {
      std::lock_guard file(fileMutex);
      auto id = schemaIds.find(t.typeName);
      if (id == schemaIds.end()) {
        const std::string def(schema->definition);
        id = schemaIds
                 .emplace(t.typeName, writer.addSchema(s->rosType, kSchemaEncoding,
                                                       {reinterpret_cast<const std::uint8_t*>(def.data()), def.size()}))
                 .first;
      }
      s->channel =
          writer.addChannel(id->second, s->rosTopic, kMessageEncoding, {{kQosKey, offeredQosYaml(*t.offered)}});
    }
    Subscription* raw = s.get();
    s->reader = transport->createReader(
        t.name, runtime::rawMessageType(*type), recordingQos(*t.offered),
        [this, raw](void* sample, const runtime::SampleMeta& meta) { enqueue(*raw, sample, meta); },
        [raw](const runtime::TransportEvent& e) {
          if (e.kind == runtime::TransportEvent::Kind::SampleLost) raw->lost = std::max(raw->lost.load(), e.count);
        });
    subscriptions[t.name] = std::move(s);
  }
};

Recorder::Recorder(RecorderOptions options) {
  options.validate();
  impl_ = std::make_unique<Impl>(std::move(options));
}

Recorder::~Recorder() {
  if (impl_) stop();
}

void Recorder::poll() {
  auto& m = *impl_;
  {
    std::lock_guard lock(m.queueMutex);
    if (m.stopping) return;
  }
  for (const auto& t : m.watcher.topics()) {
    if (!t.offered || m.subscriptions.contains(t.name) || m.skipped.contains(t.name)) continue;
    if (!m.options.all && !m.wanted.contains(t.name)) continue;
    if (!t.name.starts_with("rt/")) continue;  // DDS-internal or non-ROS topics
    try {
      m.subscribe(t);
    } catch (const mcap::WriteError& e) {
      std::lock_guard lock(m.queueMutex);
      m.error = e.what();
    }
  }
}

RecorderStats Recorder::stats() const {
  const auto& m = *impl_;
  RecorderStats s;
  for (const auto& [name, sub] : m.subscriptions) {
    s.topics.push_back({sub->rosTopic, sub->rosType, sub->written.load()});
    s.lost += static_cast<std::uint64_t>(sub->lost.load());
  }
  for (const auto& [name, reason] : m.skipped) s.skipped.push_back(ros2TopicName(name) + ": " + reason);
  std::lock_guard lock(m.queueMutex);
  s.messages = m.messages;
  s.bytes = m.bytes;
  s.dropped = m.dropped;
  s.error = m.error;
  return s;
}

RecorderStats Recorder::stop() {
  auto& m = *impl_;
  bool alreadyStopped = false;
  {
    std::lock_guard lock(m.queueMutex);
    alreadyStopped = m.stopped;
  }
  if (alreadyStopped) return stats();
  for (auto& [name, s] : m.subscriptions) s->reader.reset();  // no more samples
  {
    std::lock_guard lock(m.queueMutex);
    m.stopping = true;
    m.queueReady.notify_all();
  }
  if (m.writerThread.joinable()) m.writerThread.join();
  try {
    std::lock_guard file(m.fileMutex);
    m.writer.close();
  } catch (const mcap::WriteError& e) {
    std::lock_guard lock(m.queueMutex);
    m.error = e.what();
  }
  {
    std::lock_guard lock(m.queueMutex);
    m.stopped = true;
  }
  return stats();
}

}  // namespace sonoservo::recording
