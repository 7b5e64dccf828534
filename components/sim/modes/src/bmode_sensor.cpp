#include <memory>

#include "sonoservo/hardware/bmode_probe.hpp"
#include "sonoservo/imaging/contour_overlay.hpp"
#include "sonoservo/imaging/phantom_field.hpp"
#include "sonoservo/imaging/polar_snake.hpp"
#include "sonoservo/imaging_sim/register.hpp"
#include "sonoservo/phantom/slicer.hpp"
#include "sonoservo/sim/servo_simulation.hpp"
#include "sonoservo/sim/yaml_fields.hpp"

namespace sonoservo::imaging_sim {
namespace {

using sim::ConfigError;

struct BModeSettings {
  ImageGeometry geometry;
  imaging::BModeParameters bmode;
  imaging::PolarSnakeOptions snake;
};

// probe_image: {width: m, depth: m, pixels: [w, h], origin: [x, y], seed, frame_noise,
//               inside_echogenicity, harmonics}. The image is centred on the probe origin by
// default so that any `imaging: contour` scenario also runs on rendered images.
BModeSettings settingsFromYaml(const sim::Scenario& s) {
  BModeSettings out;
  out.snake.output_points = s.contour_points;
  if (!s.probe_image || s.probe_image.IsNull()) {
    out.geometry.origin = {-out.geometry.width() / 2, -out.geometry.depth() / 2};
    return out;
  }
  const sim::YamlFields f(s.probe_image, "probe_image");
  f.allowOnly({"width", "depth", "pixels", "origin", "seed", "frame_noise", "inside_echogenicity", "harmonics"});
  ImageGeometry& g = out.geometry;
  if (f.has("pixels")) {
    const auto px = f.numbers("pixels", 2);
    g.width_px = static_cast<int>(px[0]);
    g.height_px = static_cast<int>(px[1]);
  }
  const double width = f.number("width", g.width()), depth = f.number("depth", g.depth());
  if (g.width_px < 16 || g.height_px < 16) throw ConfigError("probe_image.pixels: at least 16 x 16");
  if (!(width > 0) || !(depth > 0)) throw ConfigError("probe_image.width/depth: must be positive (m)");
  g.spacing_x = width / g.width_px;
  g.spacing_y = depth / g.height_px;
  g.origin = {-width / 2, -depth / 2};
  if (f.has("origin")) {
    const auto o = f.numbers("origin", 2);
    g.origin = {o[0], o[1]};
  }
  const int seed = f.integer("seed", 1);
  if (seed < 0) throw ConfigError("probe_image.seed: must be >= 0");
  out.bmode.seed = static_cast<std::uint64_t>(seed);
  out.bmode.frame_noise = f.number("frame_noise", out.bmode.frame_noise);
  out.bmode.inside_echogenicity = f.number("inside_echogenicity", out.bmode.inside_echogenicity);
  out.snake.harmonics = f.integer("harmonics", out.snake.harmonics);
  try {
    g.validate();
    out.bmode.validate();
    out.snake.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("probe_image: ") + e.what());
  }
  return out;
}

// Renders a B-mode frame at each pose and tracks the section with the polar snake. The snake is
// started once from the exact section at the start pose, standing in for the user's click in the
// thesis's interface (Fig. 5.15); after that it only sees images.
class BModeSensor : public sim::SectionSensor {
 public:
  BModeSensor(const sim::Scenario& s, const BModeSettings& settings)
      : scenario_(s),
        probe_(std::make_shared<imaging::PhantomField>(
                   std::shared_ptr<const phantom::Phantom>(&s.phantom, [](const phantom::Phantom*) {})),
               settings.geometry, settings.bmode),
        snake_(settings.geometry, settings.snake) {}

  std::vector<Contour> observe(const Pose& world_T_probe) override {
    const cv::Mat image = probe_.acquire(world_T_probe, frame_++);
    imaging::SnakeResult r;
    if (!snake_.initialised()) {
      std::vector<Contour> exact;
      try {
        exact = phantom::slice(scenario_.phantom, world_T_probe, {scenario_.contour_points, std::nullopt});
      } catch (const phantom::NoSection& e) {
        throw sim::SectionLost(e.what());
      }
      r = start(image, exact.front());
    } else {
      r = snake_.track(image);
    }
    if (r.status == imaging::TrackStatus::Lost) throw sim::SectionLost("snake lost the section: " + r.reason);
    return {r.contour};
  }

  bool writeSnapshot(const Pose& world_T_probe, const std::vector<Contour>& current,
                     const std::vector<Contour>& desired, const std::string& png_path) override {
    imaging::writeContourOverlayPng(png_path, probe_.acquire(world_T_probe, frame_), probe_.geometry(), current,
                                    desired);
    return true;
  }

 private:
  imaging::SnakeResult start(const cv::Mat& image, const Contour& exact) {
    try {
      return snake_.initialiseFromContour(image, exact);
    } catch (const std::exception& e) {  // the section does not fit the image, no edges, ...
      throw sim::SectionLost(e.what());
    }
  }

  const sim::Scenario& scenario_;
  hardware::BModeProbe probe_;
  imaging::PolarSnake snake_;
  std::uint64_t frame_ = 0;
};

}  // namespace

void registerImagingModes() {
  sim::registerImagingMode("bmode", [](const sim::Scenario& s) -> std::unique_ptr<sim::SectionSensor> {
    if (s.sections != 1) throw ConfigError("imaging: bmode tracks one section (sections: 1)");
    return std::make_unique<BModeSensor>(s, settingsFromYaml(s));
  });
}

}  // namespace sonoservo::imaging_sim
