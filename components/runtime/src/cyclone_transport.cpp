#include "cyclone_transport.hpp"

#include "cyclone_config.hpp"
#include "cyclone_descriptors.hpp"
#include "cyclone_sertype_probe.hpp"

#include <sonoservo/runtime/logger.hpp>

extern "C" {
#include <dds/ddsi/ddsi_serdata.h>
}

#include <fastdds/rtps/common/SerializedPayload.h>

#include <stdexcept>
#include <vector>

namespace sonoservo::runtime {

static_assert(DDS_DEADLINE_QOS_POLICY_ID == 4 && DDS_RELIABILITY_QOS_POLICY_ID == 11 &&
                  DDS_DURABILITY_QOS_POLICY_ID == 2 && DDS_LIVELINESS_QOS_POLICY_ID == 8,
              "qosPolicyName() assumes the standard policy numbering");

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

dds_duration_t toDuration(Nanoseconds ns) { return static_cast<dds_duration_t>(ns.count()); }

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
std::unique_ptr<dds_qos_t, QosDeleter> makeQos(const QosProfile& profile) {
  std::unique_ptr<dds_qos_t, QosDeleter> qos(dds_create_qos());
  dds_qset_reliability(
      qos.get(),
      profile.reliability == QosProfile::Reliability::Reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
      DDS_MSECS(100));
  dds_qset_durability(qos.get(), profile.durability == QosProfile::Durability::TransientLocal
                                     ? DDS_DURABILITY_TRANSIENT_LOCAL
                                     : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, profile.depth);
  if (profile.deadline) dds_qset_deadline(qos.get(), toDuration(*profile.deadline));
  if (profile.lifespan) dds_qset_lifespan(qos.get(), toDuration(*profile.lifespan));
  if (profile.livelinessLease)
    dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, toDuration(*profile.livelinessLease));
  // Fast DDS 2.9 only speaks XCDR1 (research §2).
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos.get(), 1, &xcdr1);
  return qos;
}

// Listener callbacks receive the endpoint object as `arg`; they only touch what it owns.
struct EventSink {
  std::string topic;
  bool onReader;
  EventHandler handler;
  void emit(TransportEvent::Kind kind, int count, std::string policy = {}) const {
    TransportEvent event{kind, topic, onReader, count, std::move(policy)};
    if (kind == TransportEvent::Kind::IncompatibleQos) reportIncompatibleQos(Vendor::CycloneDds, event);
    if (handler) handler(event);
  }
};

class CycloneWriter final : public RawWriter {
 public:
  CycloneWriter(dds_entity_t participant, dds_entity_t topic, ddsi_sertype* sertype, const MessageType& type,
                const QosProfile& profile, EventSink sink)
      : sertype_(sertype), typeSupport_(type.createTypeSupport()), sink_(std::move(sink)) {
    dds_listener_t* listener = dds_create_listener(&sink_);
    dds_lset_publication_matched(listener, [](dds_entity_t, dds_publication_matched_status_t s, void* arg) {
      static_cast<EventSink*>(arg)->emit(TransportEvent::Kind::Matched, static_cast<int>(s.current_count));
    });
    dds_lset_offered_deadline_missed(listener, [](dds_entity_t, dds_offered_deadline_missed_status_t s, void* arg) {
      static_cast<EventSink*>(arg)->emit(TransportEvent::Kind::DeadlineMissed, static_cast<int>(s.total_count));
    });
    dds_lset_offered_incompatible_qos(listener, [](dds_entity_t, dds_offered_incompatible_qos_status_t s, void* arg) {
      static_cast<EventSink*>(arg)->emit(TransportEvent::Kind::IncompatibleQos, static_cast<int>(s.total_count),
                                         qosPolicyName(static_cast<int>(s.last_policy_id)));
    });
    dds_lset_liveliness_lost(listener, [](dds_entity_t, dds_liveliness_lost_status_t s, void* arg) {
      static_cast<EventSink*>(arg)->emit(TransportEvent::Kind::LivelinessLost, static_cast<int>(s.total_count));
    });
    writer_ = dds_create_writer(participant, topic, makeQos(profile).get(), listener);
    dds_delete_listener(listener);
    if (writer_ < 0)
      throw std::runtime_error("Cyclone refused to create a writer on '" + sink_.topic +
                               "': " + dds_strretcode(writer_));
  }
  ~CycloneWriter() override { dds_delete(writer_); }

