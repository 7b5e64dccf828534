#include "sonoservo/imaging/phantom_field.hpp"

#include <stdexcept>

namespace sonoservo::imaging {

PhantomField::PhantomField(std::shared_ptr<const phantom::Phantom> phantom) : phantom_(std::move(phantom)) {
  if (!phantom_ || phantom_->empty()) throw std::invalid_argument("PhantomField: the phantom is null or has no shapes");
}

}  // namespace sonoservo::imaging
