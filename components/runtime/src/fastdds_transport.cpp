#include "fastdds_transport.hpp"

#include "fastdds_participant_qos.hpp"

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace sonoservo::runtime {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

static_assert(dds::DEADLINE_QOS_POLICY_ID == 4 && dds::RELIABILITY_QOS_POLICY_ID == 11 &&
                  dds::DURABILITY_QOS_POLICY_ID == 2 && dds::LIVELINESS_QOS_POLICY_ID == 8,
              "qosPolicyName() assumes the standard policy numbering");

namespace {

Duration_t toDuration(Nanoseconds ns) {
  return Duration_t(static_cast<int32_t>(ns.count() / 1000000000), static_cast<uint32_t>(ns.count() % 1000000000));
}

template <class EntityQos>
void applyCommonQos(EntityQos& q, const QosProfile& profile) {
  q.reliability().kind = profile.reliability == QosProfile::Reliability::Reliable ? dds::RELIABLE_RELIABILITY_QOS
                                                                                  : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = profile.durability == QosProfile::Durability::TransientLocal
                            ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                            : dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = profile.depth;
  if (profile.deadline) q.deadline().period = toDuration(*profile.deadline);
  if (profile.lifespan) q.lifespan().duration = toDuration(*profile.lifespan);
  if (profile.livelinessLease) {
    q.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = toDuration(*profile.livelinessLease);
    // Fast requires announcement < lease; three assertions per lease survive one lost announcement.
    q.liveliness().announcement_period = toDuration(*profile.livelinessLease / 3);
  }
  // Samples of unbounded types grow; the default preallocation would cap them.
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  // Data-sharing would silently replace the UDP transport for bounded types (research §3); we pick transports.
  q.data_sharing().off();
}

std::uint64_t handleToKey(const dds::InstanceHandle_t& handle) {
  // The GUID bytes; the last 8 (entity id + part of the prefix) are unique within a process's participants.
  std::uint64_t key = 0;
  std::memcpy(&key, handle.value + 8, sizeof key);
  std::uint64_t prefix = 0;
  std::memcpy(&prefix, handle.value, sizeof prefix);
  return key ^ (prefix * 0x9E3779B97F4A7C15ull);
}

void emit(const EventHandler& handler, TransportEvent event) {
  if (event.kind == TransportEvent::Kind::IncompatibleQos) reportIncompatibleQos(Vendor::FastDds, event);
  if (handler) handler(event);
}

class FastWriter final : public RawWriter, private dds::DataWriterListener {
 public:
  FastWriter(FastDdsTransport& transport, dds::Publisher* publisher, dds::Topic* topic, const QosProfile& profile,
             EventHandler onEvent)
      : transport_(transport), publisher_(publisher), topicName_(topic->get_name()), onEvent_(std::move(onEvent)) {
    dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
    applyCommonQos(q, profile);
    q.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;  // lowest latency; large samples fragment inline
    // A lost last fragment is only repaired after the next heartbeat: Fast's default period is 3 s
    // (a 2 s stall seen in bench Fast->Cyclone images); Cyclone's is 100 ms. Match Cyclone.
    q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
    writer_ = publisher->create_datawriter(topic, q, this, dds::StatusMask::all());
    if (!writer_) {
      transport_.releaseTopic(topicName_);
      throw std::runtime_error("Fast DDS refused to create a writer on '" + topicName_ + "'");
    }
  }
  ~FastWriter() override {
    writer_->set_listener(nullptr);
    publisher_->delete_datawriter(writer_);
    transport_.releaseTopic(topicName_);
  }
  void write(const void* sample) override {
    // Best-effort writes of a full history are not errors; a false here is a real failure.
    if (!writer_->write(const_cast<void*>(sample)))
      throw std::runtime_error("Fast DDS write failed on '" + topicName_ + "'");
  }
  int matchedReaders() const override {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  std::uint64_t handle() const override { return handleToKey(writer_->get_instance_handle()); }
  bool waitForAcknowledgments(std::chrono::milliseconds timeout) override {
    const auto ms = timeout.count();
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<std::int32_t>(ms / 1000), static_cast<std::uint32_t>(ms % 1000) * 1000000u)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

 private:
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) override {
    emit(onEvent_, {TransportEvent::Kind::Matched, topicName_, false, s.current_count, {}});
  }
  void on_offered_deadline_missed(dds::DataWriter*, const dds::OfferedDeadlineMissedStatus& s) override {
    emit(onEvent_, {TransportEvent::Kind::DeadlineMissed, topicName_, false, static_cast<int>(s.total_count), {}});
  }
  void on_offered_incompatible_qos(dds::DataWriter*, const dds::OfferedIncompatibleQosStatus& s) override {
    emit(onEvent_, {TransportEvent::Kind::IncompatibleQos, topicName_, false, static_cast<int>(s.total_count),
                    qosPolicyName(s.last_policy_id)});
  }
  void on_liveliness_lost(dds::DataWriter*, const dds::LivelinessLostStatus& s) override {
    emit(onEvent_, {TransportEvent::Kind::LivelinessLost, topicName_, false, static_cast<int>(s.total_count), {}});
  }

  FastDdsTransport& transport_;
  dds::Publisher* publisher_;
  std::string topicName_;
  EventHandler onEvent_;
  dds::DataWriter* writer_ = nullptr;
};

class FastReader final : public RawReader, private dds::DataReaderListener {
 public:
  FastReader(FastDdsTransport& transport, dds::Subscriber* subscriber, dds::Topic* topic, const MessageType& type,
             const QosProfile& profile, SampleHandler onSample, EventHandler onEvent)
      : transport_(transport),
        subscriber_(subscriber),
        topicName_(topic->get_name()),
        typeSupport_(type.createTypeSupport()),
        scratch_(typeSupport_->createData()),
        onSample_(std::move(onSample)),
        onEvent_(std::move(onEvent)) {
    dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
    applyCommonQos(q, profile);
    reader_ = subscriber->create_datareader(topic, q, this, dds::StatusMask::all());
    if (!reader_) {
      typeSupport_->deleteData(scratch_);
      transport_.releaseTopic(topicName_);
      throw std::runtime_error("Fast DDS refused to create a reader on '" + topicName_ + "'");
    }
  }
  ~FastReader() override {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
    typeSupport_->deleteData(scratch_);
    transport_.releaseTopic(topicName_);
  }
  int matchedWriters() const override {
    dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

 private:
  // Fast may call this from a receive thread and, for in-process writers, from the writer's thread,
  // with the reader's own mutex held; take_next_sample locks that mutex again. Blocking on takeMutex_
  // here would order it both before and after Fast's mutex (a lock inversion, reported by TSan), so
  // only one thread drains at a time and a thread that finds it busy leaves its notification in
  // pending_ for the drainer, which re-checks after unlocking.
  void on_data_available(dds::DataReader* reader) override {
    pending_.store(true);
    while (pending_.load()) {
      std::unique_lock lock(takeMutex_, std::try_to_lock);
      if (!lock.owns_lock()) return;  // the drainer sees pending_
      while (pending_.exchange(false)) drain(reader);
    }
  }
  void drain(dds::DataReader* reader) {
    dds::SampleInfo info;
    while (reader->take_next_sample(scratch_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      SampleMeta meta;
      meta.sourceTimestampNs = info.source_timestamp.to_ns();
      meta.publicationHandle = handleToKey(info.publication_handle);
      onSample_(scratch_, meta);
    }
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    emit(onEvent_, {TransportEvent::Kind::Matched, topicName_, true, s.current_count, {}});
  }
  void on_requested_deadline_missed(dds::DataReader*, const dds::RequestedDeadlineMissedStatus& s) override {
    emit(onEvent_, {TransportEvent::Kind::DeadlineMissed, topicName_, true, static_cast<int>(s.total_count), {}});
  }
  void on_requested_incompatible_qos(dds::DataReader*, const dds::RequestedIncompatibleQosStatus& s) override {
    emit(onEvent_, {TransportEvent::Kind::IncompatibleQos, topicName_, true, static_cast<int>(s.total_count),
                    qosPolicyName(s.last_policy_id)});
  }
  void on_liveliness_changed(dds::DataReader*, const dds::LivelinessChangedStatus& s) override {
    emit(onEvent_, {TransportEvent::Kind::LivelinessChanged, topicName_, true, s.alive_count, {}});
  }
  void on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& s) override {
    emit(onEvent_, {TransportEvent::Kind::SampleLost, topicName_, true, static_cast<int>(s.total_count), {}});
  }

  FastDdsTransport& transport_;
  dds::Subscriber* subscriber_;
  std::string topicName_;
  std::unique_ptr<dds::TopicDataType> typeSupport_;
  void* scratch_;
  std::mutex takeMutex_;              // guards scratch_: held by the one thread that drains
  std::atomic<bool> pending_{false};  // a notification not yet drained
  SampleHandler onSample_;
  EventHandler onEvent_;
  dds::DataReader* reader_ = nullptr;
};

}  // namespace

FastDdsTransport::FastDdsTransport(const TransportOptions& options) : domain_(options.domain) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  participant_ = factory->create_participant(options.domain, fastddsParticipantQos(options));
  if (!participant_)
    throw std::runtime_error("Fast DDS could not create a participant on domain " + std::to_string(options.domain));
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    factory->delete_participant(participant_);
    throw std::runtime_error("Fast DDS could not create a publisher/subscriber");
  }
}

