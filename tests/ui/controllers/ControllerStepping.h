// Helpers for the controller tests: step a controller in simulated time and wait for the result.
#pragma once

#include <QSignalSpy>
#include <QTest>

#include "ui/controllers/RigTypes.h"

namespace retrace::test {

/// Rig settings for a test: the given world, stepped only when the test asks.
inline ui::RigSettings manualRig(const QString& world) {
  ui::RigSettings rig;
  rig.world = world;
  rig.manualStepping = true;
  return rig;
}

/// Asks `controller` for `steps` control steps and waits until the snapshot of the last one has
/// arrived (the worker runs them in simulated time, as fast as the host can).
template <typename Controller>
bool stepAndWait(Controller& controller, int steps, int timeoutMs = 120000) {
  const int target = controller.lastSnapshot().step + steps;
  controller.advance(steps);
  QElapsedTimer clock;
  clock.start();
  while (controller.lastSnapshot().step < target) {
    if (clock.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
  }
  return true;
}

}  // namespace retrace::test
