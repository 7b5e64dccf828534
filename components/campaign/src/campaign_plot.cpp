#include "campaign_plot.hpp"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace sonoservo::campaign {

namespace {

constexpr int kBins = 6;

struct Binned {
  std::vector<PLFLT> x, rate, low, high;
};

/// Bins the runs by `offset` (equal widths from 0 to the largest) and summarizes each bin.
Binned bin(const std::vector<RunOutcome>& runs, const std::function<double(const RunOutcome&)>& offset, double scale) {
  double top = 0;
  for (const auto& r : runs) top = std::max(top, offset(r));
  if (top <= 0) top = 1;
  std::vector<std::vector<RunOutcome>> bins(kBins);
  for (const auto& r : runs) bins[std::min(kBins - 1, static_cast<int>(offset(r) / top * kBins))].push_back(r);
  Binned b;
  for (int k = 0; k < kBins; ++k) {
    if (bins[k].empty()) continue;
    const CampaignSummary s = summarize(bins[k]);
    b.x.push_back((k + 0.5) * top / kBins * scale);
    b.rate.push_back(100 * s.rate);
    b.low.push_back(100 * s.low);
    b.high.push_back(100 * s.high);
  }
  return b;
}

void panel(plstream& pls, const Binned& b, double xmax, const char* xlabel, const char* title) {
  pls.col0(1);
  pls.env(0, std::max(xmax, 1e-9), 0, 105, 0, 0);
  pls.lab(xlabel, "successful runs (%)", title);
  if (b.x.empty()) return;
  pls.col0(3);
  pls.width(2);
  pls.line(static_cast<PLINT>(b.x.size()), b.x.data(), b.rate.data());
  pls.poin(static_cast<PLINT>(b.x.size()), b.x.data(), b.rate.data(), 17);
  pls.col0(2);
  pls.width(1);
  pls.erry(static_cast<PLINT>(b.x.size()), b.x.data(), b.low.data(), b.high.data());
}

}  // namespace

void writeSuccessPlot(const std::vector<RunOutcome>& runs, const CampaignSpec& spec,
                      const std::filesystem::path& file) {
  plstream pls;
  pls.sdev("pngcairo");
  pls.sfnam(file.c_str());
  pls.spage(0, 0, 1100, 840, 0, 0);
  pls.scolbg(255, 255, 255);
  pls.scol0(1, 0, 0, 0);
  pls.scol0(2, 214, 39, 40);
  pls.scol0(3, 31, 119, 180);
  pls.ssub(1, 2);
  pls.init();
  const Binned byPosition = bin(
      runs, [](const RunOutcome& r) { return r.offsetPosition; }, 1e3);
  const Binned byRotation = bin(
      runs, [](const RunOutcome& r) { return r.offsetRotation; }, 180 / M_PI);
  double maxPosition = 0, maxRotation = 0;
  for (const auto& r : runs) {
    maxPosition = std::max(maxPosition, r.offsetPosition * 1e3);
    maxRotation = std::max(maxRotation, r.offsetRotation * 180 / M_PI);
  }
  (void)spec;
  panel(pls, byPosition, maxPosition, "start position offset |dp| (mm)",
        "Success against the start's offset (95 % intervals)");
  panel(pls, byRotation, maxRotation, "start rotation offset (deg)", "");
}

}  // namespace sonoservo::campaign
