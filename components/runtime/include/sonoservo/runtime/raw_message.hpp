#pragma once
// Samples as bytes: a MessageType that carries the serialised CDR of a sample (4-byte encapsulation
// header included) without decoding it, for tools that move samples unchanged (record, play).
// Same DDS type name and payload limit as the typed MessageType, so it matches the graph's writers
// and readers on both vendors. A participant uses either the raw or the typed form of a type,
// never both (Fast DDS registers one type support per name).
#include <sonoservo/runtime/message_type.hpp>

#include <cstdint>
#include <vector>

namespace sonoservo::runtime {

/// What a raw reader hands over and a raw writer publishes (the sample pointer is a RawSample*).
struct RawSample {
  std::vector<std::uint8_t> cdr;  ///< encapsulation header + CDR body, exactly as on the wire
};

/// The raw form of `typed` (built once per DDS type name; lives for the program).
const MessageType& rawMessageType(const MessageType& typed);

/// True when `cdr` starts with a CDR encapsulation header this project can carry (plain CDR,
/// either byte order: 0x00 0x00 / 0x00 0x01, then two option bytes).
bool isPlainCdr(const std::vector<std::uint8_t>& cdr);

}  // namespace sonoservo::runtime
