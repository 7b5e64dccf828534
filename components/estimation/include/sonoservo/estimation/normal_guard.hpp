#pragma once
// Guard of METHOD 12.1: a normal almost parallel to the image normal Z makes
// |K| = sqrt(Kx^2 + Ky^2) = |fz| / sqrt(fx^2 + fy^2) (3.28) explode and stalls the servo.
#include <Eigen/Core>
#include <string>

namespace sonoservo::estimation {

enum class KGuardMode {
  Clip,            ///< rescale fz so that |K| = k_max, keeping the in-plane direction
  PreviousNormal,  ///< reuse the index's previous (guarded) normal; clip when there is none
  Off,             ///< no guard (undefined normals are still replaced)
};
KGuardMode parseKGuardMode(const std::string& name);  ///< "clip", "previous", "off"

struct KGuardOptions {
  KGuardMode mode = KGuardMode::Clip;
  double k_max = 20.0;    ///< dimensionless, so the thesis-era value holds in SI
  void validate() const;  ///< throws std::invalid_argument naming the option
};

/// |K| of a normal (3.28); +inf when its in-plane part vanishes.
double kMagnitude(const Eigen::Vector3d& normal);

class NormalGuard {
 public:
  explicit NormalGuard(const KGuardOptions& options = {});
  /// Guards the 3 x L unit normals in place; zero or non-finite columns (undefined normals) are
  /// replaced too, by the previous normal or the in-plane outward normal (ty, -tx, 0) of the
  /// tangents. Returns how many columns were changed.
  int apply(Eigen::Matrix3Xd& normals, const Eigen::Matrix2Xd& tangents);
  void reset() { previous_.resize(3, 0); }

 private:
  Eigen::Vector3d clipped(const Eigen::Vector3d& normal, const Eigen::Vector2d& tangent) const;

  KGuardOptions options_;
  Eigen::Matrix3Xd previous_;
};

}  // namespace sonoservo::estimation
