#pragma once
// The visual servoing law v = -lambda pinv(L) (s - s*) (METHOD 6, (5.1)-(5.3)) with the safety
// checks a patient-facing robot needs: a rank-deficient or ill-conditioned L, or a non-finite
// input, yields a zero twist and a fault instead of a huge command.
//
// Conditioning rule: L mixes units (rows of m, rad and dimensionless features; columns of m/s and
// rad/s), so its raw sigma_max / sigma_min mostly measures the units: on an organ-sized union
// with phi2 it is 1e7-1e8 where the geometry is perfectly regular. The check therefore uses the
// condition number of the equilibrated L (every row scaled to unit norm, then every non-zero
// column): that number does not depend on the units of the features or of the twist, it is
// infinite for a rank-deficient L and large only when the features are nearly dependent.
// The command itself is the plain (pseudo-)inverse of the raw L (5.3), unchanged.
#include <Eigen/Core>
#include <string>

#include "sonoservo/core/pose.hpp"

namespace sonoservo {
inline namespace core {

struct ControlLawParameters {
  double gain = 0.7;                  ///< lambda, 1/s
  double max_condition = 1e6;         ///< above this equilibrated sigma_max / sigma_min, L is ill-conditioned
  double max_linear_velocity = 0.1;   ///< m/s; the twist is scaled down uniformly beyond it
  double max_angular_velocity = 1.0;  ///< rad/s
  /// A twist component (0..5: vx .. wz) another loop drives, or -1 (none). Hybrid force/vision
  /// control (METHOD 10.4) leaves vy (1) to the force loop: that column of L is dropped, the
  /// pseudo-inverse is taken over the other five, and the component is 0 in the command.
  int excluded_axis = -1;
  /// With an excluded axis, a feature whose row over the other five columns is shorter than this
  /// fraction of its excluded entry is the other loop's (yg under vy force control: at a section
  /// seen square-on its row is (0, -1, 0, 0, 0, 0)): its row is left out of the solve. Kept, it
  /// makes L rank-deficient near such poses and the pseudo-inverse turns the force loop's motion
  /// of that feature into large rotations.
  double excluded_row_ratio = 0.01;
  /// Throws std::invalid_argument naming the bad parameter.
  void validate() const;
};

/// Which interaction matrix the law inverts (`control.interaction`; METHOD 6, project): L(s) of the current
/// frame (the thesis), L(s*) of the target, or their mean. L(s*) is constant: on the far side of a
/// fold of the pose-to-features map (det L of the other sign) the equilibrium with the same s* is
/// unstable under it, and the law is not singular where det L(s) vanishes; the mean keeps part of
/// L(s)'s large-error behaviour. Both need the target's sections with normals.
enum class InteractionChoice { Current, Desired, Mean };
std::string_view toString(InteractionChoice choice);
InteractionChoice parseInteractionChoice(std::string_view name);  ///< throws std::invalid_argument

enum class ControlStatus { Ok, Saturated, Fault };
std::string_view toString(ControlStatus status);

struct ControlCommand {
  Twist velocity = Twist::Zero();
  ControlStatus status = ControlStatus::Fault;
  std::string reason;             ///< why a fault (empty otherwise)
  double condition_number = 0.0;  ///< of the equilibrated L (the number the check uses)
};

/// sigma_max / sigma_min of L with unit rows, then unit non-zero columns (see the rule above);
/// +inf for a zero row or a rank-deficient L.
double equilibratedConditionNumber(const Eigen::MatrixXd& L);

class ControlLaw {
 public:
  explicit ControlLaw(ControlLawParameters parameters = {});
  const ControlLawParameters& parameters() const { return parameters_; }

  /// L: k x 6 (3 <= k, full row rank when k <= 6; with an excluded axis, of the other 5 columns
  /// when k <= 5), error: k. Never throws on bad numbers: they produce a Fault with a zero twist.
  ControlCommand compute(const Eigen::MatrixXd& L, const Eigen::VectorXd& error) const;

 private:
  ControlCommand solve(const Eigen::MatrixXd& L, const Eigen::VectorXd& error) const;
  ControlCommand limited(ControlCommand command) const;
  ControlLawParameters parameters_;
};

/// A zero twist with a Fault status and the reason: the one safe output.
ControlCommand holdStill(std::string reason);

}  // namespace core
}  // namespace sonoservo
