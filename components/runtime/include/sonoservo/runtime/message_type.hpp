#pragma once
// The one message type system of the project: the C++ classes fastddsgen generates from idl/.
// A MessageType is the vendor-neutral, type-erased handle a transport needs: the DDS type name
// and a factory for the fastddsgen TopicDataType (create/delete samples, fastcdr (de)serialise).
// Fast DDS carries the classes natively; Cyclone carries their fastcdr bytes (research §6).
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <functional>
#include <memory>
#include <string>
#include <type_traits>

namespace sonoservo::runtime {

struct MessageType {
  std::string ddsTypeName;  ///< e.g. "sensor_msgs::msg::dds_::Image_"
  std::function<std::unique_ptr<eprosima::fastdds::dds::TopicDataType>()> createTypeSupport;
};

/// Specialised for every generated message class by SONOSERVO_DECLARE_MESSAGE (messages.hpp).
template <class Message>
struct MessageTraits;

/// The MessageType of a generated class, built once.
template <class Message>
const MessageType& messageType() {
  using Traits = MessageTraits<std::remove_cvref_t<Message>>;
  static const MessageType type{
      std::string(Traits::ddsTypeName),
      [] { return std::unique_ptr<eprosima::fastdds::dds::TopicDataType>(new typename Traits::PubSubType()); }};
  return type;
}

}  // namespace sonoservo::runtime

/// Declares a generated class (namespace `ns`, class `Name`, PubSubType `Name##PubSubType`) as a message.
#define SONOSERVO_DECLARE_MESSAGE(ns, Name)                                 \
  template <>                                                               \
  struct sonoservo::runtime::MessageTraits<ns::Name> {                      \
    using PubSubType = ns::Name##PubSubType;                                \
    static constexpr const char* ddsTypeName = #ns "::" #Name;              \
  }
