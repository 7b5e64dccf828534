#include <string>

#include "sonoservo/estimation_sim/register.hpp"
#include "sonoservo/pipeline/section_normals.hpp"
#include "sonoservo/sim/servo_simulation.hpp"
#include "sonoservo/config/config_error.hpp"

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

void registerNormalSources() {
  using config::NormalSource;
  for (NormalSource source :
       {NormalSource::StraightLine, NormalSource::CurvedLine, NormalSource::Quadric, NormalSource::Kalman})
    sim::registerNormalSource(source, [](const config::Scenario& s) -> std::unique_ptr<sim::NormalProvider> {
      return std::make_unique<ModelFreeProvider>(s.servo.estimator.value(), s.servo.sections);
    });
}

}  // namespace sonoservo::estimation_sim
