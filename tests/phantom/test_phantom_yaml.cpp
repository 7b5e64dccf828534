// The YAML phantom format: what it builds, and that each kind of error names its key.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "sonoservo/phantom/phantom.hpp"
#include "sonoservo/phantom/primitives.hpp"

namespace sonoservo::phantom {
namespace {

Phantom parse(const std::string& text) { return phantomFromYaml(YAML::Load(text)); }

/// The error message for a YAML text that must be rejected.
std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const InvalidPhantom& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(PhantomYaml, BuildsEveryShapeWithItsPose) {
  const Phantom phantom = parse(R"(
shapes:
  - {type: sphere, radius: 0.02, pose: [0.01, 0, 0, 0, 0, 0]}
  - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0.02, 0, 0, 0, 1.5707963267948966]}
  - {type: cylinder, radius: 0.01, half_length: 0.03}
combine: union
)");
  ASSERT_EQ(phantom.shapes().size(), 3u);
  EXPECT_EQ(phantom.shapes()[0]->kind(), "sphere");
  EXPECT_EQ(static_cast<const Sphere&>(*phantom.shapes()[0]).radius(), 0.02);
  EXPECT_EQ(phantom.shapes()[0]->pose().translation, Eigen::Vector3d(0.01, 0, 0));
  const auto& ellipsoid = static_cast<const Ellipsoid&>(*phantom.shapes()[1]);
  EXPECT_EQ(ellipsoid.semiAxes(), Eigen::Vector3d(0.01, 0.025, 0.04));
  // A quarter turn about Z maps the shape's X axis onto the world Y axis.
  EXPECT_LT((ellipsoid.pose().rotation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  const auto& cylinder = static_cast<const Cylinder&>(*phantom.shapes()[2]);
  EXPECT_EQ(cylinder.halfLength(), 0.03);
  EXPECT_TRUE(cylinder.pose().rotation.isIdentity());
  // The shapes act as the union: a point only inside the cylinder is inside the phantom.
  EXPECT_TRUE(phantom.contains({0.0, 0.0, -0.029}));
}

TEST(PhantomYaml, LoadsFilesAndScenarioEmbeddedPhantoms) {
  const std::string path = ::testing::TempDir() + "/phantom_yaml_test.yaml";
  std::ofstream(path) << "phantom:\n  shapes:\n    - {type: sphere, radius: 0.01}\n";
  EXPECT_EQ(loadPhantomFile(path).shapes().size(), 1u);
  std::remove(path.c_str());
  EXPECT_THROW(loadPhantomFile(path), InvalidPhantom);
}

TEST(PhantomYaml, ErrorsNameTheOffendingKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"shapes:\n  - {type: sphere, radius: 0.01}\n  - {type: ellipsoid, semi_axes: [0.01, 0.02]}",
       "shapes[1].semi_axes: expected 3 numbers"},
      {"shapes:\n  - {type: sphere}", "shapes[0].radius: missing"},
      {"shapes:\n  - {type: sphere, radius: -0.01}", "shapes[0].radius: expected a positive size"},
      {"shapes:\n  - {type: sphere, radius: 0}", "shapes[0].radius: expected a positive size"},
      {"shapes:\n  - {type: sphere, radius: .nan}", "shapes[0].radius: expected a finite number"},
      {"shapes:\n  - {type: sphere, radius: abc}", "shapes[0].radius: expected a number"},
      {"shapes:\n  - {type: sphere, radius: 0.01, colour: red}", "shapes[0].colour: unknown key"},
      {"shapes:\n  - {type: cone, radius: 0.01}", "shapes[0].type: unknown shape type 'cone'"},
      {"shapes:\n  - {radius: 0.01}", "shapes[0].type: missing"},
      {"shapes:\n  - {type: cylinder, radius: 0.01}", "shapes[0].half_length: missing"},
      {"shapes:\n  - {type: cylinder, radius: 0.01, half_length: 0.02, pose: [0, 0, 0]}",
       "shapes[0].pose: expected 6 numbers"},
      {"shapes:\n  - {type: sphere, radius: 0.01, pose: [0, 0, .inf, 0, 0, 0]}",
       "shapes[0].pose[2]: expected a finite"},
      {"shapes:\n  - {type: ellipsoid, semi_axes: [0.01, 0, 0.02]}", "shapes[0].semi_axes[1]: expected a positive"},
      {"shapes:\n  - {type: sphere, radius: 0.01}\ncombine: intersection", "combine: only 'union'"},
      {"shapes: []", "shapes: expected a non-empty list"},
      {"combine: union", "shapes: missing"},
      {"shapes:\n  - {type: sphere, radius: 0.01}\nscale: 2", "scale: unknown key"},
      {"shapes:\n  - 3", "shapes[0]: expected a map"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_NE(errorOf(text).find(expected), std::string::npos) << "YAML:\n" << text << "\nerror: " << errorOf(text);
  }
}

}  // namespace
}  // namespace sonoservo::phantom
