#pragma once
// The one message type system of the project: the C++ classes fastddsgen generates from idl/.
// A MessageType is the vendor-neutral, type-erased handle a transport needs: the DDS type name
// and a factory for the fastddsgen TopicDataType (create/delete samples, fastcdr (de)serialise).
// Fast DDS carries the classes natively; Cyclone carries their fastcdr bytes (research §6).
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>

namespace sonoservo::runtime {

/// Largest serialised sample a reader decodes, per type. fastcdr resizes a sequence to the length
/// the sample claims once that many bytes remain (1 byte per element, whatever the element type),
/// so decoding allocates up to ~32 x the payload (sequence<string>): the payload is bounded first.
/// 4 MiB holds a 250 000-point contour; images get 64 MiB (a 8192 x 8192 mono8 frame).
inline constexpr std::size_t kMaxPayloadBytes = std::size_t{4} << 20;
inline constexpr std::size_t kMaxImagePayloadBytes = std::size_t{64} << 20;

struct MessageType {
  std::string ddsTypeName;  ///< e.g. "sensor_msgs::msg::dds_::Image_"
  std::function<std::unique_ptr<eprosima::fastdds::dds::TopicDataType>()> createTypeSupport;
  std::size_t maxPayloadBytes = kMaxPayloadBytes;  ///< larger received samples are dropped undecoded
};

/// True when a received payload of `bytes` may be decoded as `type` (checked before any buffer is
/// sized for it).
inline bool payloadWithinLimit(const MessageType& type, std::size_t bytes) { return bytes <= type.maxPayloadBytes; }

/// The fastddsgen PubSubType with the runtime's guards on received bytes, for both vendors (Fast DDS
/// calls it from its reader, Cyclone's reader calls it on the fastcdr bytes): a payload above the
/// type's limit is refused before fastcdr sizes anything for it, and every fastcdr exception is a
/// refused sample. The generated deserialize() catches only NotEnoughMemoryException: a payload
/// whose first byte is not 0 (BadParamException from read_encapsulation) escaped it and, thrown
/// through the DDS listener, terminated the container (found by fuzz_cdr_*).
template <class PubSubType, std::size_t MaxPayloadBytes>
class BoundedPubSubType final : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    if (payload == nullptr || payload->length > MaxPayloadBytes) return false;
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    } catch (const std::exception&) {  // std::length_error / bad_alloc from a sequence resize
      return false;
    }
  }
};

/// Specialised for every generated message class by SONOSERVO_DECLARE_MESSAGE (messages.hpp).
template <class Message>
struct MessageTraits;

/// The MessageType of a generated class, built once.
template <class Message>
const MessageType& messageType() {
  using Traits = MessageTraits<std::remove_cvref_t<Message>>;
  static const MessageType type{std::string(Traits::ddsTypeName),
                                [] {
                                  return std::unique_ptr<eprosima::fastdds::dds::TopicDataType>(
                                      new BoundedPubSubType<typename Traits::PubSubType, Traits::maxPayloadBytes>());
                                },
                                Traits::maxPayloadBytes};
  return type;
}

}  // namespace sonoservo::runtime

/// Declares a generated class (namespace `ns`, class `Name`, PubSubType `Name##PubSubType`) as a message.
#define SONOSERVO_DECLARE_MESSAGE(ns, Name) \
  SONOSERVO_DECLARE_MESSAGE_MAX(ns, Name, sonoservo::runtime::kMaxPayloadBytes)

/// The same with its own payload limit in bytes (see kMaxPayloadBytes).
#define SONOSERVO_DECLARE_MESSAGE_MAX(ns, Name, max_payload_bytes)    \
  template <>                                                         \
  struct sonoservo::runtime::MessageTraits<ns::Name> {                \
    using PubSubType = ns::Name##PubSubType;                          \
    static constexpr const char* ddsTypeName = #ns "::" #Name;        \
    static constexpr std::size_t maxPayloadBytes = max_payload_bytes; \
  }
