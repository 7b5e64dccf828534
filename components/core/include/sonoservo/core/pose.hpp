#pragma once
// Rigid poses and body-frame twists (METHOD 0, 1.2, 1.4). SI units: m, rad, s.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

// The core's namespace is sonoservo::core (folder = target = include prefix = namespace). It is an
// inline namespace: its vocabulary types (Pose, Twist, Contour, ImageGeometry, FeatureSet) are
// spoken by every layer, which names them unqualified from within sonoservo.
namespace sonoservo {
inline namespace core {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Body-frame twist (vx, vy, vz, wx, wy, wz) of the probe frame {Rs}, expressed in {Rs} (METHOD 1.2).
using Twist = Vector6d;

/// Skew matrix [a]x such that [a]x b = a x b (METHOD 0).
Eigen::Matrix3d skew(const Eigen::Vector3d& a);

/// Rotation matrix of a rotation vector theta*u (Rodrigues).
Eigen::Matrix3d rotationFromVector(const Eigen::Vector3d& theta_u);
/// Rotation vector theta*u, theta in [0, pi], of a rotation matrix.
Eigen::Vector3d rotationToVector(const Eigen::Matrix3d& R);

/// A frame {Rb} expressed in a frame {Ra}: aP = rotation * bP + translation (METHOD A.9).
struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  static Pose identity() { return {}; }
  /// From the public 6-vector [x, y, z, tux, tuy, tuz] (position in m, rotation vector in rad).
  static Pose fromVector(const Vector6d& v);
  static Pose fromVector(const std::array<double, 6>& v);
  /// Back to [x, y, z, tux, tuy, tuz].
  Vector6d toVector() const;

  Pose operator*(const Pose& other) const;  ///< aTb * bTc = aTc
  Pose inverse() const;
  Eigen::Vector3d transform(const Eigen::Vector3d& p) const { return rotation * p + translation; }
  Eigen::Vector3d inverseTransform(const Eigen::Vector3d& p) const { return rotation.transpose() * (p - translation); }
  bool allFinite() const { return rotation.allFinite() && translation.allFinite(); }
};

/// Exponential map of a twist xi = (v, w) applied for unit time: the displacement (dR, dp) of METHOD 1.4.
Pose expSE3(const Twist& xi);
/// Its inverse for rotations below pi: the twist xi with expSE3(xi) = d.
Twist logSE3(const Pose& d);

/// Moves a pose by a constant body-frame twist held for `period` seconds (METHOD 1.4):
/// p <- p + R dp, R <- R dR.
Pose applyBodyTwist(const Pose& world_T_probe, const Twist& twist, double period);

/// The body twist of frame {Ra} when a rigidly attached frame {Rb} moves with body twist xi_b:
/// xi_a = Ad(a_T_b) xi_b, i.e. w_a = R w_b, v_a = R v_b + t x (R w_b), so that
/// a_T_b exp(xi_b) b_T_a = exp(xi_a) (used for the flange when the probe's twist is commanded).
Twist transformBodyTwist(const Pose& a_T_b, const Twist& xi_b);

/// Position error (m) and rotation error (rad, angle of the relative rotation) between two poses.
double positionDistance(const Pose& a, const Pose& b);
double rotationDistance(const Pose& a, const Pose& b);

/// Parses "x,y,z,tux,tuy,tuz"; throws std::invalid_argument naming the problem.
Pose parsePose(const std::string& text);

}  // namespace core
}  // namespace sonoservo
