// Scenario values <-> enums: the one place the accepted spellings are listed.
#include <stdexcept>

#include "sonoservo/config/scenario.hpp"

namespace sonoservo::config {

std::string imagingModeName(ImagingMode mode) {
  switch (mode) {
    case ImagingMode::Contour: return "contour";
    case ImagingMode::BMode: return "bmode";
    case ImagingMode::Binary: return "binary";
  }
  return "?";
}

std::string volumeShapeName(VolumeGenerator::Shape shape) {
  return shape == VolumeGenerator::Shape::Egg ? "egg" : "asymmetric";
}

std::string normalSourceName(NormalSource source) {
  switch (source) {
    case NormalSource::Model: return "model";
    case NormalSource::StraightLine: return "straight_line";
    case NormalSource::CurvedLine: return "curved_line";
    case NormalSource::Quadric: return "quadric";
    case NormalSource::Kalman: return "kalman";
  }
  return "?";
}

std::string captureName(Capture capture) { return capture == Capture::Image ? "image" : "exact"; }

std::string segmentationName(Segmentation method) {
  switch (method) {
    case Segmentation::None: return "none";
    case Segmentation::Snake: return "snake";
    case Segmentation::Threshold: return "binary";
  }
  return "?";
}

std::optional<NormalSource> normalSourceFromName(const std::string& name) {
  const std::vector<std::string> names = supportedNormalSources();  // in the enum's order
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<NormalSource>(i);
  return std::nullopt;
}

estimation::Method estimationMethod(NormalSource source) {
  switch (source) {
    case NormalSource::StraightLine: return estimation::Method::StraightLine;
    case NormalSource::CurvedLine: return estimation::Method::CurvedLine;
    case NormalSource::Quadric: return estimation::Method::Quadric;
    case NormalSource::Kalman: return estimation::Method::Kalman;
    case NormalSource::Model: break;
  }
  throw std::invalid_argument("normals: model has no estimation method");
}

std::vector<std::string> supportedNormalSources() {
  return {"model", "straight_line", "curved_line", "quadric", "kalman"};
}
std::vector<std::string> supportedImagingModes() { return {"contour", "bmode", "binary"}; }

}  // namespace sonoservo::config
