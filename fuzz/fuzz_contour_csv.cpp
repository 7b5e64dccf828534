// The contour CSV of `sonoservo features --contour`, then what that command computes from it.
#include <cstdint>
#include <sstream>
#include <string>

#include "contour_csv.hpp"
#include "sonoservo/core/features.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  sonoservo::Contour contour;
  try {
    contour = sonoservo::cli::parseContourCsv(in, "fuzz.csv");
  } catch (const std::invalid_argument&) {
    return 0;
  }
  try {
    volatile double sink = sonoservo::computeSectionFeatures(contour).moments.area();
    (void)sink;
  } catch (const sonoservo::InvalidContour&) {
  }
  return 0;
}
