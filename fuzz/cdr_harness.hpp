#pragma once
// Shared by the fuzz_cdr_* targets: the received bytes are decoded exactly as the Cyclone reader
// of the runtime does (payload limit of the type, SerializedPayload_t, the fastddsgen PubSubType's
// fastcdr deserialize into the generated class), then handed to what the receiving component runs
// on the message (`consume`), and printed as `sonoservo topic echo` prints it.
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <sonoservo/runtime/message_format.hpp>
#include <sonoservo/runtime/messages.hpp>

namespace sonoservo::fuzz {

/// Returns the decoded sample, or nullptr when the runtime drops the bytes (too large, undecodable).
template <class Message>
std::unique_ptr<Message> decodeLikeTheRuntime(const std::uint8_t* data, std::size_t size) {
  const runtime::MessageType& type = runtime::messageType<Message>();
  if (!runtime::payloadWithinLimit(type, size)) return nullptr;
  static const auto support = type.createTypeSupport();
  static eprosima::fastrtps::rtps::SerializedPayload_t payload;
  if (payload.max_size < size) payload.reserve(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  payload.pos = 0;
  auto sample = std::make_unique<Message>();
  if (!support->deserialize(&payload, sample.get())) return nullptr;
  return sample;
}

/// The whole target: decode, consume (component-side checks and conversions; a std::exception is
/// the clear error a bad message must get), echo.
template <class Message, class Consume>
int runCdrTarget(const std::uint8_t* data, std::size_t size, Consume consume) {
  const auto sample = decodeLikeTheRuntime<Message>(data, size);
  if (!sample) return 0;
  try {
    consume(*sample);
  } catch (const std::exception&) {
  }
  volatile std::size_t sink = runtime::formatMessage(runtime::messageType<Message>(), sample.get()).size();
  (void)sink;
  return 0;
}

/// Seeds: `-seed_corpus` is not needed; fuzz/corpus/cdr_* holds samples serialised by
/// tools in fuzz/make_cdr_seeds.cpp.

}  // namespace sonoservo::fuzz
