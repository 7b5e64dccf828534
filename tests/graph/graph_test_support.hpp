#pragma once
// Domains of the graph tests: 200-215 by default; SONOSERVO_TEST_DOMAIN_BASE (the tests/dds base,
// 150 by default) moves them by the same amount.
#include <cstdlib>

namespace sonoservo::graph_test {

inline int graphDomain(int index) {
  const char* base = std::getenv("SONOSERVO_TEST_DOMAIN_BASE");
  return (base ? std::atoi(base) + 50 : 200) + index;
}

}  // namespace sonoservo::graph_test
