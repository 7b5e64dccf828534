#include "sonoservo/core/feature_set.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sonoservo {
inline namespace core {

double wrapHalfTurn(double angle) {
  const double pi = std::numbers::pi;
  double wrapped = std::fmod(angle + pi / 2, pi);
  if (wrapped <= 0) wrapped += pi;
  return wrapped - pi / 2;
}

FeatureSet::FeatureSet(std::vector<Feature> selection, int sections)
    : selection_(std::move(selection)), sections_(sections) {
  if (selection_.size() < 3 || selection_.size() > 6)
    throw std::invalid_argument("a feature set needs 3 to 6 features per section, got " +
                                std::to_string(selection_.size()));
  for (std::size_t i = 0; i < selection_.size(); ++i)
    if (std::count(selection_.begin(), selection_.end(), selection_[i]) > 1)
      throw std::invalid_argument("feature '" + std::string(featureName(selection_[i])) + "' is selected twice");
  if (sections_ < 1) throw std::invalid_argument("a feature set needs at least one section");
}

FeatureSet FeatureSet::fromNames(const std::vector<std::string>& names, int sections) {
  std::vector<Feature> selection;
  for (const auto& n : names) selection.push_back(parseFeature(n));
  return FeatureSet(std::move(selection), sections);
}

std::vector<std::string> FeatureSet::labels() const {
  std::vector<std::string> out;
  for (int s = 0; s < sections_; ++s)
    for (Feature f : selection_) {
      // Appended piecewise: gcc 12's "const char* + std::string&&" trips a false -Wrestrict (PR 105329).
      std::string label(featureName(f));
      if (sections_ > 1) label.append("[").append(std::to_string(s)).append("]");
      out.push_back(std::move(label));
    }
  return out;
}

void FeatureSet::requireSectionCount(const std::vector<SectionFeatures>& sections) const {
  if (static_cast<int>(sections.size()) != sections_)
    throw std::invalid_argument("feature set expects " + std::to_string(sections_) + " section(s), got " +
                                std::to_string(sections.size()));
}

Eigen::VectorXd FeatureSet::value(const std::vector<SectionFeatures>& sections) const {
  requireSectionCount(sections);
  Eigen::VectorXd s(rows());
  int r = 0;
  for (const auto& section : sections)
    for (Feature f : selection_) {
      section.requireUsable(f);
      s[r++] = section[f];
    }
  return s;
}

Eigen::MatrixXd FeatureSet::interaction(const std::vector<SectionFeatures>& sections) const {
  requireSectionCount(sections);
  Eigen::MatrixXd L(rows(), 6);
  int r = 0;
  for (const auto& section : sections) {
    if (!section.has_interaction) throw std::logic_error("interaction matrix requested for a contour without normals");
    for (Feature f : selection_) {
      section.requireUsable(f);
      L.row(r++) = section.row(f);
    }
  }
  return L;
}

Eigen::VectorXd FeatureSet::error(const Eigen::VectorXd& s, const Eigen::VectorXd& s_star) const {
  if (s.size() != rows() || s_star.size() != rows())
    throw std::invalid_argument("feature vectors must have " + std::to_string(rows()) + " rows");
  Eigen::VectorXd e = s - s_star;
  int r = 0;
  for (int k = 0; k < sections_; ++k)
    for (Feature f : selection_) {
      if (f == Feature::Alpha) e[r] = wrapHalfTurn(e[r]);
      ++r;
    }
  return e;
}

}  // namespace core
}  // namespace sonoservo
