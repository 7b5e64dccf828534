// The raw TopicDataType: (de)serialisation is a bounded copy of the payload bytes.
#include <sonoservo/runtime/raw_message.hpp>

#include <cstring>
#include <map>
#include <mutex>

namespace sonoservo::runtime {

namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;

class RawPubSubType final : public fdds::TopicDataType {
 public:
  RawPubSubType(const std::string& name, std::uint32_t typeSize, std::size_t maxPayloadBytes)
      : maxPayloadBytes_(maxPayloadBytes) {
    setName(name.c_str());
    m_typeSize = typeSize;  // the typed form's size: Fast sizes its payload pools from it
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& cdr = static_cast<const RawSample*>(data)->cdr;
    if (!isPlainCdr(cdr) || cdr.size() > payload->max_size) return false;
    std::memcpy(payload->data, cdr.data(), cdr.size());
    payload->length = static_cast<std::uint32_t>(cdr.size());
    payload->encapsulation = cdr[1] == 0x01 ? CDR_LE : CDR_BE;
    return true;
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    if (payload == nullptr || payload->length > maxPayloadBytes_) return false;  // bounded before the copy
    auto& cdr = static_cast<RawSample*>(data)->cdr;
    cdr.assign(payload->data, payload->data + payload->length);
    return isPlainCdr(cdr);
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<RawSample*>(data)->cdr.size()); };
  }
  void* createData() override { return new RawSample(); }
  void deleteData(void* data) override { delete static_cast<RawSample*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }

 private:
  std::size_t maxPayloadBytes_;
};

}  // namespace

bool isPlainCdr(const std::vector<std::uint8_t>& cdr) {
  return cdr.size() >= 4 && cdr[0] == 0x00 && (cdr[1] == 0x00 || cdr[1] == 0x01);
}

const MessageType& rawMessageType(const MessageType& typed) {
  static std::mutex mutex;
  static std::map<std::string, MessageType> cache;
  std::lock_guard lock(mutex);
  if (auto it = cache.find(typed.ddsTypeName); it != cache.end()) return it->second;
  const std::uint32_t typeSize = typed.createTypeSupport()->m_typeSize;
  const std::string name = typed.ddsTypeName;
  const std::size_t limit = typed.maxPayloadBytes;
  MessageType raw{name,
                  [name, typeSize, limit] {
                    return std::unique_ptr<fdds::TopicDataType>(new RawPubSubType(name, typeSize, limit));
                  },
                  limit};
  return cache.emplace(name, std::move(raw)).first->second;
}

}  // namespace sonoservo::runtime
