#include "sonoservo/sim/perception.hpp"

#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::sim {

SlicerSensor::SlicerSensor(const phantom::Phantom& phantom, int points, const config::NoiseSettings& noise,
                           const std::optional<config::ContactSettings>& contact, ObjectMotion motion)
    : phantom_(phantom),
      points_(points),
      noise_std_(noise.contour_std),
      noise_model_(noise.model),
      rng_(noise.seed),
      motion_(std::move(motion)) {
  if (contact) contact_.emplace(*contact);
}

void SlicerSensor::checkCoupling(const std::vector<Contour>& sections, const Pose& world_T_probe) const {
  const hardware::simulated::ContactState state = contact_->at(world_T_probe, Twist::Zero());
  if (!state.inContact()) throw SectionLost("no acoustic coupling: the transducer face does not touch the skin");
  for (const auto& c : sections)
    for (const auto& p : c.points)
      if (!contact_->imaged(state, world_T_probe, p))
        throw SectionLost(
            "no acoustic coupling under the whole section: part of it is outside the tissue under "
            "the touching face");
}

void SlicerSensor::addContourNoise(Contour& c) {
  if (noise_model_ == config::NoiseModel::Xy)
    addXyNoise(c);
  else
    addRadialNoise(c);
}

// The thesis's model (SCENARIOS 0): x and y of every point perturbed independently. Nothing is
// redrawn, so at sigma ~ 0.3 mm on points 0.2-0.4 mm apart most frames self-intersect, and the
// contour validation (the method's precondition) refuses them: that is what this model shows.
void SlicerSensor::addXyNoise(Contour& c) {
  std::normal_distribution<double> noise(0.0, noise_std_);
  for (auto& p : c.points) p += Eigen::Vector2d(noise(rng_), noise(rng_));
}

// The project's default: the same white Gaussian noise on the polar radius about the centroid
// (the contour is a polar curve r(theta), METHOD 9.2): independent 2-D jitter of sigma ~ 0.3 mm
// on points 0.2-0.4 mm apart makes the polygon self-intersect, which no segmentation delivers and
// the method rejects, whereas a perturbed r(theta) stays simple. A section that is not
// star-shaped falls back to noise along the local normal; a draw that still self-intersects is
// redrawn.
void SlicerSensor::addRadialNoise(Contour& c) {
  std::normal_distribution<double> noise(0.0, noise_std_);
  const std::vector<Eigen::Vector2d> clean = c.points;
  const std::size_t n = clean.size();
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : clean) centre += p / static_cast<double>(n);
  for (int attempt = 0; attempt < 10; ++attempt) {
    for (std::size_t k = 0; k < n; ++k) {
      if (k > 0 && clean[k] == clean[k - 1]) {  // a corner's second copy moves with the first
        c.points[k] = c.points[k - 1];
        continue;
      }
      Eigen::Vector2d direction = clean[k] - centre;
      if (attempt >= 5) {  // local normal instead of the polar ray
        const Eigen::Vector2d chord = clean[(k + 1) % n] - clean[(k + n - 1) % n];
        direction = Eigen::Vector2d(chord.y(), -chord.x());
      }
      c.points[k] = clean[k] + noise(rng_) * direction.normalized();
    }
    if (!isSelfIntersecting(c.points)) return;
  }
}

std::vector<Contour> SlicerSensor::observe(const Pose& world_T_probe) {
  std::vector<Contour> sections;
  try {
    phantom::SliceOptions options;
    options.points = points_;
    sections = phantom::slice(phantom_, motion_.objectView(world_T_probe, time_), options);  // the object as it is
  } catch (const phantom::NoSection& e) {
    throw SectionLost(e.what());
  }
  if (contact_) checkCoupling(sections, world_T_probe);  // the skin does not move
  // Noise-free sections keep the slicer's exact normals (each corner carries one per side); noisy
  // points are off the surface, so their normals are the NormalProvider's job.
  for (auto& c : sections)
    if (noise_std_ > 0) {
      c.normals.clear();
      addContourNoise(c);
    }
  return sections;
}

std::vector<Contour> ModelNormals::attach(const std::vector<Contour>& sections, const Pose& world_T_probe) {
  std::vector<Contour> out = sections;
  for (auto& c : out)
    if (c.normals.size() != c.points.size()) c.normals = phantom::normalsAt(phantom_, world_T_probe, c.points);
  return out;
}

}  // namespace sonoservo::sim
