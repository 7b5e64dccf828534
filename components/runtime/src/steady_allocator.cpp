#include <sonoservo/runtime/steady_allocator.hpp>

#include <malloc.h>

#include <cstdlib>
#include <cstring>

namespace sonoservo::runtime {

bool useSteadyAllocator(const SteadyAllocatorSettings& settings) {
  if (const char* skip = std::getenv("SONOSERVO_DEFAULT_MALLOC"); skip && std::strcmp(skip, "1") == 0) return true;
  // Setting either threshold also turns glibc's dynamic adjustment off, so both are set.
  const bool mmapSet = mallopt(M_MMAP_THRESHOLD, settings.mmapThresholdBytes) == 1;
  const bool trimSet = mallopt(M_TRIM_THRESHOLD, settings.trimThresholdBytes) == 1;
  return mmapSet && trimSet;
}

}  // namespace sonoservo::runtime
