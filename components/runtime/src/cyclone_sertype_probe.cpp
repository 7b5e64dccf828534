#include "cyclone_sertype_probe.hpp"

extern "C" {
#include <dds/ddsi/ddsi_serdata.h>
}

#include <atomic>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

namespace sonoservo::runtime {

namespace {

// Outside every graph's range ([0, 232], the RTPS port mapping): no tool can join it by accident.
constexpr dds_domainid_t kPrivateDomain = 1000;

const char* const kPrivateConfig =
    R"(<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any">
  <General>
    <Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces>
    <AllowMulticast>false</AllowMulticast>
  </General>
  <Discovery>
    <ParticipantIndex>none</ParticipantIndex>
    <Peers></Peers>
    <Tag>sonoservo.private.sertype_probe</Tag>
  </Discovery>
</Domain></CycloneDDS>)";

[[noreturn]] void fail(const std::string& what, dds_return_t code) {
  throw std::runtime_error("Cyclone sertype probe: " + what + ": " + dds_strretcode(code));
}

/// The private domain's participant, created once per process and kept to its end (the sertypes
/// it interned are released through it).
dds_entity_t privateParticipant() {
  static const dds_entity_t participant = [] {
    const dds_entity_t domain = dds_create_domain(kPrivateDomain, kPrivateConfig);
    if (domain < 0 && domain != DDS_RETCODE_PRECONDITION_NOT_MET) fail("cannot create the private domain", domain);
    const dds_entity_t p = dds_create_participant(kPrivateDomain, nullptr, nullptr);
    if (p < 0) fail("cannot create the private participant", p);
    return p;
  }();
  return participant;
}

struct EntityDeleter {
  void operator()(dds_entity_t* entity) const {
    if (*entity > 0) dds_delete(*entity);
    delete entity;
  }
};
using ScopedEntity = std::unique_ptr<dds_entity_t, EntityDeleter>;
ScopedEntity scoped(dds_entity_t entity, const char* what) {
  if (entity < 0) fail(std::string("cannot create ") + what, entity);
  return ScopedEntity(new dds_entity_t(entity));
}

/// Step 1: the private domain's sertype for `descriptor` (a new reference).
ddsi_sertype* privateSertype(const dds_topic_descriptor_t& descriptor) {
  static std::atomic<int> probeCount{0};
  const dds_entity_t participant = privateParticipant();
  const std::string topicName = "sertype_probe_" + std::to_string(probeCount++);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  auto topic = scoped(dds_create_topic(participant, &descriptor, topicName.c_str(), nullptr, nullptr), "topic");
  auto writer = scoped(dds_create_writer(participant, *topic, qos, nullptr), "writer");
  auto reader = scoped(dds_create_reader(participant, *topic, qos, nullptr), "reader");
  dds_delete_qos(qos);

  // A zeroed C sample is valid for every idl/ type: null strings serialise as "", empty sequences.
  void* sample = std::calloc(1, descriptor.m_size);
  const dds_return_t written = dds_write(*writer, sample);
  std::free(sample);
  if (written < 0) fail("write failed", written);

  // Local delivery is synchronous in dds_write, so the sample is already in the reader.
  ddsi_serdata* serdata = nullptr;
  dds_sample_info_t info;
  if (dds_takecdr(*reader, &serdata, 1, &info, DDS_ANY_STATE) != 1 || !serdata)
    throw std::runtime_error(std::string("Cyclone sertype probe: no sample for ") + descriptor.m_typename);
  ddsi_sertype* sertype = ddsi_sertype_ref(serdata->type);
  ddsi_serdata_unref(serdata);
  return sertype;
}

}  // namespace

ddsi_sertype* probeCycloneSertype(dds_entity_t participant, const std::string& topicName,
                                  const dds_topic_descriptor_t& descriptor) {
  // Step 2. dds_create_topic_sertype consumes the template's reference and, as the graph's topic
  // exists already, hands back that domain's registered sertype, held by the extra topic entity.
  ddsi_sertype* sertype = privateSertype(descriptor);
  const ddsi_sertype* privateOne = sertype;
  const dds_entity_t extra =
      dds_create_topic_sertype(participant, topicName.c_str(), &sertype, nullptr, nullptr, nullptr);
  if (extra < 0) fail("cannot look up the sertype of '" + topicName + "'", extra);
  if (sertype == privateOne) {  // not interned there: the caller broke the precondition
    dds_delete(extra);
    throw std::runtime_error("Cyclone sertype probe: topic '" + topicName + "' was not created from " +
                             descriptor.m_typename + " on this participant");
  }
  ddsi_sertype* ours = ddsi_sertype_ref(sertype);
  dds_delete(extra);
  return ours;
}

}  // namespace sonoservo::runtime
