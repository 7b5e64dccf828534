// NRRD (.nrrd attached data, .nhdr + detached data file) reader and writer, 3-D scalar volumes,
// raw or gzip encoding. "space directions" gives one vector per axis (direction * spacing), as
// NRRD0004 defines it; "spacings" is accepted for files without a space.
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

struct NrrdHeader {
  std::map<std::string, std::string> fields;
  std::size_t data_offset = 0;
};

NrrdHeader parseNrrdHeader(const std::string& file, const std::string& path) {
  if (file.rfind("NRRD000", 0) != 0)
    throw VolumeFormatError(path + ": bad NRRD header: the file does not start with the NRRD000x magic");
  NrrdHeader header;
  std::size_t pos = file.find('\n');
  if (pos == std::string::npos) throw VolumeFormatError(path + ": bad NRRD header: no line after the magic");
  ++pos;
  while (pos < file.size()) {
    const std::size_t end = std::min(file.find('\n', pos), file.size());
    const std::string line = file.substr(pos, end - pos);
    pos = end + 1;
    if (trim(line).empty()) {  // the blank line ends the header; attached data follows
      header.data_offset = std::min(pos, file.size());
      return header;
    }
    if (line[0] == '#') continue;
    const auto colon = line.find(": ");
    if (colon != std::string::npos) {
      header.fields[trim(line.substr(0, colon))] = trim(line.substr(colon + 2));
    } else if (line.find(":=") == std::string::npos) {  // key:=value lines are free-form metadata
      throw VolumeFormatError(path + ": bad NRRD header line '" + trim(line).substr(0, 80) + "'");
    }
  }
  header.data_offset = file.size();  // detached headers may end without a blank line
  return header;
}

const std::string& requireField(const NrrdHeader& header, const std::string& key, const std::string& path) {
  const auto it = header.fields.find(key);
  if (it == header.fields.end()) throw VolumeFormatError(path + ": bad NRRD header: missing '" + key + "'");
  return it->second;
}

VoxelType nrrdType(const std::string& name, const std::string& path) {
  if (name == "uchar" || name == "unsigned char" || name == "uint8" || name == "uint8_t") return VoxelType::UInt8;
  if (name == "ushort" || name == "unsigned short" || name == "unsigned short int" || name == "uint16" ||
      name == "uint16_t")
    return VoxelType::UInt16;
  if (name == "float") return VoxelType::Float32;
  throw VolumeFormatError(path + ": unsupported NRRD type '" + name + "' (supported: uchar, ushort, float)");
}

std::string nrrdTypeName(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return "uchar";
    case VoxelType::UInt16: return "ushort";
    case VoxelType::Float32: return "float";
  }
  return "";
}

/// "(a,b,c) (d,e,f) (g,h,i)" -> three vectors.
std::vector<Eigen::Vector3d> parseVectors(const std::string& text, std::size_t count, const std::string& what) {
  std::string flat;
  for (char c : text) flat += (c == '(' || c == ')' || c == ',') ? ' ' : c;
  const auto n = parseNumbers(flat, 3 * count, what);
  std::vector<Eigen::Vector3d> vectors;
  for (std::size_t i = 0; i < count; ++i) vectors.emplace_back(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
  return vectors;
}

void parseGeometry(const NrrdHeader& header, double unit, const std::string& path, Eigen::Vector3d& spacing,
                   Pose& pose) {
  pose = Pose::identity();
  const auto directions = header.fields.find("space directions");
  if (directions != header.fields.end()) {
    const auto axes = parseVectors(directions->second, 3, path + ": space directions");
    for (int a = 0; a < 3; ++a) {
      spacing[a] = axes[a].norm() * unit;
      if (!(spacing[a] > 0.0))
        throw VolumeFormatError(path + ": space directions: axis " + std::to_string(a) + " is zero");
      pose.rotation.col(a) = axes[a].normalized();
    }
    if (!(pose.rotation.transpose() * pose.rotation).isIdentity(1e-5) || pose.rotation.determinant() < 0.0)
      throw VolumeFormatError(path + ": space directions are not a rotation (orthogonal, right-handed)");
  } else {
    const auto spacings = header.fields.find("spacings");
    const auto s = spacings == header.fields.end() ? std::vector<double>{1, 1, 1}
                                                   : parseNumbers(spacings->second, 3, path + ": spacings");
    spacing = Eigen::Vector3d(s[0], s[1], s[2]) * unit;
  }
  const auto origin = header.fields.find("space origin");
  if (origin != header.fields.end())
    pose.translation = parseVectors(origin->second, 1, path + ": space origin")[0] * unit;
}

}  // namespace

Volume loadNrrd(const std::string& path, const VolumeFileOptions& options) {
  return parseNrrd(detail::readWholeFile(path), path, options);
}

