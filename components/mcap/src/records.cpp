#include <sonoservo/mcap/records.hpp>

namespace sonoservo::mcap {

std::string compressionName(Compression compression) {
  switch (compression) {
    case Compression::Zstd: return "zstd";
    case Compression::Lz4: return "lz4";
    case Compression::None: break;
  }
  return "";
}

Compression compressionByName(const std::string& name) {
  if (name.empty() || name == "none") return Compression::None;
  if (name == "zstd") return Compression::Zstd;
  if (name == "lz4") return Compression::Lz4;
  throw std::invalid_argument("unknown MCAP compression '" + name + "' (zstd, lz4 or none)");
}

FormatError::FormatError(std::uint64_t offset, const std::string& what)
    : std::runtime_error("MCAP damaged at byte " + std::to_string(offset) + ": " + what), offset_(offset) {}

}  // namespace sonoservo::mcap
