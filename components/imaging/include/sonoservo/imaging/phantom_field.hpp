#pragma once
// A phantom (union of analytic shapes, METHOD 7) as an imaging object field. Available when the
// build has sonoservo_phantom (SONOSERVO_IMAGING_HAS_PHANTOM).
#include <memory>

#include "sonoservo/imaging/object_field.hpp"
#include "sonoservo/phantom/phantom.hpp"

namespace sonoservo::imaging {

class PhantomField : public ObjectField {
 public:
  /// Throws std::invalid_argument for a null or empty phantom.
  explicit PhantomField(std::shared_ptr<const phantom::Phantom> phantom);
  double value(const Eigen::Vector3d& world_point) const override { return phantom_->value(world_point); }
  const phantom::Phantom& phantom() const { return *phantom_; }

 private:
  std::shared_ptr<const phantom::Phantom> phantom_;
};

}  // namespace sonoservo::imaging
