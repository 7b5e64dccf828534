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
struct EntityDeleter {
  void operator()(dds_entity_t* entity) const {
    if (*entity > 0) dds_delete(*entity);
    delete entity;
  }
};
using ScopedEntity = std::unique_ptr<dds_entity_t, EntityDeleter>;
ScopedEntity scoped(dds_entity_t entity, const char* what) {
  if (entity < 0)
    throw std::runtime_error(std::string("Cyclone sertype probe: cannot create ") + what + ": " +
                             dds_strretcode(entity));
  return ScopedEntity(new dds_entity_t(entity));
}
}  // namespace

ddsi_sertype* probeCycloneSertype(dds_entity_t participant, const dds_topic_descriptor_t& descriptor) {
  static std::atomic<int> probeCount{0};
  const std::string topicName = std::string("sonoservo_sertype_probe_") + std::to_string(probeCount++);

  dds_qos_t* qos = dds_create_qos();
  dds_qset_partition1(qos, "sonoservo.private.sertype_probe");
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  auto publisher = scoped(dds_create_publisher(participant, qos, nullptr), "publisher");
  auto subscriber = scoped(dds_create_subscriber(participant, qos, nullptr), "subscriber");
  auto topic = scoped(dds_create_topic(participant, &descriptor, topicName.c_str(), nullptr, nullptr), "topic");
  auto writer = scoped(dds_create_writer(*publisher, *topic, qos, nullptr), "writer");
  auto reader = scoped(dds_create_reader(*subscriber, *topic, qos, nullptr), "reader");
  dds_delete_qos(qos);

  // A zeroed C sample is valid for every idl/ type: null strings serialise as "", empty sequences.
  void* sample = std::calloc(1, descriptor.m_size);
  const dds_return_t written = dds_write(*writer, sample);
  std::free(sample);
  if (written < 0)
    throw std::runtime_error(std::string("Cyclone sertype probe: write failed: ") + dds_strretcode(written));

  // Local delivery is synchronous in dds_write, so the sample is already in the reader.
  ddsi_serdata* serdata = nullptr;
  dds_sample_info_t info;
  if (dds_takecdr(*reader, &serdata, 1, &info, DDS_ANY_STATE) != 1 || !serdata)
    throw std::runtime_error(std::string("Cyclone sertype probe: no sample for ") + descriptor.m_typename);
  ddsi_sertype* sertype = ddsi_sertype_ref(serdata->type);
  ddsi_serdata_unref(serdata);
  return sertype;
}

}  // namespace sonoservo::runtime
