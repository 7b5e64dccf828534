#pragma once
// An indexed, chunked MCAP writer (spec: Header, Chunks of Schema/Channel/Message records each
// followed by its Message Index records, Data End with the data-section CRC, a summary section
// with Schemas, Channels, Statistics and Chunk Indexes, Summary Offsets, Footer with the summary CRC).
//
// Not thread-safe: one thread writes (the recorder queues samples to it).
// Failure: a write that the file system refuses (full disk, quota) throws WriteError; the writer
// then cuts the file back to the end of its last complete chunk and closes it there (Data End,
// summary of what survived, Footer), so the file stays valid up to that chunk. If even that cannot
// be written, the file ends at that chunk without a footer and still reads up to it.
#include <sonoservo/mcap/records.hpp>

#include <memory>
#include <string>

namespace sonoservo::mcap {

struct WriterOptions {
  std::string profile = "ros2";
  std::string library = "sonoservo";
  Compression compression = Compression::Zstd;
  std::size_t chunkSize = std::size_t{4} << 20;  ///< bytes of records per chunk before it is closed
  int compressionLevel = 1;                      ///< zstd level 1 / lz4 default: recording must keep up
  /// Throws std::invalid_argument (chunkSize in [1 KiB, 1 GiB]).
  void validate() const;
};

struct WriterStats {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t bytes = 0;  ///< file size so far
};

class Writer {
 public:
  /// Creates (truncates) `path` and writes the magic and header; throws WriteError.
  Writer(const std::string& path, WriterOptions options = {});
  ~Writer();  ///< closes if still open; errors are reported on stderr, never thrown
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Ids are assigned from 1 (schemas) and 0 (channels). The records go into the current chunk.
  std::uint16_t addSchema(const std::string& name, const std::string& encoding, std::span<const std::uint8_t> data);
  std::uint16_t addChannel(std::uint16_t schemaId, const std::string& topic, const std::string& messageEncoding,
                           const std::map<std::string, std::string>& metadata);
  /// `channelId` must come from addChannel (std::invalid_argument otherwise).
  void write(std::uint16_t channelId, std::uint32_t sequence, std::uint64_t logTime, std::uint64_t publishTime,
             std::span<const std::uint8_t> data);
  /// Closes the last chunk and writes the summary and footer. Idempotent.
  void close();

  WriterStats stats() const;
  bool isOpen() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sonoservo::mcap
