#include "sonoservo/results/plots.hpp"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace sonoservo::results {
namespace {

struct Series {
  std::string label;
  std::vector<double> x, y;
  int style = 1;  ///< PLplot line style (1 solid, 2+ dashed)
};

// Colour map 0 entries 1..8: distinguishable on white.
constexpr int kPalette[][3] = {{0, 0, 0},       {214, 39, 40}, {31, 119, 180}, {44, 160, 44},  {255, 127, 14},
                               {148, 103, 189}, {140, 86, 75}, {23, 190, 207}, {127, 127, 127}};

void setUp(plstream& pls, const std::filesystem::path& file, int rows, int width = 1100, int height = 420) {
  pls.sdev("pngcairo");
  pls.sfnam(file.c_str());
  pls.spage(0, 0, width, height * rows, 0, 0);
  pls.scolbg(255, 255, 255);
  for (int i = 0; i < 9; ++i) pls.scol0(i + 1, kPalette[i][0], kPalette[i][1], kPalette[i][2]);
  pls.ssub(1, rows);
  pls.init();
}

void bounds(const std::vector<Series>& series, double& x0, double& x1, double& y0, double& y1) {
  x0 = y0 = std::numeric_limits<double>::infinity();
  x1 = y1 = -x0;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = -1, y1 = 1;
  if (x1 <= x0) x1 = x0 + 1;
  const double pad = std::max(1e-12, 0.05 * (y1 - y0));
  y0 -= pad;
  y1 += pad;
}

void panel(plstream& pls, const std::vector<Series>& series, const char* xlabel, const char* ylabel, const char* title,
           bool equal_axes = false) {
  double x0, x1, y0, y1;
  bounds(series, x0, x1, y0, y1);
  if (equal_axes) {  // a square window around the data, so shapes are not distorted or cut
    const double half = 0.6 * std::max(x1 - x0, y1 - y0), cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    x0 = cx - half, x1 = cx + half, y0 = cy - half, y1 = cy + half;
  }
  pls.col0(1);
  pls.env(x0, x1, y0, y1, equal_axes ? 1 : 0, 2);  // 2: with grid lines
  pls.lab(xlabel, ylabel, title);
  std::vector<PLINT> opts, colours, styles;
  std::vector<PLFLT> widths;
  std::vector<const char*> texts;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const int colour = 2 + static_cast<int>(i % 8);
    pls.col0(colour);
    pls.lsty(series[i].style);
    std::vector<PLFLT> xs, ys;
    for (std::size_t k = 0; k < series[i].x.size(); ++k)
      if (std::isfinite(series[i].y[k])) xs.push_back(series[i].x[k]), ys.push_back(series[i].y[k]);
    if (!xs.empty()) pls.line(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    opts.push_back(PL_LEGEND_LINE);
    colours.push_back(colour);
    styles.push_back(series[i].style);
    widths.push_back(1.5);
    texts.push_back(series[i].label.c_str());
  }
  pls.lsty(1);
  PLFLT w, h;
  std::vector<PLINT> zeros(series.size(), 0), text_colours(series.size(), 1);
  std::vector<PLFLT> zerof(series.size(), 0.0);
  pls.legend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_RIGHT | PL_POSITION_TOP, 0.01, 0.01,
             0.06, 0, 1, 1, 0, 0, static_cast<PLINT>(series.size()), opts.data(), 1.0, 0.8, 2.0, 0.0,
             text_colours.data(), texts.data(), nullptr, nullptr, nullptr, nullptr, colours.data(), styles.data(),
             widths.data(), nullptr, nullptr, nullptr, nullptr);
}

std::vector<double> column(const RunResult& r, auto get) {
  std::vector<double> out;
  for (const auto& row : r.trace) out.push_back(get(row));
  return out;
}

bool isLength(const std::string& label) {
  const std::string name = label.substr(0, label.find('['));
  return name == "xg" || name == "yg" || name == "sqrt_a" || name == "l1";
}

// Lengths in mm, like the thesis's cm plots, so they are visible next to angles and ratios.
std::vector<Series> featureErrors(const RunResult& r, const std::vector<double>& t) {
  std::vector<Series> out;
  for (std::size_t i = 0; i < r.labels.size(); ++i) {
    const double scale = isLength(r.labels[i]) ? 1e3 : 1.0;
    out.push_back({r.labels[i] + (scale > 1 ? " (mm)" : ""), t, column(r, [&](const TraceRow& row) {
                     return row.error.size() > static_cast<long>(i) ? scale * row.error[i] : std::nan("");
                   })});
  }
  return out;
}

std::vector<Series> components(const RunResult& r, const std::vector<double>& t, auto get, int first,
                               const char* const* names) {
  std::vector<Series> out;
  for (int i = 0; i < 3; ++i)
    out.push_back({names[i], t, column(r, [&](const TraceRow& row) { return get(row)[first + i]; })});
  return out;
}

Series contourSeries(const Contour& c, const std::string& label, int style) {
  Series s{label, {}, {}, style};
  for (std::size_t k = 0; k <= c.points.size() && !c.points.empty(); ++k) {
    const auto& p = c.points[k % c.points.size()];
    s.x.push_back(p.x() * 1e3);
    s.y.push_back(p.y() * 1e3);
  }
  return s;
}

}  // namespace

