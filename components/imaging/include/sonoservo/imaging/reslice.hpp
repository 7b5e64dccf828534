#pragma once
// Reslicing a volume along the probe's image plane (METHOD 10.2, the thesis's volume simulator):
// every pixel's world point (image_plane.hpp) is looked up in the volume with trilinear interpolation.
#include <opencv2/core.hpp>

#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/imaging/volume.hpp"

namespace sonoservo::imaging {

/// CV_32FC1 image of the geometry's size; pixels outside the volume get `outside`.
/// Throws std::invalid_argument on an empty volume, bad geometry or non-finite pose.
cv::Mat resliceVolume(const Volume& volume, const Pose& world_T_probe, const ImageGeometry& geometry,
                      float outside = 0.0F);

}  // namespace sonoservo::imaging
