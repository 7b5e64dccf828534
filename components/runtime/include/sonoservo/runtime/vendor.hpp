#pragma once
// The DDS implementation a container runs on, chosen at run time.
#include <string>
#include <string_view>

namespace sonoservo::runtime {

enum class Vendor { FastDds, CycloneDds };

/// "fastdds" or "cyclonedds" (also accepts "fast", "cyclone"); throws std::invalid_argument otherwise.
Vendor parseVendor(std::string_view name);
std::string_view vendorName(Vendor vendor);

}  // namespace sonoservo::runtime
