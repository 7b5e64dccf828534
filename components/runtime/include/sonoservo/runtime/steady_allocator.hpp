#pragma once
// glibc malloc tuned for a process that allocates and frees the same large buffers every frame.
//
// By default glibc serves blocks above a (dynamic) mmap threshold with a fresh mmap and gives the
// top of each thread's arena back to the kernel (madvise) once it exceeds the trim threshold. A
// component thread that builds 640x480 images and OpenCV scratch buffers every frame then pays a
// page fault for every page it touches, every frame: seen as the segmentation of one frame growing
// from 0.7 ms to 9-14 ms of CPU (perf: exc_page_fault under cv::findContours; strace: one 2.6 MB
// madvise per frame), which put 10-12 ms on the graph's image-to-command latency.
// Fixed thresholds keep such buffers in the arenas, where the next frame reuses them.
namespace sonoservo::runtime {

struct SteadyAllocatorSettings {
  int mmapThresholdBytes = 32 * 1024 * 1024;   ///< glibc's largest allowed value (HEAP_MAX_SIZE / 2)
  int trimThresholdBytes = 256 * 1024 * 1024;  ///< free memory an arena keeps before it trims
};

/// Applies the settings to the whole process (mallopt). Idempotent; false if glibc refused one.
/// Called by every Container, the `sonoservo` CLI and bench_imaging; SONOSERVO_DEFAULT_MALLOC=1 in
/// the environment skips it (to measure).
bool useSteadyAllocator(const SteadyAllocatorSettings& settings = {});

}  // namespace sonoservo::runtime
