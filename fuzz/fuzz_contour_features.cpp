// Any polygon -> validation, orientation, moments, the eight features and their interaction rows
// (core). Input: a flag byte (bit 0: with normals), then little-endian doubles, 2 (or 5) per vertex.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "sonoservo/core/features.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool with_normals = (data[0] & 1) != 0;
  const std::size_t per_vertex = with_normals ? 5 : 2;
  const std::size_t vertices = (size - 1) / (8 * per_vertex);
  sonoservo::Contour contour;
  const std::uint8_t* p = data + 1;
  auto next = [&p] {
    double v;
    std::memcpy(&v, p, 8);
    p += 8;
    return v;
  };
  for (std::size_t n = 0; n < vertices; ++n) {
    const double x = next(), y = next();
    contour.points.emplace_back(x, y);
    if (with_normals) {
      const double fx = next(), fy = next(), fz = next();
      contour.normals.emplace_back(fx, fy, fz);
    }
  }
  try {
    const sonoservo::SectionFeatures f = sonoservo::computeSectionFeatures(contour);
    // Never silent garbage: a feature the result calls usable is finite, and so is its row.
    for (int k = 0; k < sonoservo::kFeatureCount; ++k) {
      if (!f.undefined_reason[k] && !std::isfinite(f.value[k])) std::abort();
      if (f.has_interaction && !f.undefined_reason[k] && !f.interaction[k].allFinite()) std::abort();
    }
  } catch (const sonoservo::InvalidContour&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
