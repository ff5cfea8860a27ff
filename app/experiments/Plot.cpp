#include "app/experiments/Plot.h"

#include <QCoreApplication>
#include <QFile>
#include <QSaveFile>
#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace retrace::app {

namespace {
const cv::Scalar kBlack(0, 0, 0), kGrey(200, 200, 200), kWhite(255, 255, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string tickText(double v) {
  char buf[32];
  if (std::abs(v) >= 100 || v == std::round(v)) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else if (std::abs(v) >= 1) {
    std::snprintf(buf, sizeof buf, "%.1f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.2f", v);
  }
  return buf;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
          cv::Scalar colour = kBlack, int thickness = 1) {
  cv::putText(img, s, at, kFont, scale, colour, thickness, cv::LINE_AA);
}

int textWidth(const std::string& s, double scale = 0.45) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, 1, &baseline).width;
}

void verticalText(cv::Mat& img, const std::string& s, cv::Point centre) {
  const int w = textWidth(s) + 4;
  cv::Mat strip(20, w, CV_8UC3, kWhite);
  text(strip, s, {2, 14});
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect r(centre.x - rotated.cols / 2, centre.y - rotated.rows / 2, rotated.cols,
                   rotated.rows);
  const cv::Rect inside = r & cv::Rect(0, 0, img.cols, img.rows);
  if (inside.area() == r.area()) rotated.copyTo(img(r));
}

bool writePng(const cv::Mat& image, const QString& path, QString* error) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) {
    if (error) *error = QCoreApplication::translate("Plot", "%1: cannot encode PNG").arg(path);
    return false;
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size())) < 0 ||
      !file.commit()) {
    if (error) *error = QStringLiteral("%1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

void range(const std::vector<PlotSeries>& series, int axis, double* lo, double* hi, bool x) {
  *lo = 1e300;
  *hi = -1e300;
  for (const PlotSeries& s : series) {
    if (!x && s.axis != axis) continue;
    for (const cv::Point2d& p : s.points) {
      const double v = x ? p.x : p.y;
      *lo = std::min(*lo, v);
      *hi = std::max(*hi, v);
    }
  }
  if (*lo > *hi) *lo = 0, *hi = 1;
  if (*hi - *lo < 1e-9) *lo -= 0.5, *hi += 0.5;
}
}  // namespace

std::vector<double> niceTicks(double lo, double hi, int wanted) {
  const double span = hi - lo;
  const double raw = span / std::max(1, wanted);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < step * 1e-6 ? 0.0 : t);
  }
  return ticks;
}

cv::Mat LinePlot::render(int width, int height) const {
  cv::Mat img(height, width, CV_8UC3, kWhite);
  const bool twoAxes =
      std::any_of(series.begin(), series.end(), [](const PlotSeries& s) { return s.axis == 1; });
  const cv::Rect area(80, 40, width - (twoAxes ? 160 : 100), height - 100);
  double x0, x1, y0, y1, z0 = 0, z1 = 1;
  range(series, 0, &x0, &x1, true);
  range(series, 0, &y0, &y1, false);
  for (double h : horizontalLines) y0 = std::min(y0, h), y1 = std::max(y1, h);
  if (twoAxes) range(series, 1, &z0, &z1, false);
  const double yPad = 0.05 * (y1 - y0), zPad = 0.05 * (z1 - z0);
  y0 -= yPad, y1 += yPad, z0 -= zPad, z1 += zPad;
  const auto px = [&](double x) { return area.x + (x - x0) / (x1 - x0) * area.width; };
  const auto py = [&](double y, int axis) {
    const double lo = axis ? z0 : y0, hi = axis ? z1 : y1;
    return area.y + area.height - (y - lo) / (hi - lo) * area.height;
  };
  for (double t : niceTicks(x0, x1)) {
    const int x = int(px(t));
    cv::line(img, {x, area.y}, {x, area.y + area.height}, kGrey, 1);
    text(img, tickText(t), {x - textWidth(tickText(t)) / 2, area.y + area.height + 18});
  }
  for (double t : niceTicks(y0, y1)) {
    const int y = int(py(t, 0));
    cv::line(img, {area.x, y}, {area.x + area.width, y}, kGrey, 1);
    text(img, tickText(t), {area.x - 8 - textWidth(tickText(t)), y + 5});
  }
  if (twoAxes) {
    for (double t : niceTicks(z0, z1)) {
      const int y = int(py(t, 1));
      text(img, tickText(t), {area.x + area.width + 8, y + 5});
    }
    verticalText(img, y2Label, {width - 18, area.y + area.height / 2});
  }
  for (double h : horizontalLines) {
    const int y = int(py(h, 0));
    for (int x = area.x; x < area.x + area.width; x += 12) {
      cv::line(img, {x, y}, {std::min(x + 6, area.x + area.width), y}, cv::Scalar(0, 0, 200), 1);
    }
  }
  for (double m : verticalMarkers) {
    const int x = int(px(m));
    for (int y = area.y; y < area.y + area.height; y += 10) {
      cv::line(img, {x, y}, {x, std::min(y + 5, area.y + area.height)}, cv::Scalar(0, 140, 0), 1);
    }
  }
  cv::rectangle(img, area, kBlack, 1);
  for (const PlotSeries& s : series) {
    std::vector<cv::Point> pts;
    for (const cv::Point2d& p : s.points) pts.emplace_back(int(px(p.x)), int(py(p.y, s.axis)));
    if (s.markers) {
      for (const cv::Point& p : pts) cv::circle(img, p, 4, s.colour, 2, cv::LINE_AA);
    } else if (pts.size() > 1) {
      cv::polylines(img, pts, false, s.colour, 2, cv::LINE_AA);
    }
  }
  text(img, title, {area.x, 25}, 0.6, kBlack, 1);
  text(img, xLabel, {area.x + area.width / 2 - textWidth(xLabel) / 2, height - 20});
  verticalText(img, yLabel, {18, area.y + area.height / 2});
  // Legend, top right inside the plot.
  int row = 0;
  const int lx = area.x + area.width - 300;
  auto legend = [&](const std::string& name, cv::Scalar colour, bool markers, bool dashed) {
    const int y = area.y + 18 + 18 * row++;
    cv::rectangle(img, {lx - 4, y - 13}, {lx + 296, y + 5}, kWhite, cv::FILLED);
    if (markers) {
      cv::circle(img, {lx + 12, y - 4}, 4, colour, 2, cv::LINE_AA);
    } else if (dashed) {
      cv::line(img, {lx, y - 4}, {lx + 8, y - 4}, colour, 1);
      cv::line(img, {lx + 16, y - 4}, {lx + 24, y - 4}, colour, 1);
    } else {
      cv::line(img, {lx, y - 4}, {lx + 24, y - 4}, colour, 2, cv::LINE_AA);
    }
    text(img, name, {lx + 32, y});
  };
  for (const PlotSeries& s : series) legend(s.name, s.colour, s.markers, false);
  if (!verticalMarkers.empty() && !markerName.empty()) {
    legend(markerName, cv::Scalar(0, 140, 0), false, true);
  }
  return img;
}

