// MCAP files (`sonoservo play`, recordings from anywhere) -> the streaming reader with every CRC
// checked. The input is served from a memfd so the reader runs exactly as on a file. The limits are
// the reader's own bounds made small, so a claimed size can never make it allocate much.
#include <sonoservo/mcap/reader.hpp>

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const int fd = memfd_create("fuzz_mcap", 0);
  static const std::string path = "/proc/self/fd/" + std::to_string(fd);
  if (fd < 0 || ftruncate(fd, 0) != 0 || (size > 0 && pwrite(fd, data, size, 0) != static_cast<ssize_t>(size)))
    return 0;
  sonoservo::mcap::ReaderOptions options;
  options.maxRecordBytes = 256 << 10;
  options.maxChunkBytes = 256 << 10;
  std::uint64_t bytes = 0;
  sonoservo::mcap::ReadHandler handler;
  handler.onMessage = [&](const sonoservo::mcap::MessageView& m, const sonoservo::mcap::Channel&) {
    bytes += m.data.size();
    return true;
  };
  const auto report = sonoservo::mcap::readMcap(path, handler, options);
  if (report.complete && report.error) std::abort();  // a file cannot be both
  volatile std::uint64_t sink = bytes;                // the payloads were read
  (void)sink;
  return 0;
}
