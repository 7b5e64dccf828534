#pragma once
// Chunk compression with Debian's libzstd and liblz4 (the spec's "zstd" and "lz4" = LZ4 frame format).
#include <sonoservo/mcap/records.hpp>

#include <span>
#include <vector>

namespace sonoservo::mcap::detail {

std::vector<std::uint8_t> compress(Compression compression, std::span<const std::uint8_t> data, int level);

/// Decompresses a chunk's records that claim `uncompressedSize` bytes (already bounded by the caller);
/// throws FormatError at `offset` for an unknown algorithm, corrupt data or a size mismatch.
std::vector<std::uint8_t> decompress(const std::string& compression, std::span<const std::uint8_t> data,
                                     std::uint64_t uncompressedSize, std::uint64_t offset);

}  // namespace sonoservo::mcap::detail
