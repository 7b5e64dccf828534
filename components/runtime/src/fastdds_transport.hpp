#pragma once
// Fast DDS 2.9 implementation of Transport: the fastddsgen classes are written natively.
#include <sonoservo/runtime/transport.hpp>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <map>
#include <mutex>

namespace sonoservo::runtime {

class FastDdsTransport final : public Transport {
 public:
  explicit FastDdsTransport(const TransportOptions& options);
  ~FastDdsTransport() override;

  Vendor vendor() const override { return Vendor::FastDds; }
  int domain() const override { return domain_; }
  std::unique_ptr<RawWriter> createWriter(const std::string& topic, const MessageType& type, const QosProfile& qos,
                                          EventHandler onEvent) override;
  std::unique_ptr<RawReader> createReader(const std::string& topic, const MessageType& type, const QosProfile& qos,
                                          SampleHandler onSample, EventHandler onEvent) override;

  /// Releases a topic once its last endpoint is gone (Fast refuses to delete a topic in use).
  void releaseTopic(const std::string& topic);

 private:
  eprosima::fastdds::dds::Topic* acquireTopic(const std::string& topic, const MessageType& type);

  int domain_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  struct TopicUse {
    eprosima::fastdds::dds::Topic* topic;
    int users;
  };
  std::map<std::string, TopicUse> topics_;
};

}  // namespace sonoservo::runtime
