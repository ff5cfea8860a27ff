#pragma once

#include <QString>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

namespace retrace::app {

/// One series of a LinePlot.
struct PlotSeries {
  std::string name;  ///< legend text
  cv::Scalar colour;
  std::vector<cv::Point2d> points;
  bool markers = false;  ///< points (e.g. trials) instead of a line
  int axis = 0;          ///< 0: left y axis, 1: right y axis
};

/// A line or scatter plot with axes, ticks, units, a legend and optional vertical markers,
/// drawn with OpenCV (no GUI needed) and saved as PNG.
struct LinePlot {
  std::string title;
  std::string xLabel, yLabel, y2Label;  ///< with units, e.g. "time (s)"
  std::vector<PlotSeries> series;
  std::vector<double> verticalMarkers;  ///< x positions, drawn dashed (e.g. waypoint arrivals)
  std::string markerName;               ///< legend text of the markers
  std::vector<double> horizontalLines;  ///< y positions on the left axis (e.g. thresholds)

  cv::Mat render(int width = 900, int height = 520) const;
  bool save(const QString& path, QString* error) const;
};

/// A heat map of a grid of values (row 0 at the top) with a colour bar, axes in metres and a
/// title, saved as PNG.
struct HeatMap {
  std::string title, xLabel, yLabel, valueLabel;
  cv::Mat values;                                 ///< CV_64F, rows: y from top to bottom
  double xMin = 0, xMax = 1, yMin = 0, yMax = 1;  ///< extent: y of row 0 is yMax
  double valueMax = 0;                            ///< 0: the largest value

  cv::Mat render() const;
  bool save(const QString& path, QString* error) const;
};

/// "nice" tick positions covering [lo, hi].
std::vector<double> niceTicks(double lo, double hi, int wanted = 6);

}  // namespace retrace::app
