// retrace experiment fig6: the mean |v_k − v'_k| field around a waypoint (the paper's Figs. 6
// and 7), pure geometry: a pinhole camera, random landmarks, no rendering.
#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <random>

#include "app/experiments/Experiments.h"
#include "app/experiments/Plot.h"
#include "app/experiments/StartOffset.h"
#include "app/experiments/TrialPool.h"
#include "core/vision/PaperCamera.h"

namespace retrace::app {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(Fig6)
};

struct Landmark {
  double x, y, z;  ///< world: x right, y up from the floor, z forward of the waypoint
};

constexpr double kHalf_m = 5.0;  // the grid covers [−5, 5] m × [−5, 5] m: 100 m²
constexpr double kStep_m = 0.1;
constexpr int kLandmarks = 100;
constexpr double kCameraHeight_m = 0.45;

double uniform(std::mt19937_64& g, double a, double b) {
  return a + (b - a) * (double(g() >> 11) / double(1ull << 53));
}

/// Landmarks inside the waypoint camera's field of view, 6–12 m ahead (beyond the grid, so that
/// every grid position has them in front).
std::vector<Landmark> drawLandmarks(const CameraModel& c, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<Landmark> out;
  while (int(out.size()) < kLandmarks) {
    const double z = uniform(g, 6.0, 12.0);
    const double u = uniform(g, 0, c.width), v = uniform(g, 0, c.height);
    const double x = (u - c.cx_px) / c.fx_px * z;
    const double y = kCameraHeight_m - (v - c.cy_px) / c.fy_px * z;
    if (y < 0.0 || y > 4.0) continue;
    out.push_back({x, y, z});
  }
  return out;
}

bool project(const CameraModel& c, const Landmark& l, double cx_m, double cz_m, cv::Point2d* p) {
  const double z = l.z - cz_m;
  if (z < 0.1) return false;
  p->x = c.cx_px + c.fx_px * (l.x - cx_m) / z;
  p->y = c.cy_px - c.fy_px * (l.y - kCameraHeight_m) / z;
  return p->x >= 0 && p->x < c.width && p->y >= 0 && p->y < c.height;
}

/// Mean |v − v'| at a camera at (x, z) with the waypoint's heading; NaN with fewer than 8
/// landmarks visible in both views.
double meanDv(const CameraModel& c, const std::vector<Landmark>& ls, double x, double z) {
  double sum = 0;
  int n = 0;
  for (const Landmark& l : ls) {
    cv::Point2d here, there;
    if (!project(c, l, x, z, &here) || !project(c, l, 0, 0, &there)) continue;
    sum += std::abs(here.y - there.y);
    ++n;
  }
  return n >= 8 ? sum / n : std::nan("");
}
}  // namespace

