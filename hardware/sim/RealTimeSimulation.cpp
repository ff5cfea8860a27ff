#include "hardware/sim/RealTimeSimulation.h"

#include <QTimer>
#include <cmath>

#include "core/Clock.h"
#include "hardware/Logging.h"
#include "hardware/sim/Simulation.h"

namespace retrace::sim {

namespace {
double validPeriod(double period_s) { return period_s > 0.0 ? period_s : 0.02; }
}  // namespace

RealTimeSimulation::RealTimeSimulation(Simulation& simulation, const Clock& wallClock,
                                       double period_s, QObject* parent)
    : QObject(parent),
      simulation_(simulation),
      wallClock_(wallClock),
      period_s_(validPeriod(period_s)),
      timer_(new QTimer(this)) {
  setUpTimer();
}

RealTimeSimulation::RealTimeSimulation(Simulation& simulation, double period_s, QObject* parent)
    : QObject(parent),
      simulation_(simulation),
      ownedClock_(std::make_unique<WallClock>()),
      wallClock_(*ownedClock_),
      period_s_(validPeriod(period_s)),
      timer_(new QTimer(this)) {
  setUpTimer();
}

RealTimeSimulation::~RealTimeSimulation() = default;

void RealTimeSimulation::setUpTimer() {
  timer_->setTimerType(Qt::PreciseTimer);
  timer_->setInterval(std::max(1, int(std::lround(period_s_ * 1000.0))));
  connect(timer_, &QTimer::timeout, this, &RealTimeSimulation::tick);
}

void RealTimeSimulation::setRate(double rate) {
  if (!(rate > 0.0) || !std::isfinite(rate)) return;
  rate_ = rate;
  if (anchored_) anchor();
}

void RealTimeSimulation::start() {
  anchored_ = false;
  timer_->start();
}

void RealTimeSimulation::stop() {
  timer_->stop();
  anchored_ = false;
}

bool RealTimeSimulation::isRunning() const { return timer_->isActive(); }

void RealTimeSimulation::anchor() {
  wallAnchor_s_ = wallClock_.now_s();
  simAnchor_s_ = simulation_.time_s();
  anchored_ = true;
}

int RealTimeSimulation::tick() {
  if (!anchored_) {
    anchor();
    return 0;
  }
  const double due_s = simAnchor_s_ + rate_ * (wallClock_.now_s() - wallAnchor_s_);
  const double backlog_s = due_s - simulation_.time_s();
  if (backlog_s > maxCatchUp_s_ + period_s_) {
    // Catch up only the limit; skip the rest so the GUI stays responsive.
    const double skipped_s = backlog_s - maxCatchUp_s_;
    qCInfo(lcSim) << "real-time simulation fell behind; skipping" << skipped_s << "s";
    simAnchor_s_ -= skipped_s;
    emit fellBehind(skipped_s);
  }
  const double target_s = simAnchor_s_ + rate_ * (wallClock_.now_s() - wallAnchor_s_);
  int steps = 0;
  // A small tolerance keeps rounding in the accumulated time from dropping a whole period.
  while (simulation_.time_s() + period_s_ <= target_s + 1e-9) {
    simulation_.step(period_s_);
    ++steps;
  }
  if (steps > 0) emit stepped(simulation_.time_s());
  return steps;
}

}  // namespace retrace::sim
