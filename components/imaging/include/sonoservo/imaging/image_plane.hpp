#pragma once
// World positions of the pixels of a probe image: pixel (col, row) is the probe-frame point
// (x, y, 0) of ImageGeometry::pixelToProbe, mapped by world_T_probe (METHOD 1.1). The map is affine
// in (col, row), so rows are walked by adding a constant step instead of transforming each pixel.
#include <Eigen/Core>

#include "sonoservo/core/image_geometry.hpp"
#include "sonoservo/core/pose.hpp"

namespace sonoservo::imaging {

struct ImagePlane {
  Eigen::Vector3d first_pixel;  ///< world position of pixel (0, 0)
  Eigen::Vector3d column_step;  ///< world displacement of one column (+X of the probe)
  Eigen::Vector3d row_step;     ///< world displacement of one row (+Y, deeper)

  ImagePlane(const Pose& world_T_probe, const ImageGeometry& geometry)
      : first_pixel(world_T_probe.transform(Eigen::Vector3d(geometry.origin.x(), geometry.origin.y(), 0.0))),
        column_step(world_T_probe.rotation.col(0) * geometry.spacing_x),
        row_step(world_T_probe.rotation.col(1) * geometry.spacing_y) {}

  Eigen::Vector3d rowStart(double row) const { return first_pixel + row * row_step; }
  Eigen::Vector3d pixel(double col, double row) const { return first_pixel + col * column_step + row * row_step; }
};

}  // namespace sonoservo::imaging
