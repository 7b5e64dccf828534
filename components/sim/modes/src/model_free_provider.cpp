#include <string>

#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/pipeline/section_normals.hpp"
#include "sonoservo/sim/servo_simulation.hpp"
#include "sonoservo/sim/yaml_fields.hpp"

namespace sonoservo::estimation_sim {
namespace {

using estimation::Health;

// The pipeline's model-free stage, one estimator per stacked section (METHOD 10.3), as the graph's
// estimation component runs it; sections are matched by their rank (largest first).
class ModelFreeProvider : public sim::NormalProvider {
 public:
  ModelFreeProvider(const estimation::ModelFreeConfig& config, int sections) : normals_(config, sections) {}

  std::vector<Contour> attach(const std::vector<Contour>& sections, const Pose& world_T_probe) override {
    std::vector<Contour> out;
    warming_up_ = false;
    status_ = "ok";
    for (std::size_t i = 0; i < sections.size(); ++i) {
      pipeline::SectionEstimate e = normals_.update(static_cast<std::uint32_t>(i), sections[i], world_T_probe);
      if (!e.hasNormals()) throw std::runtime_error("normal estimation: " + e.reason);
      if (e.warmingUp()) warming_up_ = true;
      if (e.health != Health::Ok) status_ = estimation::healthName(e.health) + ": " + e.reason;
      out.push_back(std::move(e.contour));
    }
    return out;  // while warming up the normals are provisional: the loop keeps to the open loop
  }
  bool warmingUp() const override { return warming_up_; }
  std::string status() const override { return status_; }

 private:
  pipeline::SectionNormals normals_;
  bool warming_up_ = true;
  std::string status_ = "warming_up";
};

}  // namespace

estimation::ModelFreeConfig configFromYaml(const std::string& method_name, const YAML::Node& node, int points) {
  using sim::ConfigError;
  estimation::ModelFreeConfig c = estimation::ModelFreeConfig::defaultsFor(estimation::parseMethod(method_name));
  c.resampling.point_count = points;
  if (node && !node.IsNull()) {
    const sim::YamlFields f(node, "estimator");
    f.allowOnly({"beta", "beta0", "f0", "epsilon0", "n_ls", "segment_points", "start_up", "length_scale",
                 "kalman_measurement_sigma", "kalman_process_sigma", "tangent", "fourier_harmonics", "smooth_points",
                 "k_guard", "k_max", "max_point_jump", "outlier_angle", "outlier_window"});
    auto& e = c.estimator;
    e.beta = f.number("beta", e.beta);
    if (f.has("beta0")) e.beta0 = f.number("beta0");
    e.f0 = f.number("f0", e.f0);
    e.epsilon0 = f.number("epsilon0", e.epsilon0);
    e.n_ls = f.integer("n_ls", e.n_ls);
    e.segment_points = f.integer("segment_points", e.segment_points);
    e.length_scale = f.number("length_scale", e.length_scale);
    e.kalman_measurement_sigma = f.number("kalman_measurement_sigma", e.kalman_measurement_sigma);
    e.kalman_process_sigma = f.number("kalman_process_sigma", e.kalman_process_sigma);
    try {
      if (f.has("start_up")) e.start_up = estimation::parseStartUp(f.text("start_up"));
      if (f.has("k_guard")) c.guard.mode = estimation::parseKGuardMode(f.text("k_guard"));
    } catch (const std::invalid_argument& err) {
      throw ConfigError(std::string("estimator: ") + err.what());
    }
    c.guard.k_max = f.number("k_max", c.guard.k_max);
    c.outliers.max_angle = f.number("outlier_angle", c.outliers.max_angle);
    c.outliers.window = f.integer("outlier_window", c.outliers.window);
    c.health.max_point_jump = f.number("max_point_jump", c.health.max_point_jump);
    const std::string tangent = f.text("tangent", "central_difference");
    if (tangent == "fourier") {
      c.resampling.tangent_source = estimation::TangentSource::FourierSmoothed;
    } else if (tangent != "central_difference") {
      throw ConfigError("estimator.tangent: '" + tangent + "' is not supported (use central_difference or fourier)");
    }
    c.resampling.fourier_harmonics = f.integer("fourier_harmonics", c.resampling.fourier_harmonics);
    if (f.has("smooth_points")) {
      try {
        c.resampling.smooth_points = f.node("smooth_points").as<bool>();
      } catch (const YAML::Exception&) {
        throw ConfigError("estimator.smooth_points: expected true or false");
      }
    }
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& err) {
    throw ConfigError(std::string("estimator: ") + err.what());
  }
  return c;
}

void registerNormalSources() {
  for (const char* method : {"straight_line", "curved_line", "quadric", "kalman"})
    sim::registerNormalSource(method, [method](const sim::Scenario& s) -> std::unique_ptr<sim::NormalProvider> {
      return std::make_unique<ModelFreeProvider>(configFromYaml(method, s.estimator, s.contour_points), s.sections);
    });
}

}  // namespace sonoservo::estimation_sim
