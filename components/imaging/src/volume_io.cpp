#include "sonoservo/imaging/volume_io.hpp"

#include <algorithm>
#include <filesystem>

#include "sonoservo/imaging/errors.hpp"

namespace sonoservo::imaging {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

Volume loadVolume(const std::string& path, const VolumeFileOptions& options) {
  const std::string ext = lowerExtension(path);
  if (ext == ".mha" || ext == ".mhd") return loadMetaImage(path, options);
  if (ext == ".nrrd" || ext == ".nhdr") return loadNrrd(path, options);
  throw VolumeFormatError(path + ": unknown volume extension '" + ext + "' (expected .mha, .mhd, .nrrd or .nhdr)");
}

void saveVolume(const Volume& volume, const std::string& path, const VolumeFileOptions& options) {
  const std::string ext = lowerExtension(path);
  if (ext == ".mha" || ext == ".mhd") return saveMetaImage(volume, path, options);
  if (ext == ".nrrd" || ext == ".nhdr") return saveNrrd(volume, path, options);
  throw VolumeFormatError(path + ": unknown volume extension '" + ext + "' (expected .mha, .mhd, .nrrd or .nhdr)");
}

}  // namespace sonoservo::imaging
