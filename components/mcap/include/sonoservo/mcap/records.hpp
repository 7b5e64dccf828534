#pragma once
// MCAP records (https://mcap.dev/spec, major version 0) as the project writes and reads them:
// the opcodes, the magic, the records a ros2 recording holds, and the one error type of this layer.
// Error policy: malformed input throws FormatError naming the byte offset of the damage; a failed
// write throws WriteError (errno text). Nothing here knows DDS.
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace sonoservo::mcap {

inline constexpr std::array<std::uint8_t, 8> kMagic{0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Opcode : std::uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};

enum class Compression { None, Zstd, Lz4 };
/// "" / "zstd" / "lz4", the spec's names.
std::string compressionName(Compression compression);
/// Throws std::invalid_argument on other names ("none" is accepted for "").
Compression compressionByName(const std::string& name);

struct Header {
  std::string profile;  ///< "ros2" for recordings of the graph
  std::string library;
};

struct Schema {
  std::uint16_t id = 0;  ///< never 0
  std::string name;      ///< "geometry_msgs/msg/TwistStamped"
  std::string encoding;  ///< "ros2msg"
  std::vector<std::uint8_t> data;
  bool operator==(const Schema&) const = default;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schemaId = 0;                   ///< 0: no schema
  std::string topic;                            ///< "/robot/cmd_twist"
  std::string messageEncoding;                  ///< "cdr"
  std::map<std::string, std::string> metadata;  ///< ros2: "offered_qos_profiles"
  bool operator==(const Channel&) const = default;
};

/// A message as read: `data` points into the reader's buffer and is valid during the callback only.
struct MessageView {
  std::uint16_t channelId = 0;
  std::uint32_t sequence = 0;
  std::uint64_t logTime = 0;      ///< ns, when the recorder received it
  std::uint64_t publishTime = 0;  ///< ns, the sample's source timestamp
  std::span<const std::uint8_t> data;
};

struct Statistics {
  std::uint64_t messageCount = 0;
  std::uint16_t schemaCount = 0;
  std::uint32_t channelCount = 0;
  std::uint32_t attachmentCount = 0;
  std::uint32_t metadataCount = 0;
  std::uint32_t chunkCount = 0;
  std::uint64_t messageStartTime = 0;
  std::uint64_t messageEndTime = 0;
  std::map<std::uint16_t, std::uint64_t> channelMessageCounts;
};

/// Malformed or truncated MCAP: `offset` is the byte offset (from the start of the file) of the
/// record or field that is wrong.
class FormatError : public std::runtime_error {
 public:
  FormatError(std::uint64_t offset, const std::string& what);
  std::uint64_t offset() const { return offset_; }

 private:
  std::uint64_t offset_;
};

/// The file could not be written (full disk, quota, I/O error).
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sonoservo::mcap
