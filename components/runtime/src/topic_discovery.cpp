// TopicWatcher and discoverTopics(): a participant that only listens to the discovery (built-in) topics.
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
  void add(const std::string& topic, const std::string& type, bool writer, std::optional<QosProfile> offered = {}) {
    std::lock_guard lock(mutex_);
    auto& entry = topics_[topic];
    entry.name = topic;
    entry.typeName = type;
    (writer ? entry.writers : entry.readers) += 1;
    if (writer && !entry.offered) entry.offered = offered;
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

std::optional<Nanoseconds> fastDuration(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return std::nullopt;
  return Nanoseconds(static_cast<std::int64_t>(d.seconds) * 1'000'000'000 + d.nanosec);
}

QosProfile fastOffered(const eprosima::fastrtps::WriterQos& q) {
  QosProfile p;
  p.reliability = q.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS ? QosProfile::Reliability::Reliable
                                                                         : QosProfile::Reliability::BestEffort;
  p.durability = q.m_durability.kind == fdds::VOLATILE_DURABILITY_QOS ? QosProfile::Durability::Volatile
                                                                      : QosProfile::Durability::TransientLocal;
  p.deadline = fastDuration(q.m_deadline.period);
  p.lifespan = fastDuration(q.m_lifespan.duration);
  p.livelinessLease = fastDuration(q.m_liveliness.lease_duration);
  return p;
}

class FastDiscoveryListener : public fdds::DomainParticipantListener {
 public:
  explicit FastDiscoveryListener(TopicTable& table) : table_(table) {}
  void on_publisher_discovery(fdds::DomainParticipant*, WriterDiscoveryInfo&& info) override {
    if (info.status == WriterDiscoveryInfo::DISCOVERED_WRITER)
      table_.add(info.info.topicName().to_string(), info.info.typeName().to_string(), true,
                 fastOffered(info.info.m_qos));
  }
  void on_subscriber_discovery(fdds::DomainParticipant*, ReaderDiscoveryInfo&& info) override {
    if (info.status == ReaderDiscoveryInfo::DISCOVERED_READER)
      table_.add(info.info.topicName().to_string(), info.info.typeName().to_string(), false);
  }

 private:
  TopicTable& table_;
};

std::optional<Nanoseconds> cycloneDuration(dds_duration_t d) {
  if (d == DDS_INFINITY) return std::nullopt;
  return Nanoseconds(d);
}

std::optional<QosProfile> cycloneOffered(const dds_qos_t* qos) {
  if (!qos) return std::nullopt;
  QosProfile p;
  dds_reliability_kind_t reliability;
  dds_duration_t blocking, d;
  if (dds_qget_reliability(qos, &reliability, &blocking))
    p.reliability = reliability == DDS_RELIABILITY_RELIABLE ? QosProfile::Reliability::Reliable
                                                            : QosProfile::Reliability::BestEffort;
  dds_durability_kind_t durability;
  if (dds_qget_durability(qos, &durability))
    p.durability = durability == DDS_DURABILITY_VOLATILE ? QosProfile::Durability::Volatile
                                                         : QosProfile::Durability::TransientLocal;
  if (dds_qget_deadline(qos, &d)) p.deadline = cycloneDuration(d);
  if (dds_qget_lifespan(qos, &d)) p.lifespan = cycloneDuration(d);
  dds_liveliness_kind_t liveliness;
  if (dds_qget_liveliness(qos, &liveliness, &d)) p.livelinessLease = cycloneDuration(d);
  return p;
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
      table.add(endpoint->topic_name, endpoint->type_name, writers,
                writers ? cycloneOffered(endpoint->qos) : std::nullopt);
    }
    dds_return_loan(reader, samples, n);
  }
}

}  // namespace

struct TopicWatcher::Impl {
  Vendor vendor;
  TopicTable table;
  // Fast DDS
  std::unique_ptr<FastDiscoveryListener> listener;
  fdds::DomainParticipant* fastParticipant = nullptr;
  // Cyclone DDS
  dds_entity_t cycloneParticipant = 0, publications = 0, subscriptions = 0;
};

TopicWatcher::TopicWatcher(const TransportOptions& options) : impl_(std::make_unique<Impl>()) {
  options.validate();
  impl_->vendor = options.vendor;
  if (options.vendor == Vendor::FastDds) {
    impl_->listener = std::make_unique<FastDiscoveryListener>(impl_->table);
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    impl_->fastParticipant =
        factory->create_participant(options.domain, fastddsParticipantQos(options), impl_->listener.get());
    if (!impl_->fastParticipant)
      throw std::runtime_error("Fast DDS: no participant on domain " + std::to_string(options.domain));
    return;
  }
  ensureCycloneDomain(options.domain, options.network);
  impl_->cycloneParticipant = dds_create_participant(static_cast<dds_domainid_t>(options.domain), nullptr, nullptr);
  if (impl_->cycloneParticipant < 0)
    throw std::runtime_error(std::string("Cyclone: no participant: ") + dds_strretcode(impl_->cycloneParticipant));
  impl_->publications =
      dds_create_reader(impl_->cycloneParticipant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  impl_->subscriptions =
      dds_create_reader(impl_->cycloneParticipant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr);
  // A watcher that cannot read the built-in topics would report an empty graph as if nothing ran.
  for (const dds_entity_t reader : {impl_->publications, impl_->subscriptions})
    if (reader < 0) {
      dds_delete(impl_->cycloneParticipant);  // the destructor does not run when the constructor throws
      throw std::runtime_error(std::string("Cyclone: no reader of the built-in discovery topics: ") +
                               dds_strretcode(reader));
    }
}

TopicWatcher::~TopicWatcher() {
  if (impl_->fastParticipant) {
    impl_->fastParticipant->set_listener(nullptr);
    fdds::DomainParticipantFactory::get_instance()->delete_participant(impl_->fastParticipant);
  }
  if (impl_->cycloneParticipant > 0) dds_delete(impl_->cycloneParticipant);
}

std::vector<DiscoveredTopic> TopicWatcher::topics() {
  if (impl_->vendor == Vendor::CycloneDds) {
    readEndpoints(impl_->publications, impl_->table, true);
    readEndpoints(impl_->subscriptions, impl_->table, false);
  }
  return impl_->table.sorted();
}

std::vector<DiscoveredTopic> discoverTopics(const TransportOptions& options, std::chrono::milliseconds listenFor) {
  TopicWatcher watcher(options);
  std::this_thread::sleep_for(listenFor);
  return watcher.topics();
}

}  // namespace sonoservo::runtime
