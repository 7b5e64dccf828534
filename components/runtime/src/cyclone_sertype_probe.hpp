#pragma once
// Getting the sertype Cyclone 0.10.2 built for an idlc descriptor. 0.10.2 exports no
// dds_get_entity_sertype(), but sertypes are interned per domain: a private probe topic with the same
// descriptor, a local writer + reader and one zeroed sample give us the serdata, whose `type` is the
// sertype every topic of that descriptor uses (research dds-feasibility §6, "Catch"). The probe
// endpoints live in a private partition and are deleted at once. A custom sertype (as rmw_cyclonedds
// does) or Cyclone >= 0.11 would remove the need for this.
extern "C" {
#include <dds/dds.h>
#include <dds/ddsi/ddsi_sertype.h>
}

namespace sonoservo::runtime {

/// Returns a new reference (release with ddsi_sertype_unref); throws std::runtime_error on failure.
ddsi_sertype* probeCycloneSertype(dds_entity_t participant, const dds_topic_descriptor_t& descriptor);

}  // namespace sonoservo::runtime