std::vector<std::filesystem::path> writePlots(const RunResult& r, const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  const std::vector<double> t = column(r, [](const TraceRow& row) { return row.time; });
  {
    const auto file = dir / "feature_errors.png";
    plstream pls;
    setUp(pls, file, 1);
    panel(pls, featureErrors(r, t), "time (s)", "s - s* (mm, rad, -)", "Feature errors");
    files.push_back(file);
  }
  {
    const auto file = dir / "velocities.png";
    plstream pls;
    setUp(pls, file, 2);
    static const char* lin[] = {"vx", "vy", "vz"};
    static const char* ang[] = {"wx", "wy", "wz"};
    auto vel = [](const TraceRow& row) { return row.velocity; };
    auto vel_mm = [](const TraceRow& row) { return Twist(row.velocity * 1e3); };
    panel(pls, components(r, t, vel_mm, 0, lin), "time (s)", "mm/s", "Probe translational velocity (probe frame)");
    panel(pls, components(r, t, vel, 3, ang), "time (s)", "rad/s", "Probe rotational velocity (probe frame)");
    files.push_back(file);
  }
  {
    const auto file = dir / "trajectory.png";
    plstream pls;
    setUp(pls, file, 2);
    static const char* pos[] = {"x", "y", "z"};
    static const char* rot[] = {"tux", "tuy", "tuz"};
    auto pose = [](const TraceRow& row) { return row.pose; };
    auto position_mm = [](const TraceRow& row) { return Vector6d(row.pose * 1e3); };
    panel(pls, components(r, t, position_mm, 0, pos), "time (s)", "mm", "Probe position (world frame)");
    panel(pls, components(r, t, pose, 3, rot), "time (s)", "rad", "Probe orientation, theta u (world frame)");
    files.push_back(file);
  }
  if (!r.targets.empty()) {
    const auto file = dir / "contours.png";
    plstream pls;
    setUp(pls, file, static_cast<int>(r.targets.size()), 760, 640);
    for (std::size_t i = 0; i < r.targets.size(); ++i) {
      std::vector<Series> s;
      const auto& start = i == 0 ? r.initial_sections : r.targets[i - 1].reached_sections;
      for (const auto& c : start) s.push_back(contourSeries(c, "initial", 1));
      for (const auto& c : r.targets[i].desired_sections) s.push_back(contourSeries(c, "desired", 1));
      for (const auto& c : r.targets[i].reached_sections) s.push_back(contourSeries(c, "reached", 2));
      const std::string title = "Target " + std::to_string(i + 1) + ": initial, desired and reached sections";
      panel(pls, s, "x (mm, probe frame)", "y (mm)", title.c_str(), true);
    }
    files.push_back(file);
  }
  const bool model_free = std::any_of(r.trace.begin(), r.trace.end(),
                                      [](const TraceRow& row) { return std::isfinite(row.normal_error_mean_deg); });
  if (model_free) {
    const auto file = dir / "normal_errors.png";
    plstream pls;
    setUp(pls, file, 1);
    std::vector<Series> s = {{"mean", t, column(r, [](const TraceRow& row) { return row.normal_error_mean_deg; })},
                             {"max", t, column(r, [](const TraceRow& row) { return row.normal_error_max_deg; })}};
    panel(pls, s, "time (s)", "deg", "Angle between estimated and true normals");
    files.push_back(file);
  }
  if (r.hasWrench()) {
    const auto file = dir / "force.png";
    plstream pls;
    setUp(pls, file, 2);
    static const char* force[] = {"fx", "fy", "fz"};
    static const char* torque[] = {"tx", "ty", "tz"};
    auto wrench = [](const TraceRow& row) { return row.wrench.value_or(Vector6d::Constant(std::nan(""))); };
    std::vector<Series> forces = components(r, t, wrench, 0, force);
    if (r.force) {  // the controlled force against its reference
      const int axis = r.force->axis;
      forces.push_back({"pressing (-f" + std::string(1, char('x' + axis)) + ")", t,
                        column(r, [&](const TraceRow& row) { return -wrench(row)[axis]; })});
      forces.push_back({"desired", t, column(r, [&](const TraceRow&) { return r.force->desired; })});
    }
    panel(pls, forces, "time (s)", "N", "Contact force on the probe (sensor, probe frame)");
    panel(pls, components(r, t, wrench, 3, torque), "time (s)", "N m", "Contact torque about the probe origin");
    files.push_back(file);
  }
  if (r.hasObjectMotion()) {  // moving objects: what moved, how the probe followed, the error
    const auto file = dir / "motion.png";
    plstream pls;
    setUp(pls, file, 3);
    static const char* object[] = {"object x", "object y", "object z"};
    static const char* probe[] = {"probe x", "probe y", "probe z"};
    static const char* turn[] = {"object tux", "object tuy", "object tuz"};
    auto object_mm = [](const TraceRow& row) {
      return Vector6d(row.object.value_or(Vector6d::Constant(std::nan(""))) * 1e3);
    };
    auto position_mm = [](const TraceRow& row) { return Vector6d(row.pose * 1e3); };
    std::vector<Series> both = components(r, t, object_mm, 0, object);
    for (Series& s : components(r, t, position_mm, 0, probe)) {
      s.style = 2;
      both.push_back(std::move(s));
    }
    panel(pls, both, "time (s)", "mm", "Object displacement (solid) and probe position (dashed), world frame");
    panel(pls, components(r, t, object_mm, 3, turn), "time (s)", "mrad", "Object rotation, theta u");
    std::vector<Series> error = {{"log10 |s - s*|", t, column(r, [](const TraceRow& row) {
                                    return row.error.size() > 0 ? std::log10(row.error.norm()) : std::nan("");
                                  })}};
    panel(pls, error, "time (s)", "log10 |s - s*| (m, rad, -)", "Tracking error");
    files.push_back(file);
  }
  return files;
}

}  // namespace sonoservo::results
