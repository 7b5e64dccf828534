#pragma once
// Cyclone DDS 0.10 implementation of Transport. The payload is the fastcdr serialisation of the
// fastddsgen class (byte-identical to Cyclone's XCDR1 for @final types), written with
// ddsi_serdata_from_ser_iov + dds_writecdr and read with dds_takecdr + ddsi_serdata_to_ser on a
// topic created from the idlc descriptor of the same IDL (research dds-feasibility §6).
#include <sonoservo/runtime/transport.hpp>

extern "C" {
#include <dds/dds.h>
#include <dds/ddsi/ddsi_sertype.h>
}

#include <map>
#include <mutex>

namespace sonoservo::runtime {

class CycloneTransport final : public Transport {
 public:
  explicit CycloneTransport(const TransportOptions& options);
  ~CycloneTransport() override;

  Vendor vendor() const override { return Vendor::CycloneDds; }
  int domain() const override { return domain_; }
  std::unique_ptr<RawWriter> createWriter(const std::string& topic, const MessageType& type, const QosProfile& qos,
                                          EventHandler onEvent) override;
  std::unique_ptr<RawReader> createReader(const std::string& topic, const MessageType& type, const QosProfile& qos,
                                          SampleHandler onSample, EventHandler onEvent) override;

 private:
  dds_entity_t topicFor(const std::string& topic, const MessageType& type);
  /// `topic` already created by topicFor() with this type (the sertype is interned on its domain).
  ddsi_sertype* sertypeFor(const std::string& topic, const MessageType& type);

  int domain_;
  dds_entity_t participant_ = 0;
  std::mutex mutex_;
  struct TopicEntry {
    dds_entity_t handle;
    std::string typeName;
  };
  std::map<std::string, TopicEntry> topics_;       // topic name -> topic (deleted with the participant)
  std::map<std::string, ddsi_sertype*> sertypes_;  // DDS type name -> sertype reference
};

}  // namespace sonoservo::runtime
