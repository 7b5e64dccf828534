// discoverTopics(): a participant that only listens to the discovery (built-in) topics.
#include <sonoservo/runtime/topic_tools.hpp>

#include "cyclone_config.hpp"
#include "fastdds_participant_qos.hpp"

extern "C" {
#include <dds/dds.h>
}

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace sonoservo::runtime {

namespace {

class TopicTable {
 public:
  void add(const std::string& topic, const std::string& type, bool writer) {
    std::lock_guard lock(mutex_);
    auto& entry = topics_[topic];
    entry.name = topic;
    entry.typeName = type;
    (writer ? entry.writers : entry.readers) += 1;
  }
  std::vector<DiscoveredTopic> sorted() const {
    std::lock_guard lock(mutex_);
    std::vector<DiscoveredTopic> list;
    for (const auto& [name, topic] : topics_) list.push_back(topic);
    return list;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, DiscoveredTopic> topics_;
};

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
using eprosima::fastrtps::rtps::WriterDiscoveryInfo;

class FastDiscoveryListener : public fdds::DomainParticipantListener {
 public:
  explicit FastDiscoveryListener(TopicTable& table) : table_(table) {}
  void on_publisher_discovery(fdds::DomainParticipant*, WriterDiscoveryInfo&& info) override {
    if (info.status == WriterDiscoveryInfo::DISCOVERED_WRITER)
      table_.add(info.info.topicName().to_string(), info.info.typeName().to_string(), true);
  }
  void on_subscriber_discovery(fdds::DomainParticipant*, ReaderDiscoveryInfo&& info) override {
    if (info.status == ReaderDiscoveryInfo::DISCOVERED_READER)
      table_.add(info.info.topicName().to_string(), info.info.typeName().to_string(), false);
  }

 private:
  TopicTable& table_;
};

void discoverWithFastDds(const TransportOptions& options, std::chrono::milliseconds listenFor, TopicTable& table) {
  FastDiscoveryListener listener(table);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  auto* participant = factory->create_participant(options.domain, fastddsParticipantQos(options), &listener);
  if (!participant) throw std::runtime_error("Fast DDS: no participant on domain " + std::to_string(options.domain));
  std::this_thread::sleep_for(listenFor);
  participant->set_listener(nullptr);
  factory->delete_participant(participant);
}

void readEndpoints(dds_entity_t reader, TopicTable& table, bool writers) {
  constexpr int kBatch = 32;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  dds_return_t n;
  while ((n = dds_take(reader, samples, infos, kBatch, kBatch)) > 0) {  // loaned samples
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data || infos[i].instance_state != DDS_IST_ALIVE) continue;
      const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      table.add(endpoint->topic_name, endpoint->type_name, writers);
    }
    dds_return_loan(reader, samples, n);
  }
}

void discoverWithCyclone(const TransportOptions& options, std::chrono::milliseconds listenFor, TopicTable& table) {
  ensureCycloneDomain(options.domain, options.network);
  const dds_entity_t participant =
      dds_create_participant(static_cast<dds_domainid_t>(options.domain), nullptr, nullptr);
  if (participant < 0) throw std::runtime_error(std::string("Cyclone: no participant: ") + dds_strretcode(participant));
  const dds_entity_t publications = dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  const dds_entity_t subscriptions =
      dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr);
  std::this_thread::sleep_for(listenFor);
  readEndpoints(publications, table, true);
  readEndpoints(subscriptions, table, false);
  dds_delete(participant);
}

}  // namespace

std::vector<DiscoveredTopic> discoverTopics(const TransportOptions& options, std::chrono::milliseconds listenFor) {
  options.validate();
  TopicTable table;
  if (options.vendor == Vendor::FastDds)
    discoverWithFastDds(options, listenFor, table);
  else
    discoverWithCyclone(options, listenFor, table);
  return table.sorted();
}

}  // namespace sonoservo::runtime
