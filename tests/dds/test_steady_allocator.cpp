// The container's malloc settings (steady_allocator.hpp): a large per-frame buffer must come from
// the arena and stay there after free, instead of a fresh mmap (and page faults) every frame.
// Each case runs in a fresh process (threadsafe death-test style re-executes this binary), since
// mallopt settings are process-wide and glibc's defaults are what the first case checks.
#include <sonoservo/runtime/container.hpp>
#include <sonoservo/runtime/steady_allocator.hpp>

#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <memory>

#include "dds_test_support.hpp"

namespace {

using namespace sonoservo::runtime;

constexpr std::size_t kFrameBuffer = 20u << 20;  // above glibc's default 128 KiB mmap threshold

struct FrameBufferTrace {
  bool mmapped = false;        ///< the buffer was served by its own mmap
  bool keptAfterFree = false;  ///< the arena still holds the buffer's bytes after free (no trim)
};

FrameBufferTrace allocateOneFrameBuffer() {
  const auto before = mallinfo2();
  auto* buffer = static_cast<char*>(std::malloc(kFrameBuffer));
  std::memset(buffer, 1, kFrameBuffer);
  asm volatile("" : : "r"(buffer) : "memory");  // the compiler may not elide the allocation
  const auto during = mallinfo2();
  std::free(buffer);
  const auto after = mallinfo2();
  FrameBufferTrace trace;
  trace.mmapped = during.hblks > before.hblks;
  trace.keptAfterFree = after.arena >= before.arena + kFrameBuffer;
  return trace;
}

void exitWith(bool ok) { std::_Exit(ok ? 0 : 1); }

class SteadyAllocator : public ::testing::Test {
 protected:
  void SetUp() override { GTEST_FLAG_SET(death_test_style, "threadsafe"); }
};

TEST_F(SteadyAllocator, GlibcDefaultsMapEveryLargeBufferAfresh) {
  // The behaviour the settings exist to change; if glibc ever stops doing this, the fix is moot.
  EXPECT_EXIT(exitWith(allocateOneFrameBuffer().mmapped), ::testing::ExitedWithCode(0), "");
}

TEST_F(SteadyAllocator, KeepsLargeBuffersInTheArena) {
  EXPECT_EXIT(
      {
        const bool applied = useSteadyAllocator();
        const auto first = allocateOneFrameBuffer();  // grows the arena once
        const auto second = allocateOneFrameBuffer();
        exitWith(applied && !first.mmapped && !second.mmapped && first.keptAfterFree);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST_F(SteadyAllocator, EveryContainerAppliesIt) {
  EXPECT_EXIT(
      {
        ContainerOptions options;
        options.name = "allocator";
        options.transport.vendor = Vendor::CycloneDds;
        options.transport.domain = sonoservo::test::testDomain(33);
        bool ok = false;
        {
          Container container(options);
          ok = !allocateOneFrameBuffer().mmapped;
        }
        exitWith(ok);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST_F(SteadyAllocator, EnvironmentSwitchKeepsGlibcDefaults) {
  EXPECT_EXIT(
      {
        setenv("SONOSERVO_DEFAULT_MALLOC", "1", 1);
        useSteadyAllocator();
        exitWith(allocateOneFrameBuffer().mmapped);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
