#pragma once

#include <QString>
#include <memory>

#include "hardware/Robot.h"

class QThread;

namespace retrace {
class Clock;
}

namespace retrace::hw::serial {

class SerialDialect;

/// Settings of a serial robot driver, copied by value to its worker thread. Periods are
/// settings so that tests run with short ones.
struct SerialRobotSettings {
  QString uri;
  QString portName;  ///< e.g. /dev/ttyUSB0 or /dev/pts/3
  int baud = 115200;
  int repeat_period_ms = 100;  ///< the last command is sent again at this period
  /// When the application sends no command for this long, the driver sends stop (the robot
  /// stops well within 300 ms with the defaults: watchdog + one repeat period).
  int watchdog_ms = 150;
  int link_timeout_ms = 1000;     ///< no valid data for this long: the link is lost
  int reconnect_period_ms = 500;  ///< after a loss, reopen the port at this period
  int max_backlog_bytes = 256;    ///< writes beyond this backlog are dropped (bounded queue)
  /// The time the watchdog, the link timeout, reconnects and odometry are measured on; null: the
  /// steady wall clock and a repeat timer. With a simulated clock no timer runs: the owner moves
  /// the clock and calls SerialRobot::step(), so that a test steps the whole serial path in
  /// simulated time. It is read from the driver's thread, so it must be safe to read from there,
  /// and outlive it.
  const Clock* clock = nullptr;
};

/// What the driver has seen since it was opened.
struct SerialCounters {
  int validFrames = 0;
  int badData = 0;  ///< garbage bytes, bad checksums, unknown replies (events, not bytes)
  /// Well-formed encoder readings rejected because they imply a wheel faster than the robot can
  /// drive (see WheelTravelFilter); their travel is not in the odometry.
  int implausibleReadings = 0;
  int commandsSent = 0;
  int droppedWrites = 0;
  int reconnects = 0;
  long long bytesWritten = 0;        ///< bytes the port actually wrote out, over every connection
  long long bytesRead = 0;           ///< bytes read from the port, over every connection
  int opens = 0;                     ///< times the port was opened (the first open and reconnects)
  long long bytesWrittenAtOpen = 0;  ///< bytesWritten when the port was last opened
  long long bytesReadAtOpen = 0;     ///< bytesRead when the port was last opened
  bool portOpen = false;  ///< the port is open (it closes on a lost link until it returns)
  /// The last motion command the port took was a stop (or a lost link's stop sequence) and it
  /// went out; false while the robot may still be moving on a drive command, or when the stop
  /// could not be written (e.g. the cable is out).
  bool stopWasLast = true;
};

/// A robot behind a serial port. The port lives on a worker thread, which repeats the last
/// command at a fixed rate, stops the robot when commands cease (watchdog), decodes the
/// robot's frames into odometry, stops and latches a fault on a bumper, a wheel drop, a lost
/// mode or a lost link, reopens the port when it returns and then stays stopped until the
/// operator calls clearEmergencyStop() or clearFault(). On a lost link (the port errors, or no
/// valid data for link_timeout_ms: silence, garbage, bad checksums, a flood) the dialect's stop
/// sequence is written and flushed first, and only then does the port close. The protocol is a
/// SerialDialect.
class SerialRobot : public Robot {
  Q_OBJECT

 public:
  SerialRobot(std::unique_ptr<SerialDialect> dialect, SerialRobotSettings settings,
              QObject* parent = nullptr);
  ~SerialRobot() override;

  QString uri() const override { return settings_.uri; }
  bool open(QString* error) override;
  void close() override;
  void command(double v_mps, double w_dps) override;
  /// Stops at once: the command goes to the head of the worker's event queue, the port's write
  /// backlog is discarded and stop is written. Motion is refused until clearEmergencyStop().
  void emergencyStop() override;
  /// The operator's resume: clears the emergency stop and any latched fault (a lost link only
  /// once the robot answers again).
  void clearEmergencyStop() override;
  /// Clears a latched fault without touching the emergency stop.
  void clearFault();
  OdometrySample odometry() const override;
  RobotStatus status() const override;
  SerialCounters counters() const;
  /// With SerialRobotSettings::clock: runs one period of the driver at the clock's time (repeat
  /// the command, watchdog, link timeout, reconnect, poll) and returns when it is done. Without
  /// a clock the repeat timer does this and step() is not needed.
  void step();
  const SerialRobotSettings& settings() const { return settings_; }

 signals:
  /// A command was beyond the robot's limits and was clamped; once per connection.
  void limitApplied(const QString& message);
  /// With SerialRobotSettings::clock only: bytes were written to or read from the port (see
  /// counters()). An owner stepping the driver in simulated time waits for this event instead
  /// of the wall clock.
  void bytesExchanged();

 public:
  struct Shared;
  class Worker;

 private:
  SerialRobotSettings settings_;
  std::shared_ptr<Shared> shared_;
  QThread* thread_ = nullptr;
  Worker* worker_ = nullptr;
  bool open_ = false;
};

}  // namespace retrace::hw::serial
