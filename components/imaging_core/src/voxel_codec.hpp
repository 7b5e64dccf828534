#pragma once
// Internal: raw voxel bytes <-> float values, gzip, whole-file I/O. Shared by the format readers.
#include <string>
#include <vector>

#include "sonoservo/imaging/volume.hpp"

namespace sonoservo::imaging::detail {

std::size_t bytesPerVoxel(VoxelType type);

/// Decodes exactly voxel_count voxels. Throws VolumeFormatError naming `source` if the byte count
/// differs (truncated data, or dimensions that do not match the data).
std::vector<float> decodeVoxels(const std::string& bytes, std::size_t voxel_count, VoxelType type, bool big_endian,
                                const std::string& source);
/// Little-endian bytes. Throws VolumeFormatError if a value is not finite or does not fit the type.
std::string encodeVoxels(const std::vector<float>& values, VoxelType type, const std::string& target);

std::string gunzip(const std::string& compressed, const std::string& source);
std::string gzip(const std::string& plain);

std::string readWholeFile(const std::string& path);
void writeWholeFile(const std::string& path, const std::string& content);

/// Directory part of a path ("" if none) and the path of `name` relative to it.
std::string siblingPath(const std::string& header_path, const std::string& name);
std::string trim(const std::string& text);
/// Parses exactly `count` numbers from a whitespace-separated list; throws naming `what`.
std::vector<double> parseNumbers(const std::string& text, std::size_t count, const std::string& what);

}  // namespace sonoservo::imaging::detail