Volume parseNrrd(const std::string& file, const std::string& path, const VolumeFileOptions& options) {
  const NrrdHeader header = parseNrrdHeader(file, path);
  const std::string& dimension = requireField(header, "dimension", path);
  if (dimension != "3")
    throw VolumeFormatError(path + ": dimension: " + dimension + ", only 3-D volumes are supported");
  const auto sizes = parseNumbers(requireField(header, "sizes", path), 3, path + ": sizes");
  Eigen::Vector3i size;
  for (int a = 0; a < 3; ++a) {
    // Range first: casting a double beyond int's range is undefined.
    if (!(sizes[a] >= 1 && sizes[a] <= std::numeric_limits<int>::max()) || sizes[a] != std::floor(sizes[a]))
      throw VolumeFormatError(path + ": sizes must be 3 positive integers");
    size[a] = static_cast<int>(sizes[a]);
  }
  const VoxelType type = nrrdType(requireField(header, "type", path), path);
  const std::string& encoding = requireField(header, "encoding", path);
  if (encoding != "raw" && encoding != "gzip" && encoding != "gz")
    throw VolumeFormatError(path + ": unsupported NRRD encoding '" + encoding + "' (supported: raw, gzip)");
  bool big_endian = false;
  const auto endian = header.fields.find("endian");
  if (endian != header.fields.end()) {
    if (endian->second != "little" && endian->second != "big")
      throw VolumeFormatError(path + ": bad NRRD header: endian: '" + endian->second + "'");
    big_endian = endian->second == "big";
  }
  Eigen::Vector3d spacing;
  Pose pose;
  parseGeometry(header, options.file_length_unit, path, spacing, pose);

  std::string bytes;
  const auto data_file = header.fields.find("data file");
  const auto data_file_alt = header.fields.find("datafile");
  if (data_file != header.fields.end() || data_file_alt != header.fields.end()) {
    const std::string& name = data_file != header.fields.end() ? data_file->second : data_file_alt->second;
    if (name.rfind("LIST", 0) == 0 || name.find('%') != std::string::npos)
      throw VolumeFormatError(path + ": multi-file NRRD data ('" + name + "') is not supported");
    bytes = detail::readWholeFile(detail::siblingPath(path, name));
  } else {
    bytes = file.substr(header.data_offset);
  }
  // Sizes first: the data must match the header before the volume is allocated.
  const std::size_t expected = detail::expectedDataBytes(size, type, path);
  if (encoding != "raw") bytes = detail::gunzip(bytes, expected, path);
  detail::requireDataBytes(bytes.size(), expected, type, path);

  Volume volume;
  try {
    volume = Volume(size, spacing, pose);
  } catch (const std::invalid_argument& e) {
    throw VolumeFormatError(path + ": " + e.what());
  }
  volume.data() = detail::decodeVoxels(bytes, volume.voxelCount(), type, big_endian, path);
  volume.storedType = type;
  return volume;
}

void saveNrrd(const Volume& volume, const std::string& path, const VolumeFileOptions& options) {
  if (volume.empty()) throw VolumeFormatError(path + ": cannot save an empty volume");
  const bool detached = path.size() >= 5 && path.substr(path.size() - 5) == ".nhdr";
  const double u = 1.0 / options.file_length_unit;
  const Pose& pose = volume.worldTVolume();
  std::ostringstream h;
  h.precision(17);
  h << "NRRD0004\n# written by sonoservo (lengths in file units, default mm)\n";
  h << "type: " << nrrdTypeName(volume.storedType) << "\ndimension: 3\nspace: 3D-right-handed\n";
  h << "sizes: " << volume.size().x() << ' ' << volume.size().y() << ' ' << volume.size().z() << '\n';
  h << "space directions:";
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d axis = pose.rotation.col(a) * volume.spacing()[a] * u;
    h << " (" << axis.x() << ',' << axis.y() << ',' << axis.z() << ')';
  }
  h << "\nspace origin: (" << pose.translation.x() * u << ',' << pose.translation.y() * u << ','
    << pose.translation.z() * u << ")\n";
  h << "endian: little\nencoding: " << (options.gzip ? "gzip" : "raw") << '\n';
  std::string bytes = detail::encodeVoxels(volume.data(), volume.storedType, path);
  if (options.gzip) bytes = detail::gzip(bytes);
  if (!detached) {
    h << '\n';
    detail::writeWholeFile(path, h.str() + bytes);
    return;
  }
  const std::string data_path = path.substr(0, path.size() - 5) + (options.gzip ? ".raw.gz" : ".raw");
  h << "data file: " << std::filesystem::path(data_path).filename().string() << "\n\n";
  detail::writeWholeFile(data_path, bytes);
  detail::writeWholeFile(path, h.str());
}

}  // namespace sonoservo::imaging
