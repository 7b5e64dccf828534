#include "sonoservo/imaging/polar_snake.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/imaging/image_checks.hpp"

namespace sonoservo::imaging {

namespace {

std::string percent(double fraction) { return std::to_string(static_cast<int>(std::lround(100.0 * fraction))) + "%"; }

std::string describePoint(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ") m";
  return s.str();
}

double median(std::vector<double> values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

void PolarSnakeOptions::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("polar snake: ") + name + " must be positive");
  };
  if (harmonics < 1 || harmonics > 32) throw std::invalid_argument("polar snake: harmonics must be in 1..32");
  if (rays < 4 * harmonics + 2) throw std::invalid_argument("polar snake: rays must be at least 4 * harmonics + 2");
  if (output_points < 3) throw std::invalid_argument("polar snake: output_points must be at least 3");
  if (passes < 1) throw std::invalid_argument("polar snake: passes must be at least 1");
  positive(search_band, "search_band");
  positive(smoothing_sigma, "smoothing_sigma");
  positive(edge_window, "edge_window");
  positive(min_edge_score, "min_edge_score");
  positive(outlier_threshold, "outlier_threshold");
  positive(seed_search_radius, "seed_search_radius");
  positive(min_radius, "min_radius");
  positive(min_contrast, "min_contrast");
  positive(slope_penalty, "slope_penalty");
  positive(max_area_ratio - 1.0, "max_area_ratio - 1");
  if (!(smoothness >= 0.0) || !(temporal_weight >= 0.0))
    throw std::invalid_argument("polar snake: smoothness and temporal_weight must be non-negative");
  if (!(min_valid_fraction > 0.0 && min_valid_fraction <= 1.0))
    throw std::invalid_argument("polar snake: min_valid_fraction must be in (0, 1]");
  if (!(max_outside_fraction >= 0.0 && max_outside_fraction < 1.0))
    throw std::invalid_argument("polar snake: max_outside_fraction must be in [0, 1)");
}

/// Edge found on each ray of one search pass (radius about the model centre, metres).
struct PolarSnake::RayEdges {
  std::vector<double> theta, radius, score;
  std::vector<bool> valid;
  int valid_count = 0;
  int clipped_count = 0;  ///< rays whose search window ran off the image
  double clippedFraction() const { return theta.empty() ? 0.0 : static_cast<double>(clipped_count) / theta.size(); }
  double validFraction() const { return theta.empty() ? 0.0 : static_cast<double>(valid_count) / theta.size(); }
  double meanValidScore() const {
    double sum = 0.0;
    for (std::size_t i = 0; i < score.size(); ++i) sum += valid[i] ? score[i] : 0.0;
    return valid_count > 0 ? sum / valid_count : 0.0;
  }
};

/// Gaussian-smoothed float copy of the image region the snake looks at, sampled bilinearly by
/// probe-frame point.
class PolarSnake::SmoothedImage {
 public:
  SmoothedImage(const cv::Mat& image, const ImageGeometry& geometry, const cv::Rect& region, double sigma)
      : geometry_(geometry), region_(region & cv::Rect(0, 0, image.cols, image.rows)) {
    if (region_.empty()) return;
    image(region_).convertTo(smoothed_, CV_32F);
    cv::GaussianBlur(smoothed_, smoothed_, cv::Size(0, 0), sigma / geometry.spacing_x, sigma / geometry.spacing_y,
                     cv::BORDER_REPLICATE);
  }

  /// False when the point falls outside the smoothed region (hence outside the image).
  bool sample(const Eigen::Vector2d& probe_point, double& value) const {
    const Eigen::Vector2d px = geometry_.probeToPixel(probe_point);
    const double col = px.x() - region_.x, row = px.y() - region_.y;
    if (!(col >= 0.0 && row >= 0.0 && col <= smoothed_.cols - 1.0 && row <= smoothed_.rows - 1.0)) return false;
    const int c = std::min(static_cast<int>(col), smoothed_.cols - 2),
              r = std::min(static_cast<int>(row), smoothed_.rows - 2);
    const double fc = col - c, fr = row - r;
    const float* top = smoothed_.ptr<float>(r);
    const float* bottom = smoothed_.ptr<float>(r + 1);
    const double upper = top[c] + (top[c + 1] - top[c]) * fc, lower = bottom[c] + (bottom[c + 1] - bottom[c]) * fc;
    value = upper + (lower - upper) * fr;
    return true;
  }

