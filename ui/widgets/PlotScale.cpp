#include "ui/widgets/PlotScale.h"

#include <algorithm>
#include <cmath>

namespace retrace::ui {

double roundTickStep(double span, int maxTicks, PlotQuantity quantity) {
  const double wanted = std::max(span, 1e-9) / std::max(1, maxTicks - 1);
  if (quantity == PlotQuantity::Angle) {
    for (double step : {10.0, 20.0, 30.0, 60.0, 90.0, 180.0}) {
      if (step >= wanted) return step;
    }
    return 360.0;
  }
  // 2, 10, 20, 50, 100, 200, 500, …: whole and even, so every multiple is too.
  if (wanted <= 2.0) return 2.0;
  for (double decade = 10.0;; decade *= 10.0) {
    for (double factor : {1.0, 2.0, 5.0}) {
      if (factor * decade >= wanted) return factor * decade;
    }
  }
}

PlotAxisRange roundAxisRange(double lo, double hi, int maxTicks, PlotQuantity quantity,
                             double limitLo, double limitHi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = hi = 0.0;
  if (lo > hi) std::swap(lo, hi);
  lo = std::max(lo, limitLo);
  hi = std::min(hi, limitHi);
  PlotAxisRange r;
  r.step = roundTickStep(hi - lo, maxTicks, quantity);
  // Rounding out may add a tick at each end: take a larger step while that is too many.
  for (;;) {
    r.min = std::floor(lo / r.step) * r.step;
    r.max = std::ceil(hi / r.step) * r.step;
    if (r.max <= r.min) r.max = r.min + r.step;
    if (std::lround((r.max - r.min) / r.step) + 1 <= maxTicks) break;
    r.step = roundTickStep(r.step * 1.01 * (maxTicks - 1), maxTicks, quantity);
  }
  r.min = std::max(r.min, limitLo);
  r.max = std::min(r.max, limitHi);
  return r;
}

std::vector<std::pair<std::size_t, std::size_t>> continuousRuns(const std::vector<double>& t_s,
                                                                const std::vector<bool>& endsRun,
                                                                double gapFactor) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  const std::size_t n = t_s.size();
  if (n == 0) return runs;
  std::vector<double> steps;
  for (std::size_t i = 1; i < n; ++i) steps.push_back(t_s[i] - t_s[i - 1]);
  double gap_s = 1e300;
  if (!steps.empty()) {
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    const double median = steps[steps.size() / 2];
    if (median > 0.0) gap_s = gapFactor * median;
  }
  std::size_t start = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const bool stopped = i - 1 < endsRun.size() && endsRun[i - 1];
    if (stopped || t_s[i] - t_s[i - 1] > gap_s) {
      runs.emplace_back(start, i);
      start = i;
    }
  }
  runs.emplace_back(start, n);
  return runs;
}

}  // namespace retrace::ui
