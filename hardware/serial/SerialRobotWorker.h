#pragma once
// The inside of SerialRobot (private to hardware/serial/SerialRobot*.cpp): the state it shares
// with its worker, and the worker, which lives on the driver's thread with the port.
// SerialRobotWorker.cpp runs the port (open, write, the repeat period, the watchdog, a lost
// link); SerialRobotState.cpp turns what the robot reports into odometry, status and faults and
// publishes them.

#include <QEvent>
#include <QMutex>
#include <QObject>
#include <QSerialPort>
#include <atomic>
#include <memory>
#include <vector>

#include "hardware/serial/SerialDialect.h"
#include "hardware/serial/SerialRobot.h"

class QTimer;

namespace retrace::hw::serial {

/// The time the driver runs on: SerialRobotSettings::clock, else the steady wall clock.
double now_s(const SerialRobotSettings& settings);

/// Carries an emergency stop to the worker ahead of its queued events.
extern const QEvent::Type kEmergencyStopEvent;

struct SerialRobot::Shared {
  mutable QMutex mutex;
  double v_mps = 0.0;
  double w_dps = 0.0;
  double commandAt_s = -1e9;
  OdometrySample odometry;
  RobotStatus status;
  SerialCounters counters;
  std::atomic<bool> emergency{false};
  std::atomic<bool> sendPending{false};
};

/// Lives on the driver's thread with the port.
class SerialRobot::Worker final : public QObject {
 public:
  Worker(std::unique_ptr<SerialDialect> dialect, SerialRobotSettings settings,
         std::shared_ptr<Shared> shared, SerialRobot* robot);

  bool start(QString* error);
  void tick();
  void shutdown();
  void sendMotionNow();
  void clearFault(bool clearEmergency);
  bool event(QEvent* e) override;

 private:
  bool openPort(QString* error);
  /// Queues bytes on the port; false when they were dropped (backlog full, port closed).
  bool write(const QByteArray& bytes);
  /// A motion command: remembers whether the last one the port took was a stop.
  void writeMotion(const QByteArray& bytes, bool isStop);
  /// Writes out what the port holds, for at most timeout_ms; true when nothing is left.
  bool drainOutput(int timeout_ms);
  void sendMotion(double now);
  void onReadyRead();
  void onError(QSerialPort::SerialPortError e);
  void linkLost(const QString& message);
  void latch(RobotFault fault, const QString& message, bool override);
  void process(const std::vector<SerialEvent>& events, double now);
  /// Bytes the port took to write out (they leave as the port can send them).
  void countWrite(qint64 accepted);
  /// The port's unsent bytes are about to be dropped (clear or close): they never go out.
  void discardUnwritten();
  void publishCounters();
  void publish(bool moved);

  std::unique_ptr<SerialDialect> dialect_;
  SerialRobotSettings settings_;
  std::shared_ptr<Shared> shared_;
  SerialRobot* robot_;
  QSerialPort* port_ = nullptr;
  QTimer* timer_ = nullptr;
  RobotStatus status_;
  OdometrySample odometry_;
  SerialCounters counters_;
  double startedAt_s_ = 0.0;
  double lastValidData_s_ = 0.0;
  double lastAttempt_s_ = 0.0;
  double lastTravel_s_ = -1.0;
  bool linkUp_ = false;
  bool held_ = false;
  bool lostReported_ = false;
  bool badDataReported_ = false;
  bool implausibleReported_ = false;
  bool clampReported_ = false;
  bool watchdogReported_ = false;
};

}  // namespace retrace::hw::serial
