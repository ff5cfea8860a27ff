#pragma once

#include <QList>
#include <QPointF>
#include <cstddef>
#include <vector>

namespace retrace::ui {

/// An axis with round ticks: every tick is a whole, even multiple of `step` (2, 10, 20, 50, 100,
/// … for quantities; 10, 20, 30, 60, 90 degrees for angles), and min and max lie on ticks unless
/// a limit cut them.
struct PlotAxisRange {
  double min = 0.0;
  double max = 1.0;
  double step = 1.0;
};

enum class PlotQuantity { Plain, Angle };

/// The step of about `maxTicks` ticks over `span`, from the round steps of `quantity`.
double roundTickStep(double span, int maxTicks, PlotQuantity quantity = PlotQuantity::Plain);

/// The smallest round range holding [lo, hi] with at most `maxTicks` ticks, cut to
/// [limitLo, limitHi] (an angle's ±180°).
PlotAxisRange roundAxisRange(double lo, double hi, int maxTicks,
                             PlotQuantity quantity = PlotQuantity::Plain, double limitLo = -1e300,
                             double limitHi = 1e300);

/// Splits a time series into the runs that are drawn as one line each: a run ends where the time
/// jumps by more than `gapFactor` times the typical (median) step between samples — a pause, an
/// emergency stop — or after a sample marked in `endsRun` (a stop). Returns [first, last) index
/// pairs.
std::vector<std::pair<std::size_t, std::size_t>> continuousRuns(const std::vector<double>& t_s,
                                                                const std::vector<bool>& endsRun,
                                                                double gapFactor = 3.0);

}  // namespace retrace::ui
