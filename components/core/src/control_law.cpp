#include "sonoservo/core/control_law.hpp"

#include <Eigen/SVD>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <stdexcept>
#include <vector>

namespace sonoservo {
inline namespace core {

void ControlLawParameters::validate() const {
  if (!(gain > 0.0) || !std::isfinite(gain)) throw std::invalid_argument("control.gain must be a positive number");
  if (!(max_condition > 1.0)) throw std::invalid_argument("control.max_condition must be greater than 1");
  if (!(max_linear_velocity > 0.0)) throw std::invalid_argument("control.max_linear_velocity must be positive");
  if (!(max_angular_velocity > 0.0)) throw std::invalid_argument("control.max_angular_velocity must be positive");
  if (excluded_axis < -1 || excluded_axis > 5)
    throw std::invalid_argument("control law: excluded_axis must be -1 .. 5");
  if (!(excluded_row_ratio >= 0.0 && excluded_row_ratio < 1.0))
    throw std::invalid_argument("control law: excluded_row_ratio must be in [0, 1)");
}

namespace {
// One name per InteractionChoice, in the enum's order: the one table both directions read.
constexpr std::array<std::string_view, 3> kInteractionNames = {"current", "desired", "mean"};
}  // namespace

std::string_view toString(InteractionChoice choice) { return kInteractionNames.at(static_cast<std::size_t>(choice)); }

InteractionChoice parseInteractionChoice(std::string_view name) {
  for (std::size_t k = 0; k < kInteractionNames.size(); ++k)
    if (name == kInteractionNames[k]) return static_cast<InteractionChoice>(k);
  throw std::invalid_argument("unknown interaction '" + std::string(name) + "' (expected current, desired or mean)");
}

std::string_view toString(ControlStatus status) {
  switch (status) {
    case ControlStatus::Ok: return "ok";
    case ControlStatus::Saturated: return "saturated";
    case ControlStatus::Fault: return "fault";
  }
  return "fault";
}

ControlCommand holdStill(std::string reason) {
  ControlCommand c;
  c.status = ControlStatus::Fault;
  c.reason = std::move(reason);
  return c;
}

double equilibratedConditionNumber(const Eigen::MatrixXd& L) {
  Eigen::MatrixXd scaled = L;
  for (Eigen::Index r = 0; r < scaled.rows(); ++r) {
    const double norm = scaled.row(r).norm();
    if (!(norm > 0.0)) return INFINITY;  // a feature that no motion changes
    scaled.row(r) /= norm;
  }
  // A zero column stays zero: harmless for k < 6 rows, rank-deficient (infinite) for k >= 6.
  for (Eigen::Index c = 0; c < scaled.cols(); ++c)
    if (const double norm = scaled.col(c).norm(); norm > 0.0) scaled.col(c) /= norm;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double sigma_min = sigma[sigma.size() - 1];
  return sigma_min > 0.0 ? sigma[0] / sigma_min : INFINITY;
}

ControlLaw::ControlLaw(ControlLawParameters parameters) : parameters_(parameters) { parameters_.validate(); }

ControlCommand ControlLaw::compute(const Eigen::MatrixXd& L, const Eigen::VectorXd& error) const {
  if (L.cols() != 6) return holdStill("interaction matrix must have 6 columns");
  if (L.rows() != error.size()) return holdStill("interaction matrix and error sizes differ");
  if (L.rows() < 1) return holdStill("no features");
  if (!L.allFinite()) return holdStill("interaction matrix is not finite");
  if (!error.allFinite()) return holdStill("feature error is not finite");
  const int excluded = parameters_.excluded_axis;
  if (excluded < 0) return limited(solve(L, error));
  // The columns vision drives (all but the excluded one), solved alone; the excluded component is 0.
  // Rows that (almost) only the excluded axis moves are the other loop's (excluded_row_ratio).
  std::vector<Eigen::Index> rows;
  for (Eigen::Index r = 0; r < L.rows(); ++r) {
    double rest = 0.0;
    for (int c = 0; c < 6; ++c)
      if (c != excluded) rest += L(r, c) * L(r, c);
    if (std::sqrt(rest) >= parameters_.excluded_row_ratio * std::abs(L(r, excluded))) rows.push_back(r);
  }
  if (rows.empty()) return holdStill("no feature left to vision: every row is the excluded axis's");
  Eigen::MatrixXd reduced(static_cast<Eigen::Index>(rows.size()), 5);
  Eigen::VectorXd reduced_error(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    reduced_error[static_cast<Eigen::Index>(i)] = error[rows[i]];
    for (int c = 0, k = 0; c < 6; ++c)
      if (c != excluded) reduced(static_cast<Eigen::Index>(i), k++) = L(rows[i], c);
  }
  ControlCommand out = solve(reduced, reduced_error);
  if (out.status == ControlStatus::Fault) return out;
  const Eigen::VectorXd five = out.velocity.head(5);
  for (int c = 0, k = 0; c < 6; ++c) out.velocity[c] = c == excluded ? 0.0 : five[k++];
  return limited(out);
}

// v = -lambda pinv(L) e over L's columns (its velocity sized like them, padded to 6), or a fault.
ControlCommand ControlLaw::solve(const Eigen::MatrixXd& L, const Eigen::VectorXd& error) const {
  // SVD pseudo-inverse: for k <= 6 independent rows it equals L^T (L L^T)^-1 (5.3), for k = 6 the
  // inverse, and it exposes the singular values the safety check needs.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(L, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double sigma_max = sigma[0];
  const double sigma_min = sigma[sigma.size() - 1];
  ControlCommand out;
  out.condition_number = equilibratedConditionNumber(L);
  if (!(sigma_max > 0.0) || !(sigma_min > 0.0) || !(out.condition_number <= parameters_.max_condition)) {
    std::ostringstream why;
    why << "interaction matrix is rank deficient or ill-conditioned (condition number " << out.condition_number << " > "
        << parameters_.max_condition << ")";
    ControlCommand fault = holdStill(why.str());
    fault.condition_number = out.condition_number;
    return fault;
  }
  const Eigen::VectorXd y = svd.matrixU().transpose() * error;
  const Eigen::VectorXd pinv_e = svd.matrixV() * y.cwiseQuotient(sigma);
  out.velocity.head(L.cols()) = -parameters_.gain * pinv_e;
  out.status = ControlStatus::Ok;
  return out;
}

// The twist scaled down uniformly to the velocity limits (Saturated when it was).
ControlCommand ControlLaw::limited(ControlCommand out) const {
  if (out.status == ControlStatus::Fault) return out;
  const double lin = out.velocity.head<3>().norm(), ang = out.velocity.tail<3>().norm();
  const double scale = std::min({1.0, parameters_.max_linear_velocity / lin, parameters_.max_angular_velocity / ang});
  if (scale < 1.0) {
    out.velocity *= scale;  // uniform scaling keeps the direction of the command
    out.status = ControlStatus::Saturated;
  }
  return out;
}

}  // namespace core
}  // namespace sonoservo
