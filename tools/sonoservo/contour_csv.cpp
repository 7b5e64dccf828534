#include "contour_csv.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace sonoservo::cli {
namespace {

bool parseRow(const std::string& line, std::vector<double>& values) {
  values.clear();
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    const auto first = cell.find_first_not_of(" \t\r");
    if (first == std::string::npos) return false;
    try {
      std::size_t used = 0;
      values.push_back(std::stod(cell.substr(first), &used));
      if (cell.find_first_not_of(" \t\r", first + used) != std::string::npos) return false;
    } catch (const std::exception&) {
      return false;
    }
  }
  return true;
}

}  // namespace

Contour readContourCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read contour file '" + path + "'");
  return parseContourCsv(in, path);
}

Contour parseContourCsv(std::istream& in, const std::string& path) {
  Contour c;
  std::string line;
  std::vector<double> v;
  std::size_t columns = 0;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (!parseRow(line, v)) {
      if (columns == 0 && c.points.empty() && number == 1) continue;  // header line
      throw std::invalid_argument(where + "not a row of numbers: '" + line + "'");
    }
    if (v.size() != 2 && v.size() != 5)
      throw std::invalid_argument(where + "expected 2 (x,y) or 5 (x,y,fx,fy,fz) columns");
    if (columns != 0 && v.size() != columns)
      throw std::invalid_argument(where + "column count differs from earlier lines");
    for (double x : v)
      if (!std::isfinite(x)) throw std::invalid_argument(where + "value is not finite");
    if (c.points.size() == kMaxCsvVertices)
      throw std::invalid_argument(where + "more than " + std::to_string(kMaxCsvVertices) + " vertices");
    columns = v.size();
    c.points.emplace_back(v[0], v[1]);
    if (columns == 5) c.normals.emplace_back(v[2], v[3], v[4]);
  }
  return c;
}

}  // namespace sonoservo::cli
