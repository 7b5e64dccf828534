#pragma once
// The two perception stages of the simulated loop, behind interfaces so that the servo loop does
// not know whether contours come from the exact slicer or from rendered and segmented images, nor
// whether normals come from the model or from an online estimator.
#include <memory>
#include <optional>
#include <stdexcept>
#include <random>
#include <string>
#include <vector>

#include "sonoservo/core/contour.hpp"
#include "sonoservo/config/world_config.hpp"
#include "sonoservo/core/pose.hpp"
#include "sonoservo/hardware/simulated/contact_model.hpp"
#include "sonoservo/phantom/phantom.hpp"

namespace sonoservo::sim {

/// Raised when the sensor sees no usable section (plane misses the object, track lost).
class SectionLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Imaging + segmentation: the section contours (probe frame, CCW, no normals) seen at a pose.
class SectionSensor {
 public:
  virtual ~SectionSensor() = default;
  /// Sections ordered by decreasing area. Throws SectionLost.
  virtual std::vector<Contour> observe(const Pose& world_T_probe) = 0;
  /// The world time (s) of the next observation: where a moving object (`motion:`) is. The
  /// sensors of the simulator's modes honour it; a sensor of a static world may ignore it.
  virtual void setWorldTime(double /*seconds*/) {}
  /// Sensors that form images write the image seen at a pose as a PNG with the current contours in
  /// green and the desired ones in red (thesis figures); returns false when there is no image.
  virtual bool writeSnapshot(const Pose& /*world_T_probe*/, const std::vector<Contour>& /*current*/,
                             const std::vector<Contour>& /*desired*/, const std::string& /*png_path*/) {
    return false;
  }
  /// The sections of the desired image: acquired at the target pose and segmented afresh (a
  /// segmentation started at `seed_point`, probe frame, or from the exact section), without
  /// disturbing the frame-to-frame tracking. Throws SectionLost when nothing is found there,
  /// config::ConfigError for a seed that cannot start a segmentation; std::logic_error for sensors that
  /// form no image.
  virtual std::vector<Contour> capture(const Pose& /*world_T_probe*/,
                                       const std::optional<Eigen::Vector2d>& /*seed_point*/) {
    throw std::logic_error("this sensor forms no image to capture a target from");
  }
};

/// Normals for each section: from the model, or estimated online from contours and odometry.
class NormalProvider {
 public:
  virtual ~NormalProvider() = default;
  /// Returns the sections with normals attached (the points may be resampled). Throws
  /// std::runtime_error with the reason when no trustworthy normals can be given this frame.
  virtual std::vector<Contour> attach(const std::vector<Contour>& sections, const Pose& world_T_probe) = 0;
  /// True while the provider is still warming up (start-up estimation, METHOD 9.9).
  virtual bool warmingUp() const { return false; }
  virtual std::string status() const { return "ok"; }
};

/// Exact sections from the phantom (with their exact normals), or with white Gaussian noise on
/// the points (then without normals). In contact with a body, a section is seen only when the
/// probe couples and every point lies in the coupled part of the image plane (the tissue under
/// the touching part of the face, hardware::simulated::CoupledImager's rule).
class SlicerSensor : public SectionSensor {
 public:
  SlicerSensor(const phantom::Phantom& phantom, int points, const config::NoiseSettings& noise,
               const std::optional<config::ContactSettings>& contact = std::nullopt, ObjectMotion motion = {});
  std::vector<Contour> observe(const Pose& world_T_probe) override;
  void setWorldTime(double seconds) override { time_ = seconds; }

 private:
  void addContourNoise(Contour& contour);
  void addRadialNoise(Contour& contour);
  void addXyNoise(Contour& contour);
  void checkCoupling(const std::vector<Contour>& sections, const Pose& world_T_probe) const;
  std::optional<hardware::simulated::ContactModel> contact_;
  const phantom::Phantom& phantom_;
  int points_;
  double noise_std_;
  config::NoiseModel noise_model_;
  std::mt19937_64 rng_;
  ObjectMotion motion_;
  double time_ = 0.0;
};

/// Model-based normals (METHOD 7): the gradient of the owning shape at each contour point (kept
/// as delivered when the sensor already attached exact ones, e.g. one per side of a corner).
class ModelNormals : public NormalProvider {
 public:
  explicit ModelNormals(const phantom::Phantom& phantom) : phantom_(phantom) {}
  std::vector<Contour> attach(const std::vector<Contour>& sections, const Pose& world_T_probe) override;

 private:
  const phantom::Phantom& phantom_;
};

}  // namespace sonoservo::sim
