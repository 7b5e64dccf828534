#include <sonoservo/recording/player.hpp>

#include <sonoservo/mcap/reader.hpp>
#include <sonoservo/msgs/ros2_schema.hpp>
#include <sonoservo/recording/ros2_layout.hpp>
#include <sonoservo/runtime/raw_message.hpp>
#include <sonoservo/runtime/topic_tools.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string_view>
#include <thread>

namespace sonoservo::recording {

void PlayerOptions::validate() const {
  transport.validate();
  if (input.empty()) throw std::invalid_argument("play: no input file");
  if (!std::isfinite(rate) || rate <= 0 || rate > 1000)
    throw std::invalid_argument("play: --rate must be in (0, 1000]");
  if (!std::isfinite(delay) || delay < 0 || delay > 60)
    throw std::invalid_argument("play: --delay must be in [0, 60] s");
  for (const auto& t : topics) runtime::validateTopicName(ddsTopicName(t));
  // Shifted stamps must stay "now" as the messages go out: only at the recorded speed.
  if (restamp && rate != 1.0) throw std::invalid_argument("play: --restamp needs --rate 1");
}

namespace {

using Clock = std::chrono::steady_clock;

/// A channel that is played: its writer and what checks a message before it goes out.
struct Output {
  std::unique_ptr<runtime::RawWriter> writer;
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> typed;  // decode check
  void* scratch = nullptr;
  std::size_t maxPayload = 0;
  bool stamped = false;  // the message starts with a std_msgs/Header (its stamp at bytes 4..11)
  ~Output() {
    if (typed && scratch) typed->deleteData(scratch);
  }
  bool decodes(std::span<const std::uint8_t> cdr) {
    if (cdr.size() > maxPayload) return false;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
    std::memcpy(payload.data, cdr.data(), cdr.size());
    payload.length = static_cast<std::uint32_t>(cdr.size());
    return typed->deserialize(&payload, scratch);
  }
};

class Session {
 public:
  Session(const PlayerOptions& options, const std::atomic<bool>& stop,
          const std::function<void(const PlayReport&)>& onPublished)
      : options_(options),
        stop_(stop),
        onPublished_(onPublished),
        transport_(runtime::makeTransport(options.transport)) {
    for (const auto& t : options.topics) wanted_.insert(ros2TopicName(ddsTopicName(t)));
  }

  PlayReport run() {
    prepare();
    if (!report_.error && options_.delay > 0) sleepFor(std::chrono::duration<double>(options_.delay));
    do {
      pass();
      if (report_.error || report_.interrupted) break;
      ++report_.loops;
      if (report_.published == 0) break;  // nothing playable: looping would only spin
    } while (options_.loop && !stop_.load());
    if (stop_.load()) report_.interrupted = true;
    // The last samples of reliable streams must reach their readers before the writers go.
    for (auto& [id, out] : outputs_)
      if (out && !out->writer->waitForAcknowledgments(std::chrono::seconds(2)))
        report_.warnings.push_back("a reader did not acknowledge the last messages within 2 s");
    return report_;
  }

 private:
  /// Creates the writers of the channels defined before the first message, so readers can match
  /// before anything is published (channels defined later get theirs when they appear).
  void prepare() {
    mcap::ReadHandler h;
    h.onSchema = [&](const mcap::Schema& s) { schemas_[s.id] = s; };
    h.onChannel = [&](const mcap::Channel& c) { output(c); };
    h.onMessage = [](const mcap::MessageView&, const mcap::Channel&) { return false; };
    const auto r = mcap::readMcap(options_.input, h);
    if (r.error) report_.error = r.error->what();
  }

  void pass() {
    stampOffset_.reset();  // each pass (--loop) is stamped from its own start
    std::optional<std::uint64_t> t0;
    Clock::time_point wall0;
    mcap::ReadHandler h;
    h.onSchema = [&](const mcap::Schema& s) { schemas_[s.id] = s; };
    h.onChannel = [&](const mcap::Channel& c) { output(c); };
    h.onMessage = [&](const mcap::MessageView& m, const mcap::Channel& c) {
      if (stop_.load()) {
        report_.interrupted = true;
        return false;
      }
      Output* out = output(c);
      if (!out) return true;
      if (!t0) {
        t0 = m.logTime;
        wall0 = Clock::now();
      }
      if (m.logTime > *t0) {
        const auto offset = std::chrono::nanoseconds(static_cast<std::int64_t>((m.logTime - *t0) / options_.rate));
        if (!sleepUntil(wall0 + offset)) return false;
      }
      publish(*out, m);
      return true;
    };
    const auto r = mcap::readMcap(options_.input, h);
    if (r.error) report_.error = r.error->what();
  }

  void publish(Output& out, const mcap::MessageView& m) {
    if (!out.decodes(m.data)) {
      ++report_.undecodable;
      return;
    }
    runtime::RawSample sample{{m.data.begin(), m.data.end()}};
    if (options_.restamp && out.stamped) restamp(sample.cdr, m.logTime);
    out.writer->write(&sample);
    ++report_.published;
    if (onPublished_) onPublished_(report_);
  }

