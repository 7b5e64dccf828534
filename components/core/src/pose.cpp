#include "sonoservo/core/pose.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace sonoservo {
inline namespace core {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

Eigen::Matrix3d rotationFromVector(const Eigen::Vector3d& theta_u) {
  const double theta = theta_u.norm();
  if (theta < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(theta, theta_u / theta).toRotationMatrix();
}

Eigen::Vector3d rotationToVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Pose Pose::fromVector(const Vector6d& v) {
  Pose p;
  p.translation = v.head<3>();
  p.rotation = rotationFromVector(v.tail<3>());
  return p;
}

Pose Pose::fromVector(const std::array<double, 6>& v) {
  return fromVector(Vector6d(Eigen::Map<const Vector6d>(v.data())));
}

Vector6d Pose::toVector() const {
  Vector6d v;
  v << translation, rotationToVector(rotation);
  return v;
}

Pose Pose::operator*(const Pose& other) const {
  Pose out;
  out.rotation = rotation * other.rotation;
  out.translation = rotation * other.translation + translation;
  return out;
}

Pose Pose::inverse() const {
  Pose out;
  out.rotation = rotation.transpose();
  out.translation = -(rotation.transpose() * translation);
  return out;
}

Pose expSE3(const Twist& xi) {
  const Eigen::Vector3d v = xi.head<3>();
  const Eigen::Vector3d phi = xi.tail<3>();
  const double th = phi.norm();
  const Eigen::Matrix3d W = skew(phi);
  // Below 1e-2 rad the closed forms (1-cos)/th^2 and (th-sin)/th^3 lose digits to cancellation
  // (1e-8 relative at 1e-4); their Taylor series to th^4 are exact to ~1e-17 there.
  const double t2 = th * th;
  const double a = th < 1e-2 ? 0.5 - t2 / 24.0 + t2 * t2 / 720.0 : (1.0 - std::cos(th)) / t2;
  const double b = th < 1e-2 ? 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 : (th - std::sin(th)) / (t2 * th);
  Pose d;
  d.rotation = rotationFromVector(phi);
  d.translation = (Eigen::Matrix3d::Identity() + a * W + b * W * W) * v;
  return d;
}

Twist logSE3(const Pose& d) {
  const Eigen::Vector3d phi = rotationToVector(d.rotation);
  const double th = phi.norm();
  const Eigen::Matrix3d W = skew(phi);
  // V^-1 = I - W/2 + c W^2, c = (1 - th sin th / (2 (1 - cos th))) / th^2 (series below 1e-2 rad).
  const double t2 = th * th;
  const double c = th < 1e-2 ? 1.0 / 12.0 + t2 / 720.0 : (1.0 - th * std::sin(th) / (2.0 * (1.0 - std::cos(th)))) / t2;
  Twist xi;
  xi.tail<3>() = phi;
  xi.head<3>() = (Eigen::Matrix3d::Identity() - 0.5 * W + c * W * W) * d.translation;
  return xi;
}

Pose applyBodyTwist(const Pose& world_T_probe, const Twist& twist, double period) {
  return world_T_probe * expSE3(twist * period);
}

Twist transformBodyTwist(const Pose& a_T_b, const Twist& xi_b) {
  Twist xi_a;
  xi_a.tail<3>() = a_T_b.rotation * xi_b.tail<3>();
  xi_a.head<3>() = a_T_b.rotation * xi_b.head<3>() + a_T_b.translation.cross(xi_a.tail<3>());
  return xi_a;
}

double positionDistance(const Pose& a, const Pose& b) { return (a.translation - b.translation).norm(); }

double rotationDistance(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.rotation.transpose() * b.rotation).angle();
}

Pose parsePose(const std::string& text) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (item.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw std::invalid_argument("pose: '" + item + "' is not a number (expected x,y,z,tux,tuy,tuz)");
    }
  }
  if (values.size() != 6)
    throw std::invalid_argument("pose: expected 6 comma-separated numbers x,y,z,tux,tuy,tuz, got " +
                                std::to_string(values.size()));
  Vector6d v;
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(values[i])) throw std::invalid_argument("pose: value " + std::to_string(i) + " is not finite");
    v[i] = values[i];
  }
  return Pose::fromVector(v);
}

}  // namespace core
}  // namespace sonoservo
