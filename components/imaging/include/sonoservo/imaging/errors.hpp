#pragma once
// Exceptions of the imaging area. Each names what is wrong so the caller can report it as is.
#include <stdexcept>

namespace sonoservo::imaging {

/// A volume file that cannot be read or written: bad header, truncated data, unsupported type.
class VolumeFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An image the imaging code cannot use: empty, wrong size for the geometry, wrong encoding.
class InvalidImage : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A segmentation that cannot start: seed outside the image or outside any object.
class SegmentationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sonoservo::imaging
