#pragma once
// A streaming MCAP reader: walks the file from the magic to the footer, record by record, opening
// chunks (zstd, lz4 or none) and checking every CRC it finds (chunk, data section, summary).
// Damage (bad magic, bad CRC, a cut record or chunk, inconsistent lengths) ends the walk with a
// FormatError in the report, naming its byte offset; every message before it has been delivered.
// Sizes from the file are bounded before anything is allocated: a record may not claim more than is
// left in the file, nor more than `maxRecordBytes`; a chunk may not decompress to more than
// `maxChunkBytes`.
#include <sonoservo/mcap/records.hpp>

#include <functional>
#include <optional>
#include <string>

namespace sonoservo::mcap {

struct ReaderOptions {
  bool validateCrcs = true;
  std::uint64_t maxRecordBytes = std::uint64_t{1} << 30;  ///< largest record read into memory
  std::uint64_t maxChunkBytes = std::uint64_t{1} << 30;   ///< largest uncompressed chunk
};

struct ReadHandler {
  std::function<void(const Header&)> onHeader;
  std::function<void(const Schema&)> onSchema;    ///< once per id, at its first occurrence
  std::function<void(const Channel&)> onChannel;  ///< once per id, at its first occurrence
  /// In file order. Return false to stop reading (the report is then `stopped`).
  std::function<bool(const MessageView&, const Channel&)> onMessage;
};

struct ReadReport {
  Header header;
  std::uint64_t messages = 0;  ///< delivered
  std::uint64_t chunks = 0;
  bool complete = false;  ///< footer and closing magic read, every CRC right
  bool stopped = false;   ///< onMessage asked to stop
  bool hasSummary = false;
  std::optional<Statistics> statistics;  ///< from the summary, if it has one
  std::optional<FormatError> error;      ///< the damage that ended the walk
};

/// Reads `path` start to end. Throws std::runtime_error only if the file cannot be opened;
/// damage is reported in ReadReport::error (messages before it were delivered).
ReadReport readMcap(const std::string& path, const ReadHandler& handler, const ReaderOptions& options = {});

}  // namespace sonoservo::mcap
