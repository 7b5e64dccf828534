#pragma once
// Internal: raw voxel bytes <-> float values, gzip, whole-file I/O. Shared by the format readers.
#include <string>
#include <vector>

#include "sonoservo/imaging/volume.hpp"

namespace sonoservo::imaging::detail {

std::size_t bytesPerVoxel(VoxelType type);

/// Largest file the readers open: the largest volume's data (kMaxVolumeVoxels float32 voxels)
/// plus 1 MiB of header.
inline constexpr std::size_t kMaxVolumeFileBytes = kMaxVolumeVoxels * 4 + (std::size_t{1} << 20);

/// Bytes of voxel data a header announces: checkedVoxelCount(size) * bytesPerVoxel(type). Throws
/// VolumeFormatError naming `source` for a non-positive or too large size, before anything is
/// allocated.
std::size_t expectedDataBytes(const Eigen::Vector3i& size, VoxelType type, const std::string& source);
/// Throws VolumeFormatError naming `source` unless `bytes` holds exactly `expected` bytes.
void requireDataBytes(std::size_t present, std::size_t expected, VoxelType type, const std::string& source);

/// Decodes exactly voxel_count voxels. Throws VolumeFormatError naming `source` if the byte count
/// differs (truncated data, or dimensions that do not match the data).
std::vector<float> decodeVoxels(const std::string& bytes, std::size_t voxel_count, VoxelType type, bool big_endian,
                                const std::string& source);
/// Little-endian bytes. Throws VolumeFormatError if a value is not finite or does not fit the type.
std::string encodeVoxels(const std::vector<float>& values, VoxelType type, const std::string& target);

/// Inflates a gzip or zlib stream that must decode to exactly `expected_bytes`: decoding stops with
/// VolumeFormatError as soon as the output would exceed it (a gzip bomb never grows past the size
/// the header announced), and a shorter stream is reported as truncated.
std::string gunzip(const std::string& compressed, std::size_t expected_bytes, const std::string& source);
std::string gzip(const std::string& plain);

/// Reads a regular file of at most kMaxVolumeFileBytes (devices, FIFOs and directories are refused:
/// their size is not known before reading).
std::string readWholeFile(const std::string& path);
void writeWholeFile(const std::string& path, const std::string& content);

/// Directory part of a path ("" if none) and the path of `name` relative to it.
std::string siblingPath(const std::string& header_path, const std::string& name);
std::string trim(const std::string& text);
/// Parses exactly `count` numbers from a whitespace-separated list; throws naming `what`.
std::vector<double> parseNumbers(const std::string& text, std::size_t count, const std::string& what);

}  // namespace sonoservo::imaging::detail
