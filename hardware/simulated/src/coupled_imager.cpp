#include "sonoservo/hardware/simulated/coupled_imager.hpp"

#include <stdexcept>

namespace sonoservo::hardware::simulated {

CoupledImager::CoupledImager(std::unique_ptr<Imager> inner, const config::ContactSettings& contact,
                             unsigned char silent_level)
    : inner_(std::move(inner)), contact_(contact), silent_level_(silent_level) {
  if (!inner_) throw std::invalid_argument("CoupledImager: no imager");
}

bool CoupledImager::imaged(const Pose& world_T_probe, const Eigen::Vector2d& p) const {
  return contact_.imaged(contact_.at(world_T_probe, Twist::Zero()), world_T_probe, p);
}

cv::Mat CoupledImager::image(const Pose& world_T_probe, std::uint64_t frame_index) {
  const ImageGeometry g = inner_->geometry();
  const ContactState state = contact_.at(world_T_probe, Twist::Zero());
  if (!state.inContact()) return cv::Mat(g.height_px, g.width_px, CV_8UC1, cv::Scalar(silent_level_));
  cv::Mat image = inner_->image(world_T_probe, frame_index);
  // ContactModel::imaged per pixel, with the depth below the skin written as affine in the pixel's
  // (x, y), d = d0 + a x + b y, so that a 640 x 640 frame costs no pose transform per pixel.
  const Eigen::Matrix3d& R = world_T_probe.rotation;
  const Eigen::Vector3d& n = contact_.settings().normal;
  const double d0 = state.penetration, a = -n.dot(R.col(0)), b = -n.dot(R.col(1));
  for (int row = 0; row < image.rows; ++row) {
    auto* line = image.ptr<unsigned char>(row);
    for (int col = 0; col < image.cols; ++col) {
      const Eigen::Vector2d p = g.pixelToProbe(col, row);
      const bool coupled = p.x() >= state.coupled_from && p.x() <= state.coupled_to;
      if (!coupled || !(d0 + a * p.x() + b * p.y() > 0.0)) line[col] = silent_level_;
    }
  }
  return image;
}

}  // namespace sonoservo::hardware::simulated
