// Voxel data behind a valid header: the first 4 bytes choose the dimensions (1..16 each), the voxel
// type, the byte order and raw / gzip, the rest is the data as it follows the header in the file.
// Reaches the data paths (decode, inflate, size checks) that header mutations rarely get to.
#include <cstdint>
#include <string>

#include "fuzz_volume_checks.hpp"
#include "sonoservo/imaging/volume_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const int nx = 1 + (data[0] & 15), ny = 1 + (data[1] & 15), nz = 1 + (data[2] & 15);
  static const char* const kTypes[] = {"uchar", "ushort", "float"};
  const char* type = kTypes[(data[3] & 3) % 3];
  const bool big = (data[3] & 4) != 0, gzip = (data[3] & 8) != 0, meta = (data[3] & 16) != 0;
  std::string header;
  if (meta) {
    static const char* const kMetaTypes[] = {"MET_UCHAR", "MET_USHORT", "MET_FLOAT"};
    header = "ObjectType = Image\nNDims = 3\nBinaryDataByteOrderMSB = " + std::string(big ? "True" : "False") +
             "\nCompressedData = " + (gzip ? "True" : "False") +
             "\nElementSpacing = 0.5 0.5 1\nDimSize = " + std::to_string(nx) + " " + std::to_string(ny) + " " +
             std::to_string(nz) + "\nElementType = " + kMetaTypes[(data[3] & 3) % 3] + "\nElementDataFile = LOCAL\n";
  } else {
    header = "NRRD0004\ntype: " + std::string(type) + "\ndimension: 3\nsizes: " + std::to_string(nx) + " " +
             std::to_string(ny) + " " + std::to_string(nz) +
             "\nspacings: 0.5 0.5 1\nendian: " + (big ? "big" : "little") + "\nencoding: " + (gzip ? "gzip" : "raw") +
             "\n\n";
  }
  const std::string file = header + std::string(reinterpret_cast<const char*>(data) + 4, size - 4);
  try {
    const auto volume = meta ? sonoservo::imaging::parseMetaImage(file, "/nonexistent-fuzz-dir/data.mha")
                             : sonoservo::imaging::parseNrrd(file, "/nonexistent-fuzz-dir/data.nrrd");
    sonoservo::fuzz::touchVolume(volume);
    if (volume.size() != Eigen::Vector3i(nx, ny, nz)) std::abort();
  } catch (const sonoservo::imaging::VolumeFormatError&) {
  }
  return 0;
}