  void write(const void* sample) override {
    std::lock_guard lock(mutex_);  // the payload buffer is reused across writes
    const uint32_t capacity = typeSupport_->getSerializedSizeProvider(const_cast<void*>(sample))();
    if (payload_.max_size < capacity) payload_.reserve(capacity);
    payload_.length = 0;
    if (!typeSupport_->serialize(const_cast<void*>(sample), &payload_))
      throw std::runtime_error("fastcdr could not serialise a sample for '" + sink_.topic + "'");
    ddsrt_iovec_t iov;
    iov.iov_base = payload_.data;
    iov.iov_len = static_cast<ddsrt_iov_len_t>(payload_.length);
    ddsi_serdata* serdata = ddsi_serdata_from_ser_iov(sertype_, SDK_DATA, 1, &iov, payload_.length);
    if (!serdata) throw std::runtime_error("Cyclone rejected the CDR bytes of a sample for '" + sink_.topic + "'");
    const dds_return_t result = dds_writecdr(writer_, serdata);  // consumes the serdata reference
    if (result < 0)
      throw std::runtime_error("Cyclone write failed on '" + sink_.topic + "': " + dds_strretcode(result));
  }
  int matchedReaders() const override {
    dds_publication_matched_status_t status;
    dds_get_publication_matched_status(writer_, &status);
    return static_cast<int>(status.current_count);
  }
  std::uint64_t handle() const override {
    dds_instance_handle_t handle = 0;
    dds_get_instance_handle(writer_, &handle);
    return handle;
  }
  bool waitForAcknowledgments(std::chrono::milliseconds timeout) override {
    return dds_wait_for_acks(writer_, DDS_MSECS(timeout.count())) == DDS_RETCODE_OK;
  }

 private:
  ddsi_sertype* sertype_;
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> typeSupport_;
  EventSink sink_;
  dds_entity_t writer_ = 0;
  std::mutex mutex_;
  SerializedPayload_t payload_;
};

class CycloneReader final : public RawReader {
 public:
  CycloneReader(dds_entity_t participant, dds_entity_t topic, const MessageType& type, const QosProfile& profile,
                SampleHandler onSample, EventSink sink)
      : typeSupport_(type.createTypeSupport()),
        maxPayloadBytes_(type.maxPayloadBytes),
        scratch_(typeSupport_->createData()),
        onSample_(std::move(onSample)),
        sink_(std::move(sink)) {
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener,
                            [](dds_entity_t reader, void* arg) { static_cast<CycloneReader*>(arg)->drain(reader); });
    dds_lset_subscription_matched(listener, [](dds_entity_t, dds_subscription_matched_status_t s, void* arg) {
      static_cast<CycloneReader*>(arg)->sink_.emit(TransportEvent::Kind::Matched, static_cast<int>(s.current_count));
    });
    dds_lset_requested_deadline_missed(listener, [](dds_entity_t, dds_requested_deadline_missed_status_t s, void* arg) {
      static_cast<CycloneReader*>(arg)->sink_.emit(TransportEvent::Kind::DeadlineMissed,
                                                   static_cast<int>(s.total_count));
    });
    dds_lset_requested_incompatible_qos(
        listener, [](dds_entity_t, dds_requested_incompatible_qos_status_t s, void* arg) {
          static_cast<CycloneReader*>(arg)->sink_.emit(TransportEvent::Kind::IncompatibleQos,
                                                       static_cast<int>(s.total_count),
                                                       qosPolicyName(static_cast<int>(s.last_policy_id)));
        });
    dds_lset_liveliness_changed(listener, [](dds_entity_t, dds_liveliness_changed_status_t s, void* arg) {
      static_cast<CycloneReader*>(arg)->sink_.emit(TransportEvent::Kind::LivelinessChanged,
                                                   static_cast<int>(s.alive_count));
    });
    dds_lset_sample_lost(listener, [](dds_entity_t, dds_sample_lost_status_t s, void* arg) {
      static_cast<CycloneReader*>(arg)->sink_.emit(TransportEvent::Kind::SampleLost, static_cast<int>(s.total_count));
    });
    reader_ = dds_create_reader(participant, topic, makeQos(profile).get(), listener);
    dds_delete_listener(listener);
    if (reader_ < 0) {
      typeSupport_->deleteData(scratch_);
      throw std::runtime_error("Cyclone refused to create a reader on '" + sink_.topic +
                               "': " + dds_strretcode(reader_));
    }
  }
  ~CycloneReader() override {
    dds_delete(reader_);  // waits for a running listener callback
    typeSupport_->deleteData(scratch_);
  }
  int matchedWriters() const override {
    dds_subscription_matched_status_t status;
    dds_get_subscription_matched_status(reader_, &status);
    return static_cast<int>(status.current_count);
  }

 private:
  void drain(dds_entity_t reader) {
    // Local writers deliver (and call this) on their own thread; remote data on the receive thread.
    std::lock_guard lock(takeMutex_);
    ddsi_serdata* serdata = nullptr;
    dds_sample_info_t info;
    while (dds_takecdr(reader, &serdata, 1, &info, DDS_ANY_STATE) == 1) {
      if (info.valid_data) deliver(*serdata, info);
      ddsi_serdata_unref(serdata);
    }
  }
  void deliver(ddsi_serdata& serdata, const dds_sample_info_t& info) {
    const uint32_t size = ddsi_serdata_size(&serdata);
    if (size > maxPayloadBytes_) {  // bounded before the buffer is sized for it (message_type.hpp)
      runtimeLogger().throttled(LogLevel::Warn, "oversized " + sink_.topic,
                                "dropped a sample of " + std::to_string(size) + " bytes on '" + sink_.topic +
                                    "' (limit " + std::to_string(maxPayloadBytes_) + ")");
      return;
    }
    if (payload_.max_size < size) payload_.reserve(size);
    ddsi_serdata_to_ser(&serdata, 0, size, payload_.data);
    payload_.length = size;
    payload_.pos = 0;
    if (!typeSupport_->deserialize(&payload_, scratch_)) {
      runtimeLogger().throttled(
          LogLevel::Warn, "undecodable " + sink_.topic,
          "dropped an undecodable sample on '" + sink_.topic + "' (" + std::to_string(size) + " bytes)");
      return;
    }
    SampleMeta meta;
    meta.sourceTimestampNs = info.source_timestamp;
    meta.publicationHandle = info.publication_handle;
    onSample_(scratch_, meta);
  }

  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> typeSupport_;
  std::size_t maxPayloadBytes_;
  void* scratch_;
  std::mutex takeMutex_;  // guards scratch_ and payload_
  SampleHandler onSample_;
  EventSink sink_;
  SerializedPayload_t payload_;
  dds_entity_t reader_ = 0;
};

}  // namespace