FastDdsTransport::~FastDdsTransport() {
  // Endpoints must be gone already (they hold references to this transport).
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* FastDdsTransport::acquireTopic(const std::string& topic, const MessageType& type) {
  std::lock_guard lock(mutex_);
  if (auto found = topics_.find(topic); found != topics_.end()) {
    if (found->second.topic->get_type_name() != type.ddsTypeName)
      throw std::invalid_argument("topic '" + topic + "' already carries " + found->second.topic->get_type_name() +
                                  ", not " + type.ddsTypeName);
    ++found->second.users;
    return found->second.topic;
  }
  if (!participant_->find_type(type.ddsTypeName).get()) {
    dds::TypeSupport support(type.createTypeSupport().release());
    if (support.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("Fast DDS could not register type " + type.ddsTypeName);
  }
  dds::Topic* created = participant_->create_topic(topic, type.ddsTypeName, dds::TOPIC_QOS_DEFAULT);
  if (!created) throw std::runtime_error("Fast DDS could not create topic '" + topic + "'");
  topics_[topic] = {created, 1};
  return created;
}

void FastDdsTransport::releaseTopic(const std::string& topic) {
  std::lock_guard lock(mutex_);
  auto found = topics_.find(topic);
  if (found == topics_.end() || --found->second.users > 0) return;
  participant_->delete_topic(found->second.topic);
  topics_.erase(found);
}

std::unique_ptr<RawWriter> FastDdsTransport::createWriter(const std::string& topic, const MessageType& type,
                                                          const QosProfile& qos, EventHandler onEvent) {
  validateTopicName(topic);
  qos.validate();
  return std::make_unique<FastWriter>(*this, publisher_, acquireTopic(topic, type), qos, std::move(onEvent));
}

std::unique_ptr<RawReader> FastDdsTransport::createReader(const std::string& topic, const MessageType& type,
                                                          const QosProfile& qos, SampleHandler onSample,
                                                          EventHandler onEvent) {
  validateTopicName(topic);
  qos.validate();
  if (!onSample) throw std::invalid_argument("reader on '" + topic + "' needs a sample handler");
  return std::make_unique<FastReader>(*this, subscriber_, acquireTopic(topic, type), type, qos, std::move(onSample),
                                      std::move(onEvent));
}

}  // namespace sonoservo::runtime