ExperimentResult runFig6(const ExperimentOptions& options) {
  ExperimentResult result;
  const int sets = options.trials > 0 ? options.trials : 1;
  const CameraModel camera = vision::paperCamera();
  const int n = int(std::lround(2 * kHalf_m / kStep_m)) + 1;  // 101
  std::vector<cv::Mat> fields(static_cast<size_t>(sets));
  TrialPool pool(options.jobs, *options.progress, options.terminal);
  pool.run(QStringLiteral("fig6"), sets, [&](int s) {
    const auto landmarks = drawLandmarks(camera, sim::trialSeed(options.seed, std::uint64_t(s)));
    cv::Mat f(n, n, CV_64F);
    for (int r = 0; r < n; ++r) {
      const double z = kHalf_m - r * kStep_m;  // row 0: 5 m ahead
      for (int col = 0; col < n; ++col)
        f.at<double>(r, col) = meanDv(camera, landmarks, -kHalf_m + col * kStep_m, z);
    }
    fields[size_t(s)] = f;
  });
  cv::Mat field = cv::Mat::zeros(n, n, CV_64F);
  for (const cv::Mat& f : fields) field += f / double(sets);

  QDir dir(options.outDir);
  QString csv = QStringLiteral("lateral_m,forward_m,mean_dv_px\n");
  for (int r = 0; r < n; ++r) {
    for (int col = 0; col < n; ++col) {
      const double v = field.at<double>(r, col);
      csv += QStringLiteral("%1,%2,%3\n")
                 .arg(-kHalf_m + col * kStep_m, 0, 'f', 2)
                 .arg(kHalf_m - r * kStep_m, 0, 'f', 2)
                 .arg(std::isfinite(v) ? QString::number(v, 'f', 4) : QStringLiteral("nan"));
    }
  }
  HeatMap heat;
  heat.title = "Fig. 6: mean |v - v'| around a waypoint at (0, 0)";
  heat.xLabel = "lateral offset (m)";
  heat.yLabel = "forward offset (m)";
  heat.valueLabel = "mean |v - v'| (px)";
  heat.values = field;
  heat.xMin = -kHalf_m, heat.xMax = kHalf_m, heat.yMin = -kHalf_m, heat.yMax = kHalf_m;
  double fieldMax = 0;
  for (int r = 0; r < n; ++r) {
    for (int col = 0; col < n; ++col) {
      const double v = field.at<double>(r, col);
      if (std::isfinite(v)) fieldMax = std::max(fieldMax, v);
    }
  }
  heat.valueMax = std::min(fieldMax, 40.0);

  LinePlot cuts;
  cuts.title = "Fig. 7: cuts through the waypoint";
  cuts.xLabel = "offset from the waypoint (m)";
  cuts.yLabel = "mean |v - v'| (px)";
  PlotSeries lateral{"lateral cut (forward offset 0)", {200, 60, 0}, {}, false, 0};
  PlotSeries forward{"forward cut (lateral offset 0)", {0, 120, 220}, {}, false, 0};
  QJsonArray lateralJson, forwardJson;
  const int mid = n / 2;
  for (int i = 0; i < n; ++i) {
    const double offset = -kHalf_m + i * kStep_m;
    const double lv = field.at<double>(mid, i), fv = field.at<double>(n - 1 - i, mid);
    if (std::isfinite(lv)) lateral.points.emplace_back(offset, lv);
    if (std::isfinite(fv)) forward.points.emplace_back(offset, fv);
    lateralJson.append(QJsonArray{offset, std::isfinite(lv) ? QJsonValue(lv) : QJsonValue()});
    forwardJson.append(QJsonArray{offset, std::isfinite(fv) ? QJsonValue(fv) : QJsonValue()});
  }
  cuts.series = {lateral, forward};
  cuts.horizontalLines = {4.0};

  // The minimum of the field: where an arrival by mean |Δv| stops.
  double best = 1e300;
  int bestR = mid, bestC = mid;
  for (int r = 0; r < n; ++r) {
    for (int col = 0; col < n; ++col) {
      const double v = field.at<double>(r, col);
      if (!std::isfinite(v)) continue;
      // Ties (a pure lateral offset leaves v unchanged) go to the point nearest the waypoint.
      const bool nearer = std::hypot(r - mid, col - mid) < std::hypot(bestR - mid, bestC - mid);
      if (v < best - 1e-9 || (v < best + 1e-9 && nearer)) best = v, bestR = r, bestC = col;
    }
  }
  const double lateralAt1m = field.at<double>(mid, mid + 10),
               forwardAt1m = field.at<double>(mid - 10, mid);
  const QJsonObject json{
      {"experiment", "fig6"},
      {"seed", QString::number(options.seed)},
      {"landmark_sets", sets},
      {"landmarks_per_set", kLandmarks},
      {"landmark_depth_m", QJsonArray{6.0, 12.0}},
      {"camera",
       QJsonObject{{"width", camera.width}, {"height", camera.height}, {"fx_px", camera.fx_px}}},
      {"grid", QJsonObject{{"lateral_m", QJsonArray{-kHalf_m, kHalf_m}},
                           {"forward_m", QJsonArray{-kHalf_m, kHalf_m}},
                           {"step_m", kStep_m}}},
      {"minimum", QJsonObject{{"lateral_m", -kHalf_m + bestC * kStep_m},
                              {"forward_m", kHalf_m - bestR * kStep_m},
                              {"mean_dv_px", best}}},
      {"mean_dv_1m_right_px", lateralAt1m},
      {"mean_dv_1m_ahead_px", forwardAt1m},
      {"lateral_cut", lateralJson},
      {"forward_cut", forwardJson},
      {"paper", QJsonObject{{"source", "Figs. 6 and 7 of the paper"},
                            {"claim",
                             "mean |v - v'| has its minimum (zero) at the waypoint; it "
                             "grows with the forward offset much faster than with the "
                             "lateral offset"}}}};
  QString md;
  QTextStream m(&md);
  m << "# Fig. 6: the mean |v − v'| field around a waypoint\n\n"
    << Tr::tr(
           "Pure geometry: the paper's camera (320×240, fx = %1 px, 0.45 m above the floor), %2 "
           "random landmarks inside the waypoint's field of view 6–12 m ahead, %3 landmark "
           "set(s), the robot with the waypoint's heading at every point of a 10 m × 10 m grid in "
           "10 cm steps.")
           .arg(camera.fx_px, 0, 'f', 1)
           .arg(kLandmarks)
           .arg(sets)
    << "\n\n| | ours | paper |\n|---|---|---|\n"
    << "| minimum of the field | " << QString::number(best, 'f', 2) << " px at ("
    << -kHalf_m + bestC * kStep_m << ", " << kHalf_m - bestR * kStep_m
    << ") m | zero at the waypoint |\n"
    << "| 1 m to the right | " << QString::number(lateralAt1m, 'f', 2)
    << " px | small: Δv grows slowly sideways |\n"
    << "| 1 m ahead | " << QString::number(forwardAt1m, 'f', 2)
    << " px | larger: Δv grows with the forward offset |\n\n"
    << Tr::tr(
           "Files: fig6.csv (the field), fig6-field.png (heat map), fig6-cuts.png (the cuts, "
           "the 4 px arrival threshold dashed).")
    << "\n";
  const QString csvPath = dir.filePath("fig6.csv"), heatPath = dir.filePath("fig6-field.png"),
                cutsPath = dir.filePath("fig6-cuts.png");
  if (writeTextFile(csvPath, csv, &result.error) && heat.save(heatPath, &result.error) &&
      cuts.save(cutsPath, &result.error)) {
    finishExperiment(options, "fig6", json, md, {csvPath, heatPath, cutsPath}, &result);
  }
  return result;
}

}  // namespace retrace::app