 private:
  ImageGeometry geometry_;
  cv::Rect region_;
  cv::Mat smoothed_;
};

PolarSnake::PolarSnake(const ImageGeometry& geometry, const PolarSnakeOptions& options)
    : geometry_(geometry), options_(options), polarity_(options.polarity) {
  geometry_.validate();
  options_.validate();
}

PolarSnake::RayEdges PolarSnake::searchEdges(const SmoothedImage& image, const FourierContour& model, double band,
                                             int polarity_sign, EdgeChoice choice) const {
  const double step = std::min(geometry_.spacing_x, geometry_.spacing_y);
  const int window = std::max(2, static_cast<int>(std::lround(options_.edge_window / step)));
  const int half_band = std::max(1, static_cast<int>(std::ceil(band / step)));
  const int count = 2 * (half_band + window) + 1;
  struct Candidate {
    double radius, difference;
  };
  std::vector<std::vector<Candidate>> candidates(options_.rays);
  std::vector<double> local_variance;
  std::vector<double> sum(count + 1), sum_sq(count + 1);
  std::vector<bool> clipped(options_.rays, false);  // the search window ran off the image
  for (int i = 0; i < options_.rays; ++i) {
    const double theta = 2.0 * M_PI * i / options_.rays;
    const Eigen::Vector2d u(std::cos(theta), std::sin(theta));
    const double r_prior = model.radius(theta);
    // Profile samples s_m = r_prior + (m - half_band - window) * step; prefix sums give window means.
    int first_valid = count, last_valid = -1;
    sum[0] = sum_sq[0] = 0.0;
    for (int m = 0; m < count; ++m) {
      const double s = r_prior + (m - half_band - window) * step;
      double v = 0.0;
      const bool ok = s > 0.0 && image.sample(model.centre() + s * u, v);
      if (!ok && s > 0.0) clipped[i] = true;
      if (ok) {
        first_valid = std::min(first_valid, m);
        last_valid = m;
      } else if (last_valid >= 0) {
        break;  // the ray left the image: nothing further to use
      }
      sum[m + 1] = sum[m] + v;
      sum_sq[m + 1] = sum_sq[m] + v * v;
    }
    for (int m = first_valid + window; m + window - 1 <= last_valid; ++m) {
      const double in_mean = (sum[m] - sum[m - window]) / window, out_mean = (sum[m + window] - sum[m]) / window;
      const double in_var = (sum_sq[m] - sum_sq[m - window]) / window - in_mean * in_mean;
      const double out_var = (sum_sq[m + window] - sum_sq[m]) / window - out_mean * out_mean;
      local_variance.push_back(std::max(0.0, 0.5 * (in_var + out_var)));
      // The boundary between samples m-1 and m.
      candidates[i].push_back({r_prior + (m - half_band - window - 0.5) * step, polarity_sign * (out_mean - in_mean)});
    }
  }
  // Scores in units of the speckle's grey-level spread, pooled over the whole search (a median,
  // so the few windows that straddle the edge do not inflate it).
  const double spread = local_variance.empty() ? 1.0 : std::sqrt(median(local_variance)) + 1e-3;
  std::vector<std::vector<double>> scores(options_.rays);
  for (int i = 0; i < options_.rays; ++i) {
    const double r_prior = model.radius(2.0 * M_PI * i / options_.rays);
    for (const auto& c : candidates[i]) {
      const double offset = (c.radius - r_prior) / band;
      // Tracking: mild preference for the prior radius so that a nearby structure does not capture the ray.
      scores[i].push_back(c.difference / spread - (choice == EdgeChoice::NearPrior ? 0.5 * offset * offset : 0.0));
    }
  }
  // One edge per ray by dynamic programming over the rays (the classic polar-snake search): the sum
  // of edge scores minus a slope penalty between neighbouring rays. Speckle maxima do not line up
  // from ray to ray, the boundary does. The ring is unrolled twice and the middle lap kept, so the
  // closure does not depend on where the unrolling starts.
  std::vector<int> usable;
  for (int i = 0; i < options_.rays; ++i)
    if (!candidates[i].empty()) usable.push_back(i);
  std::vector<int> chosen(options_.rays, -1);
  if (!usable.empty()) {
    const int n = static_cast<int>(usable.size()), laps = 2 * n;
    const double ray_gap = 2.0 * M_PI * std::max(model.coefficients()[0], 10.0 * step) / options_.rays;
    std::vector<std::vector<double>> value(laps);
    std::vector<std::vector<int>> from(laps);
    for (int t = 0; t < laps; ++t) {
      const int i = usable[(t + n / 2) % n];
      value[t].assign(scores[i].size(), 0.0);
      from[t].assign(scores[i].size(), -1);
      for (std::size_t m = 0; m < scores[i].size(); ++m) {
        double best = t == 0 ? 0.0 : -1e300;
        if (t > 0) {
          const int p = usable[(t - 1 + n / 2) % n];
          const int gap = ((i - p) + options_.rays) % options_.rays;
          const double ds = ray_gap * std::max(gap, 1);
          for (std::size_t q = 0; q < candidates[p].size(); ++q) {
            const double slope = (candidates[i][m].radius - candidates[p][q].radius) / ds;
            const double v = value[t - 1][q] - options_.slope_penalty * slope * slope;
            if (v > best) {
              best = v;
              from[t][m] = static_cast<int>(q);
            }
          }
        }
        value[t][m] = best + scores[i][m];
      }
    }
    int m =
        static_cast<int>(std::max_element(value[laps - 1].begin(), value[laps - 1].end()) - value[laps - 1].begin());
    for (int t = laps - 1; t >= 0; --t) {
      if (t >= n / 2 && t < n / 2 + n) chosen[usable[(t + n / 2) % n]] = m;
      m = from[t][m];
      if (m < 0 && t > 0) break;
    }
  }
  RayEdges edges;
  for (int i = 0; i < options_.rays; ++i) {
    const double theta = 2.0 * M_PI * i / options_.rays;
    const int m = chosen[i];
    const double score = m >= 0 ? scores[i][m] : -1e300;
    const double radius = m >= 0 ? candidates[i][m].radius : model.radius(theta);
    const bool valid = score >= options_.min_edge_score && radius > 0.0;
    edges.theta.push_back(theta);
    edges.radius.push_back(radius);
    edges.score.push_back(score);
    edges.valid.push_back(valid);
    edges.valid_count += valid ? 1 : 0;
    edges.clipped_count += clipped[i] ? 1 : 0;
  }
  return edges;
}

