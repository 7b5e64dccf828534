#include "voxel_codec.hpp"

#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "sonoservo/imaging/errors.hpp"

namespace sonoservo::imaging::detail {

std::size_t bytesPerVoxel(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return 1;
    case VoxelType::UInt16: return 2;
    case VoxelType::Float32: return 4;
  }
  return 0;
}

std::size_t expectedDataBytes(const Eigen::Vector3i& size, VoxelType type, const std::string& source) {
  try {
    return checkedVoxelCount(size) * bytesPerVoxel(type);  // <= 2^31: cannot overflow
  } catch (const std::invalid_argument& e) {
    throw VolumeFormatError(source + ": " + e.what());
  }
}

void requireDataBytes(std::size_t present, std::size_t expected, VoxelType type, const std::string& source) {
  if (present < expected)
    throw VolumeFormatError(source + ": truncated data: the header's dimensions need " + std::to_string(expected) +
                            " bytes of " + toString(type) + " but only " + std::to_string(present) + " are present");
  if (present > expected)
    throw VolumeFormatError(source + ": the data holds " + std::to_string(present) + " bytes but the header's " +
                            "dimensions need " + std::to_string(expected) + " (wrong dimensions or voxel type?)");
}

namespace {

template <typename T>
T readScalar(const char* p, bool swap) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  if (swap && sizeof(T) > 1) {
    auto* b = reinterpret_cast<unsigned char*>(&value);
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  }
  return value;
}

}  // namespace

std::vector<float> decodeVoxels(const std::string& bytes, std::size_t voxel_count, VoxelType type, bool big_endian,
                                const std::string& source) {
  const std::size_t width = bytesPerVoxel(type);
  if (voxel_count > kMaxVolumeVoxels) throw VolumeFormatError(source + ": too many voxels");
  requireDataBytes(bytes.size(), voxel_count * width, type, source);
  const bool swap = big_endian != (std::endian::native == std::endian::big);
  std::vector<float> values(voxel_count);
  const char* p = bytes.data();
  for (std::size_t n = 0; n < voxel_count; ++n, p += width) {
    switch (type) {
      case VoxelType::UInt8: values[n] = static_cast<unsigned char>(*p); break;
      case VoxelType::UInt16: values[n] = readScalar<std::uint16_t>(p, swap); break;
      case VoxelType::Float32: values[n] = readScalar<float>(p, swap); break;
    }
  }
  return values;
}

std::string encodeVoxels(const std::vector<float>& values, VoxelType type, const std::string& target) {
  const double max_value = type == VoxelType::UInt8 ? 255.0 : 65535.0;
  std::string bytes(values.size() * bytesPerVoxel(type), '\0');
  char* p = bytes.data();
  for (std::size_t n = 0; n < values.size(); ++n) {
    const float v = values[n];
    if (!std::isfinite(v))
      throw VolumeFormatError(target + ": voxel " + std::to_string(n) + " is not finite, cannot be saved");
    if (type == VoxelType::Float32) {
      std::memcpy(p, &v, 4);
      p += 4;
      continue;
    }
    const double rounded = std::round(v);
    if (rounded < 0.0 || rounded > max_value)
      throw VolumeFormatError(target + ": voxel " + std::to_string(n) + " = " + std::to_string(v) +
                              " does not fit the " + toString(type) + " voxel type");
    if (type == VoxelType::UInt8) {
      *p++ = static_cast<char>(static_cast<unsigned char>(rounded));
    } else {
      const auto u = static_cast<std::uint16_t>(rounded);
      std::memcpy(p, &u, 2);  // little endian on this platform (files say so)
      p += 2;
    }
  }
  static_assert(std::endian::native == std::endian::little, "encodeVoxels writes native order as little endian");
  return bytes;
}

