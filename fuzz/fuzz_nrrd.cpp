// NRRD (.nrrd) header + attached or detached data, raw or gzip, as read from a file.
#include <cstdint>
#include <string>

#include "fuzz_volume_checks.hpp"
#include "sonoservo/imaging/volume_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file(reinterpret_cast<const char*>(data), size);
  try {
    const auto volume = sonoservo::imaging::parseNrrd(file, "/nonexistent-fuzz-dir/input.nrrd");
    sonoservo::fuzz::touchVolume(volume);
  } catch (const sonoservo::imaging::VolumeFormatError&) {
  }
  return 0;
}