std::optional<FourierContour> PolarSnake::fitToEdges(const RayEdges& edges, const FourierContour& model,
                                                     bool use_prior) const {
  const int k = model.harmonics();
  std::vector<double> weight(edges.theta.size(), 0.0);
  for (std::size_t i = 0; i < weight.size(); ++i)
    weight[i] =
        edges.valid[i] ? std::min(edges.score[i], 3.0 * options_.min_edge_score) / options_.min_edge_score : 0.0;
  const Eigen::VectorXd prior = use_prior ? model.coefficients() : Eigen::VectorXd();
  const double prior_weight = use_prior ? options_.temporal_weight : 0.0;
  Eigen::VectorXd x = fitFourierRadius(edges.theta, edges.radius, weight, k, options_.smoothness, prior, prior_weight);
  // Robust refit: drop rays whose edge is far from the curve (speckle maxima, other structures).
  for (int round = 0; round < 2; ++round) {
    std::vector<double> residual;
    for (std::size_t i = 0; i < weight.size(); ++i)
      if (weight[i] > 0.0)
        residual.push_back(std::abs(edges.radius[i] - FourierContour::basis(edges.theta[i], k).dot(x)));
    if (static_cast<int>(residual.size()) < 2 * k + 1) return std::nullopt;
    const double sigma = std::max(1.4826 * median(residual), std::min(geometry_.spacing_x, geometry_.spacing_y));
    int kept = 0;
    for (std::size_t i = 0; i < weight.size(); ++i) {
      if (weight[i] <= 0.0) continue;
      if (std::abs(edges.radius[i] - FourierContour::basis(edges.theta[i], k).dot(x)) >
          options_.outlier_threshold * sigma)
        weight[i] = 0.0;
      else
        ++kept;
    }
    if (kept < 2 * k + 1) return std::nullopt;
    x = fitFourierRadius(edges.theta, edges.radius, weight, k, options_.smoothness, prior, prior_weight);
  }
  if (!x.allFinite()) return std::nullopt;
  return FourierContour(model.centre(), x);
}

