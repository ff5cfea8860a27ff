#pragma once

#include <QWidget>
#include <memory>

#include "core/homing/Telemetry.h"
#include "ui/widgets/RingBuffer.h"

class QTimer;
class QChart;
class QChartView;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace retrace::ui {

class SegmentedLineSeries;

/// The replay's live plots over a scrolling time window (Qt Charts, no OpenGL): matches and
/// inliers; mean |Δv| with the arrival threshold and a marker at each arrival; speed and turn
/// rate, with φ on an axis of its own (at most ±180°). Samples go into a fixed-size ring buffer;
/// a timer repaints at most 30 times a second.
///
/// The lines break where the samples do (a pause or an emergency stop leaves a gap in time, a
/// stop ends the run): no line bridges them. Every axis has round ticks (whole, even numbers:
/// PlotScale) and fits the data shown.
class TelemetryPlots : public QWidget {
  Q_OBJECT

 public:
  explicit TelemetryPlots(QWidget* parent = nullptr);
  ~TelemetryPlots() override;

  void append(const homing::TelemetryRecord& record);
  void clear();
  void setArrivalThreshold(double threshold_px);
  void setWindow(double window_s);
  /// Which series the replay method fills; the others stay empty (not drawn as zero).
  void setShownFields(bool inliers, bool phi, bool arrivalThreshold);
  std::size_t sampleCount() const { return samples_.size(); }
  std::size_t capacity() const { return samples_.capacity(); }
  /// Redraws now (otherwise at the next timer tick when anything changed).
  void refresh();

  /// The lines drawn now, for a look from outside (tests): the unbroken runs of matches, mean
  /// |Δv| and φ.
  const SegmentedLineSeries& matchesLine() const { return *matchSeries_; }
  const SegmentedLineSeries& dvLine() const { return *dvSeries_; }
  const SegmentedLineSeries& phiLine() const { return *phiSeries_; }

 private:
  struct Chart {
    QChart* chart = nullptr;
    QChartView* view = nullptr;
    QValueAxis* x = nullptr;
    QValueAxis* y = nullptr;
  };
  Chart makeChart(const QString& name, const QString& title, const QString& yTitle);
  std::unique_ptr<SegmentedLineSeries> addLine(Chart& chart, QValueAxis* y, const QString& name,
                                               const QColor& colour);

  RingBuffer<homing::TelemetryRecord> samples_;
  double window_s_ = 60.0;
  double threshold_px_ = 4.0;
  bool dirty_ = false;
  bool showInliers_ = true, showPhi_ = true, showThreshold_ = true;
  QTimer* timer_;
  Chart matches_, dv_, motion_;
  QValueAxis* phiAxis_ = nullptr;
  std::unique_ptr<SegmentedLineSeries> matchSeries_, inlierSeries_, dvSeries_, phiSeries_,
      speedSeries_, turnSeries_;
  QLineSeries* thresholdSeries_;
  QScatterSeries* arrivalSeries_;
};

}  // namespace retrace::ui
