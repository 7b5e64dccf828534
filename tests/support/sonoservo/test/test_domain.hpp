#pragma once
// The DDS domain of every test: SONOSERVO_TEST_DOMAIN_BASE (default 150) + an offset, so that
// parallel ctest runs never see each other and a second checkout can move all of them at once.
// Each area keeps to its offsets (the domains of the default base):
//   tests/dds        0-39   (150-189)     tests/perception  40-49  (190-199)
//   tests/graph     50-74   (200-224)     tests/install     75     (225, test_install.sh)
//   tests/netns     76-79   (226-229)     tests/recording   80-82  (230-232)
// Domain ids above 232 do not fit Fast DDS's port formula (7400 + 250 * domain + ...).
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace sonoservo::test {

inline constexpr int kDefaultTestDomainBase = 150;
inline constexpr int kMaxTestDomainOffset = 82;

/// Throws std::invalid_argument for an offset out of 0..82 or a base that is not an integer with
/// base + 82 <= 232.
inline int testDomain(int offset) {
  if (offset < 0 || offset > kMaxTestDomainOffset)
    throw std::invalid_argument("test domain offset " + std::to_string(offset) + " is not in 0.." +
                                std::to_string(kMaxTestDomainOffset));
  int base = kDefaultTestDomainBase;
  if (const char* text = std::getenv("SONOSERVO_TEST_DOMAIN_BASE")) {
    char* end = nullptr;
    const long value = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || value < 0 || value + kMaxTestDomainOffset > 232)
      throw std::invalid_argument(std::string("SONOSERVO_TEST_DOMAIN_BASE='") + text + "': an integer from 0 to " +
                                  std::to_string(232 - kMaxTestDomainOffset));
    base = static_cast<int>(value);
  }
  return base + offset;
}

}  // namespace sonoservo::test