bool LinePlot::save(const QString& path, QString* error) const {
  return writePng(render(), path, error);
}

cv::Mat HeatMap::render() const {
  const int cell = std::max(1, 600 / std::max(values.cols, values.rows));
  const int w = values.cols * cell, h = values.rows * cell;
  const cv::Rect area(80, 40, w, h);
  cv::Mat img(h + 110, w + 200, CV_8UC3, kWhite);
  double maxValue = valueMax;
  if (maxValue <= 0) cv::minMaxLoc(values, nullptr, &maxValue);
  if (maxValue <= 0) maxValue = 1;
  cv::Mat scaled(values.size(), CV_8U);
  for (int r = 0; r < values.rows; ++r) {
    for (int c = 0; c < values.cols; ++c) {
      const double v = values.at<double>(r, c);
      scaled.at<uchar>(r, c) =
          std::isfinite(v) ? uchar(std::clamp(v / maxValue, 0.0, 1.0) * 255.0 + 0.5) : 255;
    }
  }
  cv::Mat coloured, big;
  cv::applyColorMap(scaled, coloured, cv::COLORMAP_JET);
  cv::resize(coloured, big, {w, h}, 0, 0, cv::INTER_NEAREST);
  big.copyTo(img(area));
  cv::rectangle(img, area, kBlack, 1);
  for (double t : niceTicks(xMin, xMax)) {
    const int x = area.x + int((t - xMin) / (xMax - xMin) * w);
    cv::line(img, {x, area.y + h}, {x, area.y + h + 5}, kBlack, 1);
    text(img, tickText(t), {x - textWidth(tickText(t)) / 2, area.y + h + 20});
  }
  for (double t : niceTicks(yMin, yMax)) {
    const int y = area.y + int((yMax - t) / (yMax - yMin) * h);
    cv::line(img, {area.x - 5, y}, {area.x, y}, kBlack, 1);
    text(img, tickText(t), {area.x - 10 - textWidth(tickText(t)), y + 5});
  }
  // Colour bar.
  const cv::Rect bar(area.x + w + 30, area.y, 20, h);
  for (int y = 0; y < h; ++y) {
    cv::Mat one(1, 1, CV_8U, cv::Scalar(255.0 * (h - 1 - y) / std::max(1, h - 1)));
    cv::Mat c;
    cv::applyColorMap(one, c, cv::COLORMAP_JET);
    cv::line(img, {bar.x, bar.y + y}, {bar.x + bar.width, bar.y + y}, c.at<cv::Vec3b>(0, 0), 1);
  }
  cv::rectangle(img, bar, kBlack, 1);
  for (double t : niceTicks(0, maxValue)) {
    const int y = bar.y + int((maxValue - t) / maxValue * h);
    text(img, tickText(t), {bar.x + bar.width + 6, y + 5});
  }
  verticalText(img, valueLabel, {bar.x + bar.width + 70, bar.y + h / 2});
  text(img, title, {area.x, 25}, 0.6);
  text(img, xLabel, {area.x + w / 2 - textWidth(xLabel) / 2, area.y + h + 45});
  verticalText(img, yLabel, {18, area.y + h / 2});
  return img;
}

bool HeatMap::save(const QString& path, QString* error) const {
  return writePng(render(), path, error);
}

}  // namespace retrace::app
