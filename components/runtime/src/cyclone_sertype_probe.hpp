#pragma once
// Getting the sertype Cyclone 0.10.2 interned for an idlc descriptor on a participant's domain,
// without showing anything on that domain. 0.10.2 exports no dds_get_entity_sertype(), so:
//  1. On a private Cyclone domain (id 1000, outside the [0, 232] graphs use; no multicast, no peers,
//     no participant index, its own discovery tag: it announces itself to no one), a probe topic, a
//     local writer + reader and one zeroed sample give us a serdata whose `type` is that domain's
//     sertype for the descriptor (research dds-feasibility §6, "Catch").
//  2. dds_create_topic_sertype() on the graph's participant, with that sertype as the template,
//     returns the sertype the graph's domain already interned for the same descriptor (documented:
//     "on return, the sertype parameter is set to the actual sertype that is used by the topic"),
//     so samples built on it are written without a conversion.
// Before this, the probe endpoints lived on the graph's domain and every DDS tool listed
// `sonoservo_sertype_probe_N` topics. A custom sertype (as rmw_cyclonedds) or Cyclone >= 0.11
// would remove the need for either step.
extern "C" {
#include <dds/dds.h>
#include <dds/ddsi/ddsi_sertype.h>
}

#include <string>

namespace sonoservo::runtime {

/// `topic`: a topic of `participant` created from `descriptor` under `topicName` (so the sertype
/// is interned on that domain). Returns a new reference (release with ddsi_sertype_unref); throws
/// std::runtime_error on failure.
ddsi_sertype* probeCycloneSertype(dds_entity_t participant, const std::string& topicName,
                                  const dds_topic_descriptor_t& descriptor);

}  // namespace sonoservo::runtime
