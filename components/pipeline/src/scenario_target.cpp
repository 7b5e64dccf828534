#include "sonoservo/pipeline/scenario_target.hpp"

#include <stdexcept>

#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/pipeline/image_segmenter.hpp"

namespace sonoservo::pipeline {

ScenarioTarget captureScenarioTarget(const config::Scenario& scenario, int index, const DesiredSections& desired) {
  const config::TargetSpec& target = scenario.targets.at(index);
  const FeatureSet set = scenario.servo.featureSet();
  const bool from_image = scenario.servo.capture == config::Capture::Image;
  ScenarioTarget out;
  std::optional<CapturedTarget> exact;
  if (scenario.world.hasPhantom()) {
    phantom::SliceOptions options;
    options.points = scenario.servo.contour_points;
    std::vector<Contour> sections;
    try {
      sections = phantom::slice(scenario.world.phantom, target.pose, options);
    } catch (const phantom::NoSection&) {
      if (!from_image) throw;
    }
    if (!from_image) {
      exact = targetFromSections(std::move(sections), set, "the target pose");
    } else if (static_cast<int>(sections.size()) >= set.sections()) {
      try {  // with `capture: image` an exact s* that cannot be had is only not reported
        exact = targetFromSections(std::move(sections), set, "the target pose");
      } catch (const std::exception&) {
      }
    }
  }
  if (exact) out.exact_s_star = exact->s_star;
  if (!from_image) {
    if (!exact) throw std::runtime_error("capture: exact needs the scenario's phantom");
    out.desired = std::move(*exact);
    return out;
  }
  if (!desired) throw std::runtime_error("capture: image needs the scenario's imaging sensor");
  out.desired = targetFromSections(desired(target.pose, target.seed_point), set, "the target image");
  return out;
}

namespace {

// Passes of a fresh snake on the (still) desired image after it starts.
constexpr int kCaptureRefinePasses = 8;

std::string seedText(const Eigen::Vector2d& seed) {
  return "(" + std::to_string(seed.x()) + ", " + std::to_string(seed.y()) + ") m";
}

}  // namespace

std::vector<Contour> segmentDesiredImage(const config::Scenario& scenario, const cv::Mat& image,
                                         const ImageGeometry& geometry, const Pose& pose,
                                         const std::optional<Eigen::Vector2d>& seed_point) {
  SegmenterSettings settings = segmenterSettingsFor(scenario);
  const bool snake = settings.method == config::Segmentation::Snake;
  const bool phantom = scenario.world.hasPhantom();
  settings.seed_point = seed_point ? seed_point : (snake && !phantom ? settings.seed_point : std::nullopt);
  ImageSegmenter fresh(geometry, settings, phantom ? &scenario.world.phantom : nullptr);
  std::vector<SegmentedContour> found = fresh.segment(image, pose);
  if (snake)
    for (int pass = 0; pass < kCaptureRefinePasses && !found.empty(); ++pass) found = fresh.segment(image, pose);
  if (seed_point && !found.empty() && !fresh.seedFound())
    throw config::ConfigError("targets[].seed_point: " + seedText(*seed_point) +
                              " is outside every section of the image (seed outside the object)");
  if (found.empty()) throw std::runtime_error("no section in the target image: " + fresh.lastProblem());
  std::vector<Contour> out;
  for (auto& s : found) out.push_back(std::move(s.contour));
  return out;
}

}  // namespace sonoservo::pipeline
