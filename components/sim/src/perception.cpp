#include "sonoservo/sim/perception.hpp"

#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::sim {

SlicerSensor::SlicerSensor(const phantom::Phantom& phantom, int points, double noise_std, unsigned long seed)
    : phantom_(phantom), points_(points), noise_std_(noise_std), rng_(seed) {}

// White Gaussian noise of the thesis's simulations, applied along the local contour normal (the
// component of isotropic point noise that changes the section): independent 2-D jitter of
// sigma ~ 0.3 mm on points 0.4 mm apart would make the polygon self-intersect, which no
// segmentation delivers and the method rejects.
void SlicerSensor::addContourNoise(Contour& c) {
  std::normal_distribution<double> noise(0.0, noise_std_);
  const std::vector<Eigen::Vector2d> clean = c.points;
  const std::size_t n = clean.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d chord = clean[(k + 1) % n] - clean[(k + n - 1) % n];
    const Eigen::Vector2d outward = Eigen::Vector2d(chord.y(), -chord.x()).normalized();  // CCW contour
    c.points[k] = clean[k] + noise(rng_) * outward;
  }
}

std::vector<Contour> SlicerSensor::observe(const Pose& world_T_probe) {
  std::vector<Contour> sections;
  try {
    phantom::SliceOptions options;
    options.points = points_;
    sections = phantom::slice(phantom_, world_T_probe, options);
  } catch (const phantom::NoSection& e) {
    throw SectionLost(e.what());
  }
  for (auto& c : sections) {
    c.normals.clear();  // normals are the NormalProvider's job
    if (noise_std_ > 0) addContourNoise(c);
  }
  return sections;
}

std::vector<Contour> ModelNormals::attach(const std::vector<Contour>& sections, const Pose& world_T_probe) {
  std::vector<Contour> out = sections;
  for (auto& c : out) c.normals = phantom::normalsAt(phantom_, world_T_probe, c.points);
  return out;
}

}  // namespace sonoservo::sim
