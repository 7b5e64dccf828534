// MetaImage (.mha / .mhd) reader and writer. TransformMatrix lists the direction of each volume
// axis in turn (ITK writes the direction matrix column by column), Offset is the world position of
// voxel (0,0,0), ElementSpacing the voxel size; lengths in file units (mm by default).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/imaging/volume_io.hpp"
#include "voxel_codec.hpp"

namespace sonoservo::imaging {
namespace {

using detail::parseNumbers;
using detail::trim;

struct MetaHeader {
  std::map<std::string, std::string> fields;
  std::size_t data_offset = 0;  ///< where inline (LOCAL) data starts
};

MetaHeader parseMetaHeader(const std::string& file, const std::string& path) {
  MetaHeader header;
  std::size_t pos = 0;
  while (pos < file.size()) {
    const std::size_t end = std::min(file.find('\n', pos), file.size());
    const std::string line = file.substr(pos, end - pos);
    pos = end + 1;
    if (trim(line).empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw VolumeFormatError(path + ": bad MetaImage header line '" + trim(line).substr(0, 80) + "' (no '=')");
    const std::string key = trim(line.substr(0, eq));
    header.fields[key] = trim(line.substr(eq + 1));
    if (key == "ElementDataFile") {  // always the last header field
      header.data_offset = std::min(pos, file.size());
      return header;
    }
  }
  throw VolumeFormatError(path + ": bad MetaImage header: no ElementDataFile field");
}

const std::string& requireField(const MetaHeader& header, const std::string& key, const std::string& path) {
  const auto it = header.fields.find(key);
  if (it == header.fields.end()) throw VolumeFormatError(path + ": bad MetaImage header: missing " + key);
  return it->second;
}

VoxelType metaElementType(const std::string& name, const std::string& path) {
  if (name == "MET_UCHAR") return VoxelType::UInt8;
  if (name == "MET_USHORT") return VoxelType::UInt16;
  if (name == "MET_FLOAT") return VoxelType::Float32;
  throw VolumeFormatError(path + ": unsupported MetaImage ElementType '" + name +
                          "' (supported: MET_UCHAR, MET_USHORT, MET_FLOAT)");
}

std::string metaElementName(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return "MET_UCHAR";
    case VoxelType::UInt16: return "MET_USHORT";
    case VoxelType::Float32: return "MET_FLOAT";
  }
  return "";
}

bool parseBool(const std::string& value, const std::string& key, const std::string& path) {
  if (value == "True" || value == "true" || value == "1") return true;
  if (value == "False" || value == "false" || value == "0") return false;
  throw VolumeFormatError(path + ": bad MetaImage header: " + key + " = '" + value + "' is not True/False");
}

Eigen::Vector3i parseDimSize(const std::string& text, const std::string& path) {
  const auto dims = parseNumbers(text, 3, path + ": DimSize");
  Eigen::Vector3i size;
  for (int a = 0; a < 3; ++a) {
    // Range first: casting a double beyond int's range is undefined.
    if (!(dims[a] >= 1 && dims[a] <= std::numeric_limits<int>::max()) || dims[a] != std::floor(dims[a]))
      throw VolumeFormatError(path + ": bad MetaImage header: DimSize must hold 3 positive integers, got '" + text +
                              "'");
    size[a] = static_cast<int>(dims[a]);
  }
  return size;
}

Pose parseMetaPose(const MetaHeader& header, double unit, const std::string& path) {
  Pose pose;
  for (const char* key : {"Offset", "Position", "Origin"}) {
    const auto it = header.fields.find(key);
    if (it != header.fields.end()) {
      const auto o = parseNumbers(it->second, 3, path + ": " + key);
      pose.translation = Eigen::Vector3d(o[0], o[1], o[2]) * unit;
      break;
    }
  }
  for (const char* key : {"TransformMatrix", "Rotation", "Orientation"}) {
    const auto it = header.fields.find(key);
    if (it == header.fields.end()) continue;
    const auto m = parseNumbers(it->second, 9, path + ": " + key);
    for (int axis = 0; axis < 3; ++axis)
      for (int row = 0; row < 3; ++row) pose.rotation(row, axis) = m[3 * axis + row];
    if (!(pose.rotation.transpose() * pose.rotation).isIdentity(1e-5) || pose.rotation.determinant() < 0.0)
      throw VolumeFormatError(path + ": " + std::string(key) + " is not a rotation (orthonormal, determinant +1)");
    break;
  }
  return pose;
}

}  // namespace

Volume loadMetaImage(const std::string& path, const VolumeFileOptions& options) {
  return parseMetaImage(detail::readWholeFile(path), path, options);
}

Volume parseMetaImage(const std::string& file, const std::string& path, const VolumeFileOptions& options) {
  const MetaHeader header = parseMetaHeader(file, path);
  const std::string& ndims = requireField(header, "NDims", path);
  if (ndims != "3") throw VolumeFormatError(path + ": NDims = " + ndims + ", only 3-D volumes are supported");
  const auto object_type = header.fields.find("ObjectType");
  if (object_type != header.fields.end() && object_type->second != "Image")
    throw VolumeFormatError(path + ": ObjectType = " + object_type->second + ", expected Image");
  const auto channels = header.fields.find("ElementNumberOfChannels");
  if (channels != header.fields.end() && channels->second != "1")
    throw VolumeFormatError(path + ": ElementNumberOfChannels = " + channels->second + ", only 1 is supported");

  const Eigen::Vector3i size = parseDimSize(requireField(header, "DimSize", path), path);
  const auto s = parseNumbers(requireField(header, "ElementSpacing", path), 3, path + ": ElementSpacing");
  const Eigen::Vector3d spacing = Eigen::Vector3d(s[0], s[1], s[2]) * options.file_length_unit;
  const VoxelType type = metaElementType(requireField(header, "ElementType", path), path);
  bool big_endian = false;
  for (const char* key : {"BinaryDataByteOrderMSB", "ElementByteOrderMSB"}) {
    const auto it = header.fields.find(key);
    if (it != header.fields.end()) big_endian = parseBool(it->second, key, path);
  }
  const auto compressed = header.fields.find("CompressedData");
  const bool is_compressed = compressed != header.fields.end() && parseBool(compressed->second, "CompressedData", path);

  const std::string& data_file = requireField(header, "ElementDataFile", path);
  std::string bytes;
  if (data_file == "LOCAL") {
    bytes = file.substr(header.data_offset);
  } else if (data_file == "LIST" || data_file.find('%') != std::string::npos) {
    throw VolumeFormatError(path + ": ElementDataFile = " + data_file + " (file lists) is not supported");
  } else {
    bytes = detail::readWholeFile(detail::siblingPath(path, data_file));
  }
  // Sizes first: the data must match the header before the volume is allocated.
  const std::size_t expected = detail::expectedDataBytes(size, type, path);
  if (is_compressed) bytes = detail::gunzip(bytes, expected, path);  // MetaIO writes zlib streams
  detail::requireDataBytes(bytes.size(), expected, type, path);

  Volume volume;
  try {
    volume = Volume(size, spacing, parseMetaPose(header, options.file_length_unit, path));
  } catch (const std::invalid_argument& e) {
    throw VolumeFormatError(path + ": " + e.what());
  }
  volume.data() = detail::decodeVoxels(bytes, volume.voxelCount(), type, big_endian, path);
  volume.storedType = type;
  return volume;
}

void saveMetaImage(const Volume& volume, const std::string& path, const VolumeFileOptions& options) {
  if (volume.empty()) throw VolumeFormatError(path + ": cannot save an empty volume");
  const bool inline_data = path.size() >= 4 && path.substr(path.size() - 4) == ".mha";
  const double u = 1.0 / options.file_length_unit;
  const Pose& pose = volume.worldTVolume();
  std::ostringstream h;
  h.precision(17);
  h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nCompressedData = False\n";
  h << "TransformMatrix =";
  for (int axis = 0; axis < 3; ++axis)
    for (int row = 0; row < 3; ++row) h << ' ' << pose.rotation(row, axis);
  h << "\nOffset = " << pose.translation.x() * u << ' ' << pose.translation.y() * u << ' ' << pose.translation.z() * u;
  h << "\nCenterOfRotation = 0 0 0\nAnatomicalOrientation = RAI\n";
  h << "ElementSpacing = " << volume.spacing().x() * u << ' ' << volume.spacing().y() * u << ' '
    << volume.spacing().z() * u << '\n';
  h << "DimSize = " << volume.size().x() << ' ' << volume.size().y() << ' ' << volume.size().z() << '\n';
  h << "ElementType = " << metaElementName(volume.storedType) << '\n';
  const std::string bytes = detail::encodeVoxels(volume.data(), volume.storedType, path);
  if (inline_data) {
    h << "ElementDataFile = LOCAL\n";
    detail::writeWholeFile(path, h.str() + bytes);
    return;
  }
  std::string raw_path = path;
  const auto dot = raw_path.find_last_of('.');
  raw_path = (dot == std::string::npos ? raw_path : raw_path.substr(0, dot)) + ".raw";
  h << "ElementDataFile = " << std::filesystem::path(raw_path).filename().string() << '\n';
  detail::writeWholeFile(raw_path, bytes);
  detail::writeWholeFile(path, h.str());
}

}  // namespace sonoservo::imaging
