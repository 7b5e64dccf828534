#pragma once
// The image sensors of the simulator (internal to the imaging modes): an imager forms the
// image at the probe pose, a segmentation turns it into section contours.
#include <memory>
#include <opencv2/core.hpp>

#include "imaging_settings.hpp"
#include "sonoservo/hardware/simulated/imager.hpp"
#include "sonoservo/imaging/polar_snake.hpp"
#include "sonoservo/sim/perception.hpp"

namespace sonoservo::imaging_sim {

/// B-mode images tracked by the polar snake. The snake starts once, from the seed point or the
/// exact section at the start pose; after that it only sees images.
class SnakeSensor : public sim::SectionSensor {
 public:
  /// Throws sim::ConfigError when there is neither a seed point nor a phantom to start from.
  SnakeSensor(const sim::Scenario& scenario, const ImagingSettings& settings,
              std::unique_ptr<hardware::simulated::Imager> probe);
  std::vector<Contour> observe(const Pose& world_T_probe) override;
  std::vector<Contour> capture(const Pose& world_T_probe, const std::optional<Eigen::Vector2d>& seed_point) override;
  bool writeSnapshot(const Pose& world_T_probe, const std::vector<Contour>& current,
                     const std::vector<Contour>& desired, const std::string& png_path) override;

 private:
  cv::Mat acquire(const Pose& world_T_probe);
  imaging::SnakeResult start(imaging::PolarSnake& snake, const cv::Mat& image, const Pose& world_T_probe,
                             const std::optional<Eigen::Vector2d>& seed, const std::string& seed_key);

  const sim::Scenario& scenario_;
  ImagingSettings settings_;
  std::unique_ptr<hardware::simulated::Imager> probe_;
  imaging::PolarSnake snake_;
  std::uint64_t frame_ = 0, captures_ = 0;
  cv::Mat last_image_;
  Pose last_pose_;
};

/// Binary images (black section on white) segmented by contour extraction every frame; sections
/// by decreasing area, resampled to contour_points at uniform arc length (METHOD 9.2).
class BinarySensor : public sim::SectionSensor {
 public:
  BinarySensor(const sim::Scenario& scenario, const ImagingSettings& settings,
               std::unique_ptr<hardware::simulated::Imager> probe);
  std::vector<Contour> observe(const Pose& world_T_probe) override;
  std::vector<Contour> capture(const Pose& world_T_probe, const std::optional<Eigen::Vector2d>& seed_point) override;
  bool writeSnapshot(const Pose& world_T_probe, const std::vector<Contour>& current,
                     const std::vector<Contour>& desired, const std::string& png_path) override;

 private:
  std::vector<Contour> segment(const cv::Mat& image) const;

  ImagingSettings settings_;
  std::unique_ptr<hardware::simulated::Imager> probe_;
  int points_;
  bool started_ = false;
  cv::Mat last_image_;
  Pose last_pose_;
};

}  // namespace sonoservo::imaging_sim
