#include "message_conversion.hpp"

#include <sonoservo/graph/message_conversions.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace sonoservo::control {

Contour contourOf(const msgs::NormalField_& field) {
  Contour c;
  c.points = graph::fromPointMsgs(field.points());
  c.normals = graph::fromVectorMsgs(field.normals());
  if (c.points.empty()) throw std::invalid_argument("normal field without contour points");
  if (c.points.size() != c.normals.size())
    throw std::invalid_argument("normal field has " + std::to_string(c.points.size()) + " points but " +
                                std::to_string(c.normals.size()) + " normals");
  return c;  // finiteness, orientation and self-intersection are checked by computeSectionFeatures
}

namespace {
std::vector<double> values(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
}  // namespace

msgs::ServoFeatures_ toFeaturesMessage(const ServoStep& step, const std::vector<std::string>& labels,
                                       std::uint32_t frame_sequence,
                                       const builtin_interfaces::msg::dds_::Time_& stamp) {
  msgs::ServoFeatures_ m;
  m.header().stamp(stamp);
  m.header().frame_id("probe");
  m.frame_sequence(frame_sequence);
  m.target_id(step.target_id < 0 ? 0u : static_cast<std::uint32_t>(step.target_id));
  m.names(labels);
  m.s(values(step.s));
  m.s_star(values(step.s_star));
  m.error(values(step.error));
  m.rows(static_cast<std::uint32_t>(step.interaction.rows()));
  m.cols(static_cast<std::uint32_t>(step.interaction.cols()));
  std::vector<double> matrix;
  for (int r = 0; r < step.interaction.rows(); ++r)
    for (int c = 0; c < step.interaction.cols(); ++c) matrix.push_back(step.interaction(r, c));
  m.interaction_matrix(matrix);
  return m;
}

msgs::ServoStatus_ toStatusMessage(const ServoStep& step) {
  msgs::ServoStatus_ m;
  m.header().stamp(graph::nowMsg());
  m.header().frame_id("probe");
  m.state(static_cast<std::uint8_t>(step.state));
  m.target_id(step.target_id < 0 ? 0u : static_cast<std::uint32_t>(step.target_id));
  m.iteration(static_cast<std::uint32_t>(step.iteration));
  m.error_norm(std::isfinite(step.error_norm) ? step.error_norm : -1.0);
  m.fault_reason(step.reason);
  return m;
}

}  // namespace sonoservo::control
