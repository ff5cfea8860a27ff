#pragma once

#include <QObject>
#include <memory>

class QTimer;

namespace retrace {
class Clock;
}

namespace retrace::sim {

class Simulation;

/// Drives a Simulation in real time for the GUI: a QTimer calls tick(), which steps the
/// simulation in fixed periods until simulated time catches up with `rate` times the wall time
/// elapsed since start(). The wall clock is injected; tests pass a SimulatedClock and call tick()
/// themselves instead of start(), so they never wait.
class RealTimeSimulation : public QObject {
  Q_OBJECT

 public:
  /// `simulation` and `wallClock` must outlive this object.
  RealTimeSimulation(Simulation& simulation, const Clock& wallClock, double period_s = 0.02,
                     QObject* parent = nullptr);
  /// Follows its own WallClock.
  explicit RealTimeSimulation(Simulation& simulation, double period_s = 0.02,
                              QObject* parent = nullptr);
  ~RealTimeSimulation() override;

  double period_s() const { return period_s_; }
  /// Simulated seconds per wall-clock second (1 = real time); takes effect from now on.
  void setRate(double rate);
  double rate() const { return rate_; }
  /// The largest backlog caught up in one tick; beyond it simulated time skips (fellBehind).
  void setMaxCatchUp(double max_catch_up_s) { maxCatchUp_s_ = max_catch_up_s; }

  /// Starts the timer (the first tick anchors wall time to the simulation's time).
  void start();
  /// Stops the timer; time spent stopped is not caught up after the next start().
  void stop();
  bool isRunning() const;

 public slots:
  /// Steps the simulation by whole periods up to the present; returns how many.
  int tick();

 signals:
  /// After a tick that stepped, with the simulation's time.
  void stepped(double t_s);
  /// The host fell behind by more than the catch-up limit; that much simulated time was skipped.
  void fellBehind(double skipped_s);

 private:
  void setUpTimer();
  void anchor();

  Simulation& simulation_;
  std::unique_ptr<Clock> ownedClock_;
  const Clock& wallClock_;
  double period_s_;
  double rate_ = 1.0;
  double maxCatchUp_s_ = 0.25;
  bool anchored_ = false;
  double wallAnchor_s_ = 0.0;
  double simAnchor_s_ = 0.0;
  QTimer* timer_;
};

}  // namespace retrace::sim