  /// header.stamp += (wall clock at the first message - its log time): one offset for every topic.
  void restamp(std::vector<std::uint8_t>& cdr, std::uint64_t logTime) {
    if (!stampOffset_) {
      const auto now =
          std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
              .count();
      stampOffset_ = now - static_cast<std::int64_t>(logTime);
    }
    if (cdr.size() < 12) return;  // decodes() has checked the message; a header needs 8 bytes
    const bool little = cdr[1] == 0x01;
    auto get = [&](std::size_t at) {
      std::uint32_t v = 0;
      for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(cdr[at + (little ? i : 3 - i)]) << (8 * i);
      return v;
    };
    auto put = [&](std::size_t at, std::uint32_t v) {
      for (int i = 0; i < 4; ++i) cdr[at + (little ? i : 3 - i)] = static_cast<std::uint8_t>(v >> (8 * i));
    };
    const std::int64_t stamp = static_cast<std::int64_t>(static_cast<std::int32_t>(get(4))) * 1'000'000'000 + get(8);
    const std::int64_t shifted = stamp + *stampOffset_;
    if (shifted < 0) return;
    put(4, static_cast<std::uint32_t>(shifted / 1'000'000'000));
    put(8, static_cast<std::uint32_t>(shifted % 1'000'000'000));
  }

  /// The output of a channel (created at its first sight), or nullptr when it is not played.
  Output* output(const mcap::Channel& c) {
    if (auto it = outputs_.find(c.id); it != outputs_.end()) return it->second.get();
    auto& slot = outputs_[c.id];
    if (!wanted_.empty() && !wanted_.contains(c.topic)) return nullptr;
    const auto warn = [&](const std::string& why) {
      report_.warnings.push_back("skipping " + c.topic + ": " + why);
      return nullptr;
    };
    const auto schema = schemas_.find(c.schemaId);
    if (schema == schemas_.end()) return warn("no schema");
    if (schema->second.encoding != kSchemaEncoding || c.messageEncoding != kMessageEncoding)
      return warn("encoding " + schema->second.encoding + "/" + c.messageEncoding + ", not ros2msg/cdr");
    const auto* ros2 = msgs::findRos2SchemaByName(schema->second.name);
    const auto* type = ros2 ? runtime::findMessageType(ros2->ddsTypeName) : nullptr;
    if (!type) return warn("schema '" + schema->second.name + "' is not a type of this project");
    runtime::QosProfile qos = runtime::qos::stream();
    if (auto q = c.metadata.find(kQosKey); q != c.metadata.end() && !q->second.empty()) {
      try {
        qos = qosFromOfferedYaml(q->second);
      } catch (const std::invalid_argument& e) {
        report_.warnings.push_back(c.topic + ": recorded QoS unreadable (" + e.what() + "), playing reliable");
      }
    }
    auto out = std::make_unique<Output>();
    out->typed = type->createTypeSupport();
    out->scratch = out->typed->createData();
    out->maxPayload = type->maxPayloadBytes;
    out->stamped = std::string_view(ros2->definition).starts_with("std_msgs/Header header");
    try {
      out->writer = transport_->createWriter(ddsTopicName(c.topic), runtime::rawMessageType(*type), qos);
    } catch (const std::exception& e) {  // a bad topic name in the file, a QoS DDS refuses, ...
      return warn(std::string("no writer: ") + e.what());
    }
    slot = std::move(out);
    return slot.get();
  }

  bool sleepUntil(Clock::time_point when) {
    while (Clock::now() < when) {
      if (stop_.load()) {
        report_.interrupted = true;
        return false;
      }
      std::this_thread::sleep_for(std::min<Clock::duration>(when - Clock::now(), std::chrono::milliseconds(20)));
    }
    return true;
  }
  void sleepFor(std::chrono::duration<double> d) {
    sleepUntil(Clock::now() + std::chrono::duration_cast<Clock::duration>(d));
  }

  const PlayerOptions& options_;
  const std::atomic<bool>& stop_;
  const std::function<void(const PlayReport&)>& onPublished_;
  std::unique_ptr<runtime::Transport> transport_;
  std::set<std::string> wanted_;
  std::map<std::uint16_t, mcap::Schema> schemas_;
  std::map<std::uint16_t, std::unique_ptr<Output>> outputs_;  // nullptr: not played
  std::optional<std::int64_t> stampOffset_;                   // --restamp, set at the first message
  PlayReport report_;
};

}  // namespace

PlayReport play(const PlayerOptions& options, const std::atomic<bool>& stop,
                const std::function<void(const PlayReport&)>& onPublished) {
  options.validate();
  Session session(options, stop, onPublished);
  return session.run();
}

}  // namespace sonoservo::recording