std::string gunzip(const std::string& compressed, std::size_t expected_bytes, const std::string& source) {
  if (compressed.size() > std::numeric_limits<uInt>::max())
    throw VolumeFormatError(source + ": gzip data of " + std::to_string(compressed.size()) + " bytes is too large");
  // Deflate cannot expand more than 1032:1 (a 258-byte match in 2 bits): a stream too short for
  // the announced size is refused before the output is allocated.
  constexpr std::size_t kMaxDeflateRatio = 1032;
  if (expected_bytes / kMaxDeflateRatio > compressed.size() + 64)
    throw VolumeFormatError(source + ": gzip data of " + std::to_string(compressed.size()) + " bytes cannot hold the " +
                            std::to_string(expected_bytes) + " bytes the header's dimensions need (truncated)");
  z_stream stream{};
  // 32 + MAX_WBITS: accept both gzip (NRRD) and zlib (MetaIO CompressedData) streams.
  if (inflateInit2(&stream, 32 + MAX_WBITS) != Z_OK) throw VolumeFormatError(source + ": cannot start gzip decoder");
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  stream.avail_in = static_cast<uInt>(compressed.size());
  // Exactly the announced size plus one byte: a stream producing that extra byte is too long, and
  // nothing beyond it is ever inflated.
  std::string out(expected_bytes + 1, '\0');
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  int status = Z_OK;
  while (status == Z_OK && stream.avail_out > 0) status = inflate(&stream, Z_NO_FLUSH);
  const std::size_t produced = out.size() - stream.avail_out;
  inflateEnd(&stream);
  if (produced > expected_bytes)
    throw VolumeFormatError(source + ": gzip data inflates to more than the " + std::to_string(expected_bytes) +
                            " bytes the header's dimensions need");
  if (status != Z_STREAM_END)
    throw VolumeFormatError(source + ": gzip data is corrupt or truncated (zlib status " + std::to_string(status) +
                            ", " + std::to_string(produced) + " of " + std::to_string(expected_bytes) +
                            " bytes decoded)");
  out.resize(produced);
  return out;
}

std::string gzip(const std::string& plain) {
  z_stream stream{};
  if (deflateInit2(&stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw VolumeFormatError("gzip: cannot start encoder");
  std::string out(deflateBound(&stream, plain.size()), '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(plain.data()));
  stream.avail_in = static_cast<uInt>(plain.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  if (status != Z_STREAM_END) throw VolumeFormatError("gzip: compression failed");
  return out;
}

std::string readWholeFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw VolumeFormatError(path + ": cannot open file for reading (missing or not a regular file)");
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw VolumeFormatError(path + ": cannot open file for reading (" + error.message() + ")");
  if (size > kMaxVolumeFileBytes)
    throw VolumeFormatError(path + ": file of " + std::to_string(size) + " bytes exceeds the limit of " +
                            std::to_string(kMaxVolumeFileBytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw VolumeFormatError(path + ": cannot open file for reading");
  std::string content(static_cast<std::size_t>(size), '\0');
  in.read(content.data(), static_cast<std::streamsize>(content.size()));
  if (in.gcount() != static_cast<std::streamsize>(content.size()))
    throw VolumeFormatError(path + ": file changed size while being read");
  return content;
}

void writeWholeFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw VolumeFormatError(path + ": cannot open file for writing");
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  if (!out) throw VolumeFormatError(path + ": write failed");
}

std::string siblingPath(const std::string& header_path, const std::string& name) {
  const std::filesystem::path relative(name);
  if (relative.is_absolute()) return name;
  return (std::filesystem::path(header_path).parent_path() / relative).string();
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::vector<double> parseNumbers(const std::string& text, std::size_t count, const std::string& what) {
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    try {
      std::size_t used = 0;
      const double v = std::stod(token, &used);
      if (used != token.size() || !std::isfinite(v)) throw std::invalid_argument(token);
      values.push_back(v);
    } catch (const std::exception&) {
      throw VolumeFormatError(what + ": '" + token + "' is not a finite number");
    }
  }
  if (values.size() != count)
    throw VolumeFormatError(what + ": expected " + std::to_string(count) + " numbers, got " +
                            std::to_string(values.size()) + " in '" + text + "'");
  return values;
}

}  // namespace sonoservo::imaging::detail
