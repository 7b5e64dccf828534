#pragma once
// The image sensor of the simulator (internal to the imaging modes): the simulated probe forms the
// image at the probe pose, the pipeline's segmentation (the graph's own) finds the sections in it.
#include <memory>
#include <opencv2/core.hpp>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/hardware/simulated/imager.hpp"
#include "sonoservo/pipeline/image_segmenter.hpp"
#include "sonoservo/sim/perception.hpp"

namespace sonoservo::imaging_sim {

/// B-mode images tracked by the polar snake (imaging: bmode), or binary images segmented every
/// frame (imaging: binary). Sections by identity (pipeline::ImageSegmenter). The snake starts
/// once, from the seed point or the exact section at the start pose; after that it only sees
/// images.
class ImageSensor : public sim::SectionSensor {
 public:
  /// Throws config::ConfigError when a snake has neither a seed point nor a phantom to start from.
  /// `clock`: the world time the imager reads (a moving object), set by setWorldTime.
  ImageSensor(const config::Scenario& scenario, std::unique_ptr<hardware::simulated::Imager> probe,
              std::shared_ptr<double> clock = std::make_shared<double>(0.0));
  void setWorldTime(double seconds) override { *clock_ = seconds; }
  std::vector<Contour> observe(const Pose& world_T_probe) override;
  std::vector<Contour> capture(const Pose& world_T_probe, const std::optional<Eigen::Vector2d>& seed_point) override;
  bool writeSnapshot(const Pose& world_T_probe, const std::vector<Contour>& current,
                     const std::vector<Contour>& desired, const std::string& png_path) override;

 private:
  const config::Scenario& scenario_;
  std::unique_ptr<hardware::simulated::Imager> probe_;
  std::shared_ptr<double> clock_;
  pipeline::ImageSegmenter segmenter_;
  bool started_ = false;
  std::uint64_t frame_ = 0, captures_ = 0;
  cv::Mat last_image_;
  Pose last_pose_;
};

}  // namespace sonoservo::imaging_sim
