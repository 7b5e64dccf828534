#include "file_sink.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace sonoservo::mcap::detail {

namespace {
std::string errnoText(const std::string& what, const std::string& path) {
  return what + " '" + path + "': " + std::strerror(errno);
}
}  // namespace

FileSink::FileSink(const std::string& path) : path_(path) {
  // A file-size limit (RLIMIT_FSIZE) must fail a write with EFBIG, not kill the recorder.
  std::signal(SIGXFSZ, SIG_IGN);
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw WriteError(errnoText("cannot create", path));
}

FileSink::~FileSink() {
  if (fd_ >= 0) ::close(fd_);
}

void FileSink::append(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) throw WriteError("'" + path_ + "' is closed");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      size_ += done;
      throw WriteError(errnoText("cannot write", path_));
    }
    if (n == 0) {
      size_ += done;
      throw WriteError("cannot write '" + path_ + "': no progress");
    }
    done += static_cast<std::size_t>(n);
  }
  size_ += done;
}

void FileSink::truncate(std::uint64_t size) {
  if (fd_ < 0) throw WriteError("'" + path_ + "' is closed");
  if (::ftruncate(fd_, static_cast<off_t>(size)) != 0 || ::lseek(fd_, static_cast<off_t>(size), SEEK_SET) < 0)
    throw WriteError(errnoText("cannot truncate", path_));
  size_ = size;
}

void FileSink::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  const bool synced = ::fsync(fd) == 0;
  const bool closed = ::close(fd) == 0;
  if (!synced || !closed) throw WriteError(errnoText("cannot close", path_));
}

}  // namespace sonoservo::mcap::detail
