// MetaImage (.mha) header + inline or detached data, raw or zlib, as read from a file.
#include <cstdint>
#include <string>

#include "fuzz_volume_checks.hpp"
#include "sonoservo/imaging/volume_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file(reinterpret_cast<const char*>(data), size);
  try {
    // A folder that does not exist: a detached ElementDataFile is looked up and not found.
    const auto volume = sonoservo::imaging::parseMetaImage(file, "/nonexistent-fuzz-dir/input.mha");
    sonoservo::fuzz::touchVolume(volume);
  } catch (const sonoservo::imaging::VolumeFormatError&) {
    // the clear error every bad file must get
  }
  return 0;
}
