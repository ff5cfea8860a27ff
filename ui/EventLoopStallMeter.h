#pragma once

#include <QElapsedTimer>
#include <QObject>

class QTimer;

namespace retrace::ui {

/// Measures how long the GUI thread's event loop goes without running a short timer: the worst
/// gap between two ticks beyond the interval is the worst stall an operator would feel.
class EventLoopStallMeter : public QObject {
  Q_OBJECT

 public:
  explicit EventLoopStallMeter(int interval_ms = 5, QObject* parent = nullptr);

  /// Starts (again) from zero.
  void start();
  void stop();
  bool isRunning() const;
  /// The worst stall since start(), milliseconds (gap minus the interval).
  double worstStall_ms() const { return worst_ms_; }
  int ticks() const { return ticks_; }
  /// How many stalls since start() exceeded 50 ms (the target for the worst one).
  int longStalls() const { return longStalls_; }

 private:
  QTimer* timer_;
  QElapsedTimer clock_;
  int interval_ms_;
  double worst_ms_ = 0.0;
  int ticks_ = 0;
  int longStalls_ = 0;
  qint64 last_ns_ = 0;
};

}  // namespace retrace::ui
