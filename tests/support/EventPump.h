#pragma once
// Simulated time that other threads may read, and an event pump that waits for events, never for
// wall-clock time: for tests that step a driver thread and a pseudo-terminal in simulated time.

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QTimer>
#include <algorithm>
#include <atomic>

#include "core/Clock.h"

namespace retrace::test {

/// Simulated time that a driver's thread may read while the test moves it.
class SteppedClock final : public Clock {
 public:
  double now_s() const override { return t_s_.load(); }
  void set(double t_s) { t_s_.store(t_s); }

 private:
  std::atomic<double> t_s_{0.0};
};

/// Runs the Qt event loop until `done()` holds, waking on events only (pty bytes, queued
/// signals); false when it does not within timeout_ms. The timeout is a guard against a hung
/// test, not a wait: a passing test never reaches it.
template <class Condition>
bool pumpUntil(Condition done, int timeout_ms = 10000) {
  const QDeadlineTimer deadline(timeout_ms);
  QTimer guard;  // wakes the loop at the deadline
  guard.setSingleShot(true);
  guard.setTimerType(Qt::PreciseTimer);
  while (!done()) {
    if (deadline.hasExpired()) return false;
    // A timer may fire a little early: re-arm it for what is left, so the wait always ends.
    if (!guard.isActive()) guard.start(std::max<qint64>(1, deadline.remainingTime()));
    QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
  }
  return true;
}

}  // namespace retrace::test
