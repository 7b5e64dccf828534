#pragma once
// Reading and writing volumes in the formats of the field: MetaImage (.mha with inline data,
// .mhd + .raw) and NRRD (.nrrd attached, .nhdr detached; raw or gzip encoding).
// Files store lengths in millimetres (the ITK / 3D Slicer convention); in memory a Volume is SI.
// Errors (bad header, truncated data, wrong dimensions, unsupported type) throw VolumeFormatError
// naming the file and the problem.
#include <string>

#include "sonoservo/imaging/volume.hpp"

namespace sonoservo::imaging {

struct VolumeFileOptions {
  double file_length_unit = 1e-3;  ///< metres per file length unit (1e-3: files in mm)
  bool gzip = false;               ///< NRRD only: gzip-encode the data when saving
};

/// Dispatches on the extension: .mha, .mhd, .nrrd, .nhdr.
Volume loadVolume(const std::string& path, const VolumeFileOptions& options = {});
/// Saves with volume.storedType. Throws VolumeFormatError if a value does not fit that type.
void saveVolume(const Volume& volume, const std::string& path, const VolumeFileOptions& options = {});

Volume loadMetaImage(const std::string& path, const VolumeFileOptions& options = {});
void saveMetaImage(const Volume& volume, const std::string& path, const VolumeFileOptions& options = {});
Volume loadNrrd(const std::string& path, const VolumeFileOptions& options = {});
void saveNrrd(const Volume& volume, const std::string& path, const VolumeFileOptions& options = {});

/// The readers on a file already in memory (`file` = its whole content; `path` names it in errors
/// and locates a detached data file, read with the same limits). Sizes are bounded: at most
/// kMaxVolumeVoxels voxels, the data must match the header's dimensions before the volume is
/// allocated, gzip data is never inflated beyond the size the header announces.
Volume parseMetaImage(const std::string& file, const std::string& path, const VolumeFileOptions& options = {});
Volume parseNrrd(const std::string& file, const std::string& path, const VolumeFileOptions& options = {});

}  // namespace sonoservo::imaging