double PolarSnake::outsideFraction(const FourierContour& model) const {
  constexpr int kSamples = 64;
  int outside = 0;
  for (const auto& p : model.samplePoints(kSamples)) {
    const Eigen::Vector2d px = geometry_.probeToPixel(p);
    if (px.x() < 0.0 || px.y() < 0.0 || px.x() > geometry_.width_px - 1.0 || px.y() > geometry_.height_px - 1.0)
      ++outside;
  }
  return static_cast<double>(outside) / kSamples;
}

SnakeResult PolarSnake::lost(const std::string& reason, double valid_fraction) const {
  SnakeResult result;
  result.status = TrackStatus::Lost;
  result.reason = reason;
  result.valid_fraction = valid_fraction;
  return result;
}

namespace {

/// Pixel rectangle around a model plus a margin (metres).
cv::Rect regionAround(const FourierContour& model, double margin, const ImageGeometry& geometry) {
  Eigen::Vector2d lo = model.centre(), hi = model.centre();
  for (const auto& p : model.samplePoints(64)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d a = geometry.probeToPixel(lo - Eigen::Vector2d::Constant(margin));
  const Eigen::Vector2d b = geometry.probeToPixel(hi + Eigen::Vector2d::Constant(margin));
  const int x0 = static_cast<int>(std::floor(std::max(a.x(), -1.0))),
            y0 = static_cast<int>(std::floor(std::max(a.y(), -1.0)));
  const int x1 = static_cast<int>(std::ceil(std::min(b.x(), geometry.width_px + 1.0)));
  const int y1 = static_cast<int>(std::ceil(std::min(b.y(), geometry.height_px + 1.0)));
  return {x0, y0, std::max(0, x1 - x0 + 1), std::max(0, y1 - y0 + 1)};
}

int signOf(ObjectPolarity polarity) { return polarity == ObjectPolarity::Bright ? -1 : 1; }

}  // namespace

double PolarSnake::regionContrast(const SmoothedImage& image, const FourierContour& model) const {
  // Grey levels in two bands along the contour, 1.5 to 2.5 edge windows inside and outside: beyond
  // the windows the edge search optimised, so the edge choice does not bias the figure upwards.
  double sum_in = 0, sq_in = 0, sum_out = 0, sq_out = 0;
  int n_in = 0, n_out = 0;
  constexpr int kRays = 96;
  for (int i = 0; i < kRays; ++i) {
    const double theta = 2.0 * M_PI * i / kRays, r = model.radius(theta);
    const Eigen::Vector2d u(std::cos(theta), std::sin(theta));
    for (double f : {1.5, 2.0, 2.5}) {
      double v = 0.0;
      const double d = f * options_.edge_window;
      const double inner = std::max(r - d, 0.5 * r * f / 2.5);  // small sections: stay inside
      if (image.sample(model.centre() + inner * u, v)) sum_in += v, sq_in += v * v, ++n_in;
      if (image.sample(model.centre() + (r + d) * u, v)) sum_out += v, sq_out += v * v, ++n_out;
    }
  }
  if (n_in < 10 || n_out < 10) return 0.0;
  const double m_in = sum_in / n_in, m_out = sum_out / n_out;
  const double var = 0.5 * (sq_in / n_in - m_in * m_in + sq_out / n_out - m_out * m_out);
  return signOf(polarity_) * (m_out - m_in) / std::sqrt(std::max(var, 1e-6));
}

SnakeResult PolarSnake::refine(const cv::Mat& image, FourierContour model, bool first_frame) {
  const double margin = options_.search_band + options_.edge_window + 3.0 * options_.smoothing_sigma;
  const SmoothedImage smoothed(image, geometry_, regionAround(model, margin, geometry_), options_.smoothing_sigma);
  if (polarity_ == ObjectPolarity::Auto) {  // decided once, from the first frame's evidence
    const RayEdges dark = searchEdges(smoothed, model, options_.search_band, 1, EdgeChoice::NearPrior);
    const RayEdges bright = searchEdges(smoothed, model, options_.search_band, -1, EdgeChoice::NearPrior);
    polarity_ = dark.valid_count >= bright.valid_count ? ObjectPolarity::Dark : ObjectPolarity::Bright;
  }
  const double min_band = 2.0 * std::max(geometry_.spacing_x, geometry_.spacing_y);
  double band = options_.search_band;
  RayEdges edges;
  for (int pass = 0; pass < options_.passes; ++pass, band = std::max(min_band, 0.5 * band)) {
    edges = searchEdges(smoothed, model, band, signOf(polarity_), EdgeChoice::NearPrior);
    if (edges.validFraction() < options_.min_valid_fraction)
      return lost("only " + percent(edges.validFraction()) +
                      " of the rays found an edge: contrast collapsed or the section left the image",
                  edges.validFraction());
    const auto fitted = fitToEdges(edges, model, !first_frame);
    if (!fitted) return lost("too few consistent edges to fit the contour", edges.validFraction());
    model = *fitted;
  }
  if (edges.clippedFraction() > options_.max_outside_fraction)
    return lost(percent(edges.clippedFraction()) + " of the rays run off the image: the section leaves the image",
                edges.validFraction());
  if (model.minimumRadius() < options_.min_radius)
    return lost("the section is smaller than min_radius (or the fit folded over)", edges.validFraction());
  model = model.recentred(model.centroid());  // keep the centre on the centroid (METHOD 9.2)
  const double contrast = regionContrast(smoothed, model);
  if (contrast < options_.min_contrast)
    return lost("contrast collapsed: contrast-to-noise ratio across the contour is " + std::to_string(contrast) +
                    " (minimum " + std::to_string(options_.min_contrast) + ")",
                edges.validFraction());
  const double outside = outsideFraction(model);
  if (outside > options_.max_outside_fraction)
    return lost(percent(outside) + " of the contour lies outside the image: the section leaves the image",
                edges.validFraction());
  if (model_ && !first_frame) {
    const double ratio = model.area() / model_->area();
    if (ratio > options_.max_area_ratio || ratio < 1.0 / options_.max_area_ratio)
      return lost("the section area jumped by a factor " + std::to_string(ratio) + " between frames",
                  edges.validFraction());
  }
  model_ = model;
  SnakeResult result;
  result.status = TrackStatus::Tracking;
  result.model = model;
  result.contour.points = model.samplePoints(options_.output_points);
  result.tangents = model.sampleUnitTangents(options_.output_points);
  result.valid_fraction = edges.validFraction();
  result.contrast = contrast;
  result.quality = result.valid_fraction * std::clamp(contrast / (3.0 * options_.min_contrast), 0.0, 1.0);
  return result;
}

SnakeResult PolarSnake::track(const cv::Mat& image) {
  if (!model_) throw std::logic_error("polar snake: track() before initialiseFromSeed() or initialiseFromContour()");
  requireMono8Image(image, geometry_, "polar snake");
  return refine(image, *model_, false);
}

SnakeResult PolarSnake::initialiseFromContour(const cv::Mat& image, const Contour& contour) {
  requireMono8Image(image, geometry_, "polar snake");
  for (const auto& p : contour.points)
    if (!p.allFinite()) throw InvalidContour("polar snake: the initial contour has a non-finite point");
  if (contour.points.size() < 3) throw InvalidContour("polar snake: the initial contour needs at least 3 points");
  model_.reset();
  polarity_ = options_.polarity;
  const SnakeResult result = refine(image, fourierFromPolygon(contour.points, options_.harmonics), true);
  if (!result.tracking()) throw SegmentationError("polar snake: cannot start from the given contour: " + result.reason);
  return result;
}

SnakeResult PolarSnake::initialiseFromSeed(const cv::Mat& image, const Eigen::Vector2d& seed) {
  requireMono8Image(image, geometry_, "polar snake");
  const Eigen::Vector2d px = geometry_.probeToPixel(seed);
  if (!seed.allFinite() || px.x() < 0.0 || px.y() < 0.0 || px.x() > geometry_.width_px - 1.0 ||
      px.y() > geometry_.height_px - 1.0)
    throw SegmentationError("polar snake: the seed " + describePoint(seed) + " is outside the image");
  model_.reset();
  // Coarse search: rays from the seed over (edge_window, seed_search_radius], either polarity.
  const double r_min = options_.edge_window + 2.0 * std::min(geometry_.spacing_x, geometry_.spacing_y);
  const double r_max = std::max(options_.seed_search_radius, 2.0 * r_min);
  const FourierContour probe_circle = FourierContour::circle(seed, 0.5 * (r_min + r_max), 2);
  const double band = 0.5 * (r_max - r_min);
  const SmoothedImage smoothed(
      image, geometry_,
      regionAround(probe_circle, band + options_.edge_window + 3.0 * options_.smoothing_sigma, geometry_),
      options_.smoothing_sigma);
  RayEdges edges;
  if (options_.polarity == ObjectPolarity::Auto) {
    const RayEdges dark = searchEdges(smoothed, probe_circle, band, 1, EdgeChoice::Anywhere);
    const RayEdges bright = searchEdges(smoothed, probe_circle, band, -1, EdgeChoice::Anywhere);
    polarity_ = dark.valid_count >= bright.valid_count ? ObjectPolarity::Dark : ObjectPolarity::Bright;
    edges = polarity_ == ObjectPolarity::Dark ? dark : bright;
  } else {
    polarity_ = options_.polarity;
    edges = searchEdges(smoothed, probe_circle, band, signOf(polarity_), EdgeChoice::Anywhere);
  }
  if (edges.validFraction() < options_.min_valid_fraction)
    throw SegmentationError("polar snake: no closed boundary around the seed " + describePoint(seed) + ": only " +
                            percent(edges.validFraction()) + " of the rays found an edge (seed outside the object?)");
  const auto coarse = fitToEdges(edges, probe_circle, false);
  if (!coarse || coarse->minimumRadius() <= 0.0)
    throw SegmentationError("polar snake: the edges around the seed " + describePoint(seed) +
                            " do not form a closed contour");
  // Lift the low-order fit to the full model, then refine on the same image.
  Eigen::VectorXd full = Eigen::VectorXd::Zero(2 * options_.harmonics + 1);
  const int shared = std::min<int>(static_cast<int>(coarse->coefficients().size()), static_cast<int>(full.size()));
  full.head(shared) = coarse->coefficients().head(shared);
  FourierContour model(seed, full);
  SnakeResult result;
  for (int round = 0; round < 2; ++round) {
    result = refine(image, model, true);
    if (!result.tracking())
      throw SegmentationError("polar snake: cannot lock on the section around the seed " + describePoint(seed) + ": " +
                              result.reason);
    model = result.model;
  }
  const Eigen::Vector2d d = seed - model.centre();
  if (d.norm() >= model.radius(std::atan2(d.y(), d.x())))
    throw SegmentationError("polar snake: the seed " + describePoint(seed) +
                            " is not inside the contour found near it");
  return result;
}

}  // namespace sonoservo::imaging
