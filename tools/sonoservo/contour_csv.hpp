#pragma once
#include <string>

#include "sonoservo/core/contour.hpp"

namespace sonoservo::cli {

/// Reads `x,y` or `x,y,fx,fy,fz` per line (metres; normal in the probe frame). Blank lines and
/// lines starting with '#' are skipped, as is a non-numeric header on the first line. Every data
/// line must have the same number of columns. Throws std::invalid_argument with the line number.
Contour readContourCsv(const std::string& path);

}  // namespace sonoservo::cli
