// A phantom (components/phantom) imaged through PhantomField by the binary probe gives its exact
// section: the sphere's circle of radius sqrt(R^2 - d^2) (METHOD 7.1 special case).
#include <gtest/gtest.h>

#ifdef SONOSERVO_IMAGING_HAS_PHANTOM
#include "ellipsoid_truth.hpp"
#include "sonoservo/hardware/simulated/binary_imager.hpp"
#include "sonoservo/imaging/binary_segmentation.hpp"
#include "sonoservo/imaging/phantom_field.hpp"

namespace sonoservo::imaging {
namespace {

TEST(PhantomField, BinaryImagerSeesTheSphereSection) {
  auto phantom = std::make_shared<phantom::Phantom>();
  const Eigen::Vector3d centre(0.002, 0.022, 0.003);
  phantom->add(phantom::makeSphere(0.009, Pose{Eigen::Matrix3d::Identity(), centre}));
  const ImageGeometry g;
  hardware::simulated::BinaryImager probe(std::make_shared<PhantomField>(phantom), g);
  const auto sections = segmentBinaryImage(probe.image(Pose::identity(), 0), g);
  ASSERT_EQ(sections.size(), 1U);
  const testing::Ellipsoid sphere{Eigen::Vector3d::Constant(0.009), Pose{Eigen::Matrix3d::Identity(), centre}};
  const auto err = testing::compare(sections[0].contour.points, testing::sectionOf(sphere, Pose::identity()));
  EXPECT_LT(err.max, 0.8 * g.spacing_x);
  EXPECT_THROW(PhantomField(std::make_shared<phantom::Phantom>()), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::imaging
#endif
