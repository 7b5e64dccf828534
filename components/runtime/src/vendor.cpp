#include <sonoservo/runtime/vendor.hpp>

#include <stdexcept>

namespace sonoservo::runtime {

Vendor parseVendor(std::string_view name) {
  if (name == "fastdds" || name == "fast") return Vendor::FastDds;
  if (name == "cyclonedds" || name == "cyclone") return Vendor::CycloneDds;
  throw std::invalid_argument("unknown DDS vendor '" + std::string(name) + "' (expected 'fastdds' or 'cyclonedds')");
}

std::string_view vendorName(Vendor vendor) { return vendor == Vendor::FastDds ? "fastdds" : "cyclonedds"; }

}  // namespace sonoservo::runtime
