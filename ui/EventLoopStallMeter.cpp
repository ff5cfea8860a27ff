#include "ui/EventLoopStallMeter.h"

#include <QTimer>
#include <algorithm>

#include "ui/Logging.h"

namespace retrace::ui {

EventLoopStallMeter::EventLoopStallMeter(int interval_ms, QObject* parent)
    : QObject(parent), timer_(new QTimer(this)), interval_ms_(interval_ms) {
  timer_->setTimerType(Qt::PreciseTimer);
  timer_->setInterval(interval_ms);
  connect(timer_, &QTimer::timeout, this, [this] {
    const qint64 now = clock_.nsecsElapsed();
    const double gap_ms = double(now - last_ns_) / 1e6;
    last_ns_ = now;
    worst_ms_ = std::max(worst_ms_, gap_ms - interval_ms_);
    if (gap_ms - interval_ms_ > 50.0) {
      ++longStalls_;
      qCInfo(lcUi, "the GUI event loop stalled %.1f ms (%.1f s after the start)",
             gap_ms - interval_ms_, double(now) / 1e9);
    }
    ++ticks_;
  });
}

void EventLoopStallMeter::start() {
  worst_ms_ = 0.0;
  ticks_ = 0;
  longStalls_ = 0;
  clock_.start();
  last_ns_ = 0;
  timer_->start();
}

void EventLoopStallMeter::stop() { timer_->stop(); }
bool EventLoopStallMeter::isRunning() const { return timer_->isActive(); }

}  // namespace retrace::ui