CycloneTransport::CycloneTransport(const TransportOptions& options) : domain_(options.domain) {
  ensureCycloneDomain(options.domain, options.network);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_entity_name(qos, options.participantName.c_str());
  participant_ = dds_create_participant(static_cast<dds_domainid_t>(options.domain), qos, nullptr);
  dds_delete_qos(qos);
  if (participant_ < 0)
    throw std::runtime_error("Cyclone DDS could not create a participant on domain " + std::to_string(options.domain) +
                             ": " + dds_strretcode(participant_));
}

CycloneTransport::~CycloneTransport() {
  dds_delete(participant_);  // endpoints are gone already; deletes the topics
  for (auto& [name, sertype] : sertypes_) ddsi_sertype_unref(sertype);
}

dds_entity_t CycloneTransport::topicFor(const std::string& topic, const MessageType& type) {
  std::lock_guard lock(mutex_);
  if (auto found = topics_.find(topic); found != topics_.end()) {
    if (found->second.typeName != type.ddsTypeName)
      throw std::invalid_argument("topic '" + topic + "' already carries " + found->second.typeName + ", not " +
                                  type.ddsTypeName);
    return found->second.handle;
  }
  const dds_entity_t created =
      dds_create_topic(participant_, &cycloneDescriptor(type.ddsTypeName), topic.c_str(), nullptr, nullptr);
  if (created < 0)
    throw std::runtime_error("Cyclone could not create topic '" + topic + "' of " + type.ddsTypeName + ": " +
                             dds_strretcode(created));
  topics_[topic] = {created, type.ddsTypeName};
  return created;
}

ddsi_sertype* CycloneTransport::sertypeFor(const std::string& topic, const MessageType& type) {
  std::lock_guard lock(mutex_);
  auto& sertype = sertypes_[type.ddsTypeName];
  if (!sertype) sertype = probeCycloneSertype(participant_, topic, cycloneDescriptor(type.ddsTypeName));
  return sertype;
}

std::unique_ptr<RawWriter> CycloneTransport::createWriter(const std::string& topic, const MessageType& type,
                                                          const QosProfile& qos, EventHandler onEvent) {
  validateTopicName(topic);
  qos.validate();
  const dds_entity_t topicHandle = topicFor(topic, type);
  return std::make_unique<CycloneWriter>(participant_, topicHandle, sertypeFor(topic, type), type, qos,
                                         EventSink{topic, false, std::move(onEvent)});
}

std::unique_ptr<RawReader> CycloneTransport::createReader(const std::string& topic, const MessageType& type,
                                                          const QosProfile& qos, SampleHandler onSample,
                                                          EventHandler onEvent) {
  validateTopicName(topic);
  qos.validate();
  if (!onSample) throw std::invalid_argument("reader on '" + topic + "' needs a sample handler");
  return std::make_unique<CycloneReader>(participant_, topicFor(topic, type), type, qos, std::move(onSample),
                                         EventSink{topic, true, std::move(onEvent)});
}

}  // namespace sonoservo::runtime
