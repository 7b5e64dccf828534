#pragma once
// The visual features of one section and their interaction rows (METHOD 5).
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/core/moment_interaction.hpp"
#include "sonoservo/core/moments.hpp"

namespace sonoservo {
inline namespace core {

enum class Feature { Xg, Yg, Alpha, SqrtA, L1, L1OverSqrtA, Phi1, Phi2, I3OverA5, I4OverA5 };
inline constexpr int kFeatureCount = 10;
inline constexpr std::array<Feature, kFeatureCount> kAllFeatures = {
    Feature::Xg,          Feature::Yg,   Feature::Alpha, Feature::SqrtA,    Feature::L1,
    Feature::L1OverSqrtA, Feature::Phi1, Feature::Phi2,  Feature::I3OverA5, Feature::I4OverA5};

/// The public names: xg, yg, alpha, sqrt_a, l1, l1_over_sqrt_a, phi1, phi2, i3_over_a5, i4_over_a5.
std::string_view featureName(Feature f);
/// Throws std::invalid_argument "unknown feature 'x' (known: ...)".
Feature parseFeature(std::string_view name);

/// Raised when a selected feature is not defined for this section (e.g. alpha of a disc,
/// phi2 of a centrally symmetric section: METHOD 5.3, 5.5, 5.7, 5.8).
class FeatureUndefined : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Everything the method computes from one section: moments, every feature and, when the contour
/// carries normals, every feature's interaction row.
struct SectionFeatures {
  RawMoments moments;  ///< raw, probe frame, CCW (positive area)
  CentralMoments central;
  std::array<double, kFeatureCount> value{};
  std::array<RowVector6d, kFeatureCount> interaction{};                      ///< valid when has_interaction
  std::array<std::optional<std::string>, kFeatureCount> undefined_reason{};  ///< set when unusable
  bool has_interaction = false;

  double operator[](Feature f) const { return value[static_cast<int>(f)]; }
  const RowVector6d& row(Feature f) const { return interaction[static_cast<int>(f)]; }
  bool usable(Feature f) const { return !undefined_reason[static_cast<int>(f)].has_value(); }
  /// Throws FeatureUndefined naming the feature and why.
  void requireUsable(Feature f) const;
};

/// Validates the contour (throws InvalidContour), orients it counter-clockwise and computes all
/// features. The features and rows are evaluated in a frame centred on the centroid and mapped
/// back with the twist adjoint, which avoids the cancellation of the binomial expansion when the
/// section is far from the probe origin.
SectionFeatures computeSectionFeatures(const Contour& contour);

}  // namespace core
}  // namespace sonoservo
