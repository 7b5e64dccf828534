#include "sonoservo/core/image_geometry.hpp"

#include <cmath>
#include <stdexcept>

namespace sonoservo {
inline namespace core {

void ImageGeometry::validate() const {
  if (width_px <= 0) throw std::invalid_argument("image geometry: width_px must be positive");
  if (height_px <= 0) throw std::invalid_argument("image geometry: height_px must be positive");
  if (!(spacing_x > 0.0) || !std::isfinite(spacing_x))
    throw std::invalid_argument("image geometry: spacing_x must be positive");
  if (!(spacing_y > 0.0) || !std::isfinite(spacing_y))
    throw std::invalid_argument("image geometry: spacing_y must be positive");
  if (!origin.allFinite()) throw std::invalid_argument("image geometry: origin must be finite");
}

}  // namespace core
}  // namespace sonoservo
