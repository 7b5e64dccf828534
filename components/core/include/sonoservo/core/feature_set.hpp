#pragma once
// An ordered selection of features, optionally stacked over several sections of one image
// (METHOD 6, 10.3). Modelled on a visual feature as in ViSP: value s, interaction matrix L, error.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sonoservo/core/features.hpp"

namespace sonoservo {
inline namespace core {

class FeatureSet {
 public:
  /// `selection`: 3 to 6 distinct features per section; `sections`: how many sections are stacked.
  /// Throws std::invalid_argument on an empty, too long or repeated selection.
  explicit FeatureSet(std::vector<Feature> selection, int sections = 1);
  /// From public names (e.g. {"xg", "yg", "alpha", "sqrt_a", "l1"}); throws naming an unknown one.
  static FeatureSet fromNames(const std::vector<std::string>& names, int sections = 1);

  int rows() const { return static_cast<int>(selection_.size()) * sections_; }
  int sections() const { return sections_; }
  const std::vector<Feature>& selection() const { return selection_; }
  /// Row labels: the feature names, suffixed with "[k]" per section when stacked.
  std::vector<std::string> labels() const;

  /// s (METHOD 6): one SectionFeatures per stacked section, in order. Throws FeatureUndefined.
  Eigen::VectorXd value(const std::vector<SectionFeatures>& sections) const;
  /// L_s: the selected rows stacked. Throws FeatureUndefined, or std::logic_error without normals.
  Eigen::MatrixXd interaction(const std::vector<SectionFeatures>& sections) const;
  /// e = s - s*, with every alpha component wrapped into (-pi/2, pi/2] (METHOD 5.3).
  Eigen::VectorXd error(const Eigen::VectorXd& s, const Eigen::VectorXd& s_star) const;

 private:
  void requireSectionCount(const std::vector<SectionFeatures>& sections) const;
  std::vector<Feature> selection_;
  int sections_;
};

/// Wraps an angle difference into (-pi/2, pi/2] (alpha is defined modulo pi).
double wrapHalfTurn(double angle);

}  // namespace core
}  // namespace sonoservo
