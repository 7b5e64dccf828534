#include "sonoservo/imaging/reslice.hpp"

#include <stdexcept>

#include "sonoservo/imaging/image_plane.hpp"

namespace sonoservo::imaging {

cv::Mat resliceVolume(const Volume& volume, const Pose& world_T_probe, const ImageGeometry& geometry, float outside) {
  if (volume.empty()) throw std::invalid_argument("reslice: the volume is empty");
  geometry.validate();
  if (!world_T_probe.allFinite()) throw std::invalid_argument("reslice: probe pose is not finite");
  // The pixel -> voxel-index map is affine, so walk it in voxel-index space.
  const ImagePlane plane(world_T_probe, geometry);
  const Eigen::Vector3d first = volume.worldToVoxel(plane.first_pixel);
  const Eigen::Vector3d origin_index = volume.worldToVoxel(Eigen::Vector3d::Zero());
  const Eigen::Vector3d column_step = volume.worldToVoxel(plane.column_step) - origin_index;
  const Eigen::Vector3d row_step = volume.worldToVoxel(plane.row_step) - origin_index;
  cv::Mat image(geometry.height_px, geometry.width_px, CV_32F);
  for (int r = 0; r < geometry.height_px; ++r) {
    float* out = image.ptr<float>(r);
    Eigen::Vector3d index = first + r * row_step;
    for (int c = 0; c < geometry.width_px; ++c, index += column_step) out[c] = volume.sampleIndex(index, outside);
  }
  return image;
}

}  // namespace sonoservo::imaging
