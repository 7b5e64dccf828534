#pragma once
#include <cstddef>
#include <istream>
#include <string>

#include "sonoservo/core/contour.hpp"

namespace sonoservo::cli {

/// Reads `x,y` or `x,y,fx,fy,fz` per line (metres; normal in the probe frame). Blank lines and
/// lines starting with '#' are skipped, as is a non-numeric header on the first line. Every data
/// line must have the same number of columns. Throws std::invalid_argument with the line number.
/// At most kMaxCsvVertices vertices (a longer file is an error, not a partial contour).
Contour readContourCsv(const std::string& path);
/// The same on a stream; `name` prefixes the messages (path:line:).
Contour parseContourCsv(std::istream& in, const std::string& name);

/// 1e6 vertices: far more than any section (the slicer uses 400) and 56 MB with normals.
inline constexpr std::size_t kMaxCsvVertices = 1'000'000;

}  // namespace sonoservo::cli
