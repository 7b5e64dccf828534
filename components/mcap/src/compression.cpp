#include "compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <memory>

namespace sonoservo::mcap::detail {

namespace {

std::vector<std::uint8_t> zstdCompress(std::span<const std::uint8_t> data, int level) {
  std::vector<std::uint8_t> out(ZSTD_compressBound(data.size()));
  const std::size_t n = ZSTD_compress(out.data(), out.size(), data.data(), data.size(), level);
  if (ZSTD_isError(n)) throw WriteError(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

std::vector<std::uint8_t> lz4Compress(std::span<const std::uint8_t> data, int level) {
  LZ4F_preferences_t prefs{};
  prefs.compressionLevel = level;
  prefs.frameInfo.contentSize = data.size();
  std::vector<std::uint8_t> out(LZ4F_compressFrameBound(data.size(), &prefs));
  const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), data.data(), data.size(), &prefs);
  if (LZ4F_isError(n)) throw WriteError(std::string("lz4: ") + LZ4F_getErrorName(n));
  out.resize(n);
  return out;
}

/// Output that grows with what the decompressor really produces (never beyond the claimed size), so a
/// small chunk claiming a huge size cannot make the reader allocate it.
class BoundedOutput {
 public:
  explicit BoundedOutput(std::uint64_t claimed) : claimed_(static_cast<std::size_t>(claimed)) {
    out_.resize(std::min<std::size_t>(claimed_, 1 << 20));
  }
  /// Room after `used` bytes, growing the buffer (doubling, capped at the claim) when it is full.
  std::uint8_t* room(std::size_t used, std::size_t& capacity) {
    if (used == out_.size() && out_.size() < claimed_) out_.resize(std::min(claimed_, out_.size() * 2 + 1));
    capacity = out_.size() - used;
    return out_.data() + used;
  }
  bool full(std::size_t used) const { return used == claimed_; }
  std::vector<std::uint8_t> take(std::size_t used) {
    out_.resize(used);
    return std::move(out_);
  }

 private:
  std::size_t claimed_;
  std::vector<std::uint8_t> out_;
};

std::vector<std::uint8_t> zstdDecompress(std::span<const std::uint8_t> data, std::uint64_t size, std::uint64_t at) {
  const unsigned long long known = ZSTD_getFrameContentSize(data.data(), data.size());
  if (known == ZSTD_CONTENTSIZE_ERROR) throw FormatError(at, "corrupt zstd chunk: not a zstd frame");
  if (known != ZSTD_CONTENTSIZE_UNKNOWN && known != size)
    throw FormatError(at,
                      "zstd chunk holds " + std::to_string(known) + " bytes, its record says " + std::to_string(size));
  thread_local std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> ctx(ZSTD_createDCtx(), &ZSTD_freeDCtx);
  if (!ctx) throw FormatError(at, "zstd: no decompression context");
  ZSTD_DCtx_reset(ctx.get(), ZSTD_reset_session_only);
  BoundedOutput out(size);
  ZSTD_inBuffer in{data.data(), data.size(), 0};
  std::size_t used = 0, status = 1;
  while (status != 0) {
    std::size_t capacity = 0;
    std::uint8_t* dst = out.room(used, capacity);
    if (capacity == 0) break;  // the claimed size is reached and the frame wants more
    ZSTD_outBuffer o{dst, capacity, 0};
    status = ZSTD_decompressStream(ctx.get(), &o, &in);
    if (ZSTD_isError(status)) throw FormatError(at, std::string("corrupt zstd chunk: ") + ZSTD_getErrorName(status));
    used += o.pos;
    if (o.pos == 0 && in.pos == in.size && status != 0) break;  // input ended mid-frame
  }
  if (status != 0 || used != size)
    throw FormatError(at, "zstd chunk holds " + std::to_string(used) + " bytes (frame " +
                              (status == 0 ? "complete" : "incomplete") + "), its record says " + std::to_string(size));
  return out.take(used);
}

/// One decompression context per thread, reused: LZ4F keeps its block buffers (up to the frame's
/// 4 MiB block size) in the context, and allocating them for every chunk dominated reading.
class Lz4Context {
 public:
  Lz4Context() {
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx_, LZ4F_VERSION))) ctx_ = nullptr;
  }
  ~Lz4Context() {
    if (ctx_) LZ4F_freeDecompressionContext(ctx_);
  }
  Lz4Context(const Lz4Context&) = delete;
  Lz4Context& operator=(const Lz4Context&) = delete;
  LZ4F_dctx* get() { return ctx_; }

 private:
  LZ4F_dctx* ctx_ = nullptr;
};

std::vector<std::uint8_t> lz4Decompress(std::span<const std::uint8_t> data, std::uint64_t size, std::uint64_t at) {
  thread_local Lz4Context context;
  LZ4F_dctx* ctx = context.get();
  if (!ctx) throw FormatError(at, "lz4: no decompression context");
  LZ4F_resetDecompressionContext(ctx);  // a previous corrupt frame may have left it mid-frame
  BoundedOutput out(size);
  std::size_t produced = 0, consumed = 0;
  std::size_t status = 1;
  while (status != 0 && consumed < data.size()) {
    std::size_t capacity = 0;
    std::uint8_t* dst = out.room(produced, capacity);
    std::size_t written = capacity, src = data.size() - consumed;
    status = LZ4F_decompress(ctx, dst, &written, data.data() + consumed, &src, nullptr);
    if (LZ4F_isError(status)) throw FormatError(at, std::string("corrupt lz4 chunk: ") + LZ4F_getErrorName(status));
    produced += written;
    consumed += src;
    if (written == 0 && src == 0) break;  // output full and the frame wants more: sizes disagree
  }
  if (status != 0 || produced != size)
    throw FormatError(at, "lz4 chunk holds " + std::to_string(produced) + " bytes (frame " +
                              (status == 0 ? "complete" : "incomplete") + "), its record says " + std::to_string(size));
  return out.take(produced);
}

}  // namespace

std::vector<std::uint8_t> compress(Compression compression, std::span<const std::uint8_t> data, int level) {
  switch (compression) {
    case Compression::Zstd: return zstdCompress(data, level);
    case Compression::Lz4: return lz4Compress(data, level);
    case Compression::None: break;
  }
  return {data.begin(), data.end()};
}

std::vector<std::uint8_t> decompress(const std::string& compression, std::span<const std::uint8_t> data,
                                     std::uint64_t uncompressedSize, std::uint64_t offset) {
  if (compression.empty()) {
    if (data.size() != uncompressedSize)
      throw FormatError(offset, "uncompressed chunk of " + std::to_string(data.size()) + " bytes, its record says " +
                                    std::to_string(uncompressedSize));
    return {data.begin(), data.end()};
  }
  if (compression == "zstd") return zstdDecompress(data, uncompressedSize, offset);
  if (compression == "lz4") return lz4Decompress(data, uncompressedSize, offset);
  throw FormatError(offset, "unknown chunk compression '" + compression + "'");
}

}  // namespace sonoservo::mcap::detail
