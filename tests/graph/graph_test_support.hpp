#pragma once
// Domains of the graph tests: offsets 50-74 of sonoservo/test/test_domain.hpp (200-224 by default).
#include <sonoservo/test/test_domain.hpp>

namespace sonoservo::graph_test {

inline int graphDomain(int index) { return test::testDomain(50 + index); }

}  // namespace sonoservo::graph_test
