// sonoservo topic list | echo TOPIC | hz TOPIC: inspect a running graph of either vendor (the
// runtime's topic tools; readers are best effort, so they match every writer and never slow one).
#include <sonoservo/runtime/component_context.hpp>
#include <sonoservo/runtime/message_format.hpp>
#include <sonoservo/runtime/topic_tools.hpp>

#include <atomic>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <thread>

#include "commands.hpp"
#include "graph_host.hpp"

namespace sonoservo::cli {
namespace {

using namespace std::chrono_literals;

struct TopicOptions {
  std::string vendor = "fastdds", topic, type, interfaceAddress;
  int domain = 0;
  double discovery = 3.0, window = 1.0, duration = 0.0;
  int count = 0;
  std::vector<std::string> peers;
};

runtime::TransportOptions transportOf(const TopicOptions& o) {
  return transportFor(o.vendor, o.domain, "sonoservo/topic",
                      o.interfaceAddress.empty() ? std::nullopt : std::optional(o.interfaceAddress), o.peers);
}

std::chrono::milliseconds ms(double seconds) { return std::chrono::milliseconds(static_cast<long>(seconds * 1000)); }

/// "robot/cmd_twist", "/robot/cmd_twist" or "rt/robot/cmd_twist" -> "rt/robot/cmd_twist".
std::string ddsName(const std::string& topic) {
  return topic.starts_with("rt/") ? topic : runtime::ddsTopicName(topic);
}

const runtime::MessageType& typeOf(const TopicOptions& o, const std::string& topic) {
  std::string typeName = o.type;
  if (typeName.empty()) {
    for (const auto& t : runtime::discoverTopics(transportOf(o), ms(o.discovery)))
      if (t.name == topic) typeName = t.typeName;
    if (typeName.empty())
      throw std::runtime_error("topic '" + topic + "' not seen on domain " + std::to_string(o.domain) + " (" +
                               o.vendor + ") within " + std::to_string(o.discovery) +
                               " s; give --type to skip discovery");
  }
  const auto* type = runtime::findMessageType(typeName);
  if (!type) throw std::runtime_error("type '" + typeName + "' of topic '" + topic + "' is not one of idl/");
  return *type;
}

void addCommon(CLI::App* cmd, const std::shared_ptr<TopicOptions>& o) {
  cmd->add_option("--vendor", o->vendor, "fastdds | cyclonedds (the graph may mix both: either sees all)");
  cmd->add_option("--domain", o->domain, "DDS domain (0..232)");
  cmd->add_option("--interface", o->interfaceAddress, "IPv4 address of the DDS interface (default 127.0.0.1)");
  cmd->add_option("--peer", o->peers, "IPv4 address of another host (repeatable)");
}

void list(const TopicOptions& o) {
  const auto topics = runtime::discoverTopics(transportOf(o), ms(o.discovery));
  for (const auto& t : topics)
    std::cout << t.name << "  [" << t.typeName << "]  writers " << t.writers << ", readers " << t.readers << "\n";
  if (topics.empty()) std::cerr << "no topics seen on domain " << o.domain << " within " << o.discovery << " s\n";
}

void echo(const TopicOptions& o) {
  installStopSignals();
  const std::string topic = ddsName(o.topic);
  const auto& type = typeOf(o, topic);
  auto transport = runtime::makeTransport(transportOf(o));
  std::mutex mutex;
  std::atomic<int> printed{0};
  auto reader = runtime::echoTopic(*transport, topic, type, [&](const std::string& yaml) {
    std::lock_guard lock(mutex);
    if (o.count > 0 && printed.load() >= o.count) return;
    std::cout << yaml << "---" << std::endl;
    ++printed;
  });
  const auto end = std::chrono::steady_clock::now() + ms(o.duration);
  while (!stopRequested().load() && !(o.count > 0 && printed.load() >= o.count) &&
         !(o.duration > 0 && std::chrono::steady_clock::now() > end))
    std::this_thread::sleep_for(10ms);
}

void hz(const TopicOptions& o) {
  installStopSignals();
  const std::string topic = ddsName(o.topic);
  const auto& type = typeOf(o, topic);
  auto transport = runtime::makeTransport(transportOf(o));
  for (int k = 0; (o.count <= 0 || k < o.count) && !stopRequested().load(); ++k) {
    const auto s = runtime::measureRate(*transport, topic, type, ms(o.window));
    std::cout << topic << ": " << std::fixed << std::setprecision(2) << s.rateHz << " Hz, " << s.samples
              << " samples, period mean " << std::setprecision(3) << s.meanPeriod * 1e3 << " ms, min "
              << s.minPeriod * 1e3 << " ms, max " << s.maxPeriod * 1e3 << " ms, std " << s.stddevPeriod * 1e3 << " ms"
              << std::endl;
  }
}

}  // namespace

void addTopicCommand(CLI::App& app) {
  auto* topic = app.add_subcommand("topic", "Inspect a running graph: list topics, echo samples, measure rates.");
  topic->require_subcommand(1);
  auto o = std::make_shared<TopicOptions>();

  auto* l = topic->add_subcommand("list", "Topics seen in discovery, with type and writer/reader counts.");
  addCommon(l, o);
  l->add_option("--time", o->discovery, "s to listen for discovery");
  l->callback([o] { list(*o); });

  auto* e = topic->add_subcommand("echo", "Print samples of a topic as YAML (byte arrays shortened).");
  addCommon(e, o);
  e->add_option("topic", o->topic, "topic (robot/cmd_twist or rt/robot/cmd_twist)")->required();
  e->add_option("--type", o->type, "DDS type name (skips discovery)");
  e->add_option("--count", o->count, "stop after N samples");
  e->add_option("--duration", o->duration, "stop after S seconds");
  e->add_option("--discovery", o->discovery, "s to look for the topic's type");
  e->callback([o] { echo(*o); });

  auto* h = topic->add_subcommand("hz", "Measure a topic's arrival rate at this reader, once per window.");
  addCommon(h, o);
  h->add_option("topic", o->topic, "topic (robot/cmd_twist or rt/robot/cmd_twist)")->required();
  h->add_option("--type", o->type, "DDS type name (skips discovery)");
  h->add_option("--window", o->window, "s per measurement");
  h->add_option("--count", o->count, "number of windows (default: until Ctrl-C)");
  h->add_option("--discovery", o->discovery, "s to look for the topic's type");
  h->callback([o] { hz(*o); });
}

}  // namespace sonoservo::cli
