#pragma once
// An append-only file with an offset it can be cut back to (POSIX write/ftruncate): what the
// writer needs to keep a valid file when the disk fills mid-chunk.
#include <sonoservo/mcap/records.hpp>

#include <span>
#include <string>

namespace sonoservo::mcap::detail {

class FileSink {
 public:
  explicit FileSink(const std::string& path);  ///< creates/truncates; throws WriteError
  ~FileSink();
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;

  /// Appends all bytes or throws WriteError (errno text); after a throw the file may hold part of them.
  void append(std::span<const std::uint8_t> bytes);
  std::uint64_t size() const { return size_; }
  /// Cuts the file back to `size` bytes (<= size()); throws WriteError.
  void truncate(std::uint64_t size);
  void close();  ///< fsync + close; throws WriteError

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

}  // namespace sonoservo::mcap::detail
