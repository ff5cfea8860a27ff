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

/// The replay's live plots over a scrolling time window (Qt Charts, no OpenGL): matches and
/// inliers; mean |Δv| with the arrival threshold and a marker at each arrival; φ, speed and turn
/// rate. Samples go into a fixed-size ring buffer; a timer repaints at most 30 times a second.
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

 private:
  struct Chart {
    QChart* chart = nullptr;
    QChartView* view = nullptr;
    QValueAxis* x = nullptr;
    QValueAxis* y = nullptr;
  };
  Chart makeChart(const QString& title, const QString& yTitle);
  QLineSeries* addLine(Chart& chart, const QString& name, const QColor& colour);

  RingBuffer<homing::TelemetryRecord> samples_;
  double window_s_ = 60.0;
  double threshold_px_ = 4.0;
  bool dirty_ = false;
  bool showInliers_ = true, showPhi_ = true, showThreshold_ = true;
  QTimer* timer_;
  Chart matches_, dv_, motion_;
  QLineSeries *matchSeries_, *inlierSeries_, *dvSeries_, *thresholdSeries_, *phiSeries_,
      *speedSeries_, *turnSeries_;
  QScatterSeries* arrivalSeries_;
};

}  // namespace retrace::ui
