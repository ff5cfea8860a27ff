#include "hardware/serial/SerialRobotWorker.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QMutexLocker>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/Clock.h"
#include "hardware/Logging.h"

// The port side of the worker: opening and reopening it, writing (with the bounded backlog), the
// repeat period and the watchdog, the emergency stop, shutting down, and a lost link.
namespace retrace::hw::serial {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(SerialRobot)
};

double steadyNow_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

/// How long a stop before a close may take to go out (a full buffer, a slow robot).
constexpr int kStopDrain_ms = 200;
}  // namespace

double now_s(const SerialRobotSettings& settings) {
  return settings.clock ? settings.clock->now_s() : steadyNow_s();
}

const QEvent::Type kEmergencyStopEvent = QEvent::Type(QEvent::registerEventType());

SerialRobot::Worker::Worker(std::unique_ptr<SerialDialect> dialect, SerialRobotSettings settings,
                            std::shared_ptr<Shared> shared, SerialRobot* robot)
    : dialect_(std::move(dialect)),
      settings_(std::move(settings)),
      shared_(std::move(shared)),
      robot_(robot) {
  port_ = new QSerialPort(this);
  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  QObject::connect(port_, &QSerialPort::readyRead, this, [this] { onReadyRead(); });
  QObject::connect(port_, &QSerialPort::errorOccurred, this,
                   [this](QSerialPort::SerialPortError e) { onError(e); });
  QObject::connect(timer_, &QTimer::timeout, this, [this] { tick(); });
  status_.protocol = dialect_->protocol();
}

bool SerialRobot::Worker::start(QString* error) {
  startedAt_s_ = now_s(settings_);
  if (!openPort(error)) return false;
  if (!settings_.clock) timer_->start(settings_.repeat_period_ms);
  return true;
}

void SerialRobot::Worker::tick() {
  const double now = now_s(settings_);
  if (!port_->isOpen()) {
    if (now - lastAttempt_s_ >= settings_.reconnect_period_ms / 1000.0) {
      lastAttempt_s_ = now;
      if (openPort(nullptr)) ++counters_.reconnects;
    }
    publish(false);
    return;
  }
  std::vector<SerialEvent> events;
  dialect_->checkTimeouts(now, &events);
  process(events, now);
  if (!port_->isOpen()) return;
  if (now - lastValidData_s_ > settings_.link_timeout_ms / 1000.0) {
    linkLost(Tr::tr("no valid data from the robot on %1 for %2 ms")
                 .arg(settings_.portName)
                 .arg(settings_.link_timeout_ms));
    return;
  }
  sendMotion(now);
  write(dialect_->pollCommand(now));
  publish(false);
}

void SerialRobot::Worker::shutdown() {
  timer_->stop();
  if (port_->isOpen()) {
    // The stop jumps the backlog: no stale drive command goes out after it.
    discardUnwritten();
    port_->clear(QSerialPort::Output);
    const bool stopTaken = write(dialect_->stopCommand());
    write(dialect_->shutdownSequence());
    counters_.stopWasLast = stopTaken && drainOutput(kStopDrain_ms);
    discardUnwritten();
    port_->close();
  }
  status_.connected = false;
  counters_.portOpen = false;
  publish(false);
}

void SerialRobot::Worker::sendMotionNow() {
  shared_->sendPending = false;
  if (port_->isOpen()) sendMotion(now_s(settings_));
}

bool SerialRobot::Worker::event(QEvent* e) {
  if (e->type() != kEmergencyStopEvent) return QObject::event(e);
  status_.emergencyStopped = true;
  if (port_->isOpen()) {
    discardUnwritten();
    port_->clear(QSerialPort::Output);
    const qint64 taken = port_->write(dialect_->stopCommand());
    countWrite(taken);
    if (taken > 0) counters_.stopWasLast = true;
    port_->flush();
    ++counters_.commandsSent;
  }
  qCWarning(lcSerial) << "emergency stop";
  publish(false);
  return true;
}

bool SerialRobot::Worker::openPort(QString* error) {
  port_->setPortName(settings_.portName);
  port_->setBaudRate(settings_.baud);
  port_->setDataBits(QSerialPort::Data8);
  port_->setParity(QSerialPort::NoParity);
  port_->setStopBits(QSerialPort::OneStop);
  port_->setFlowControl(QSerialPort::NoFlowControl);
  if (!port_->open(QIODevice::ReadWrite)) {
    if (error) *error = Tr::tr("cannot open %1: %2").arg(settings_.portName, port_->errorString());
    return false;
  }
  dialect_->reset();
  counters_.portOpen = true;
  ++counters_.opens;
  counters_.bytesWrittenAtOpen = counters_.bytesWritten;
  counters_.bytesReadAtOpen = counters_.bytesRead;
  linkUp_ = false;
  badDataReported_ = false;
  implausibleReported_ = false;
  clampReported_ = false;
  watchdogReported_ = false;
  const double now = now_s(settings_);
  lastValidData_s_ = now;
  lastTravel_s_ = -1.0;
  write(dialect_->startSequence());
  qCInfo(lcSerial) << "opened" << settings_.portName << "at" << settings_.baud << "baud";
  return true;
}

bool SerialRobot::Worker::write(const QByteArray& bytes) {
  if (bytes.isEmpty() || !port_->isOpen()) return false;
  if (port_->bytesToWrite() > settings_.max_backlog_bytes) {
    ++counters_.droppedWrites;
    return false;
  }
  const qint64 taken = port_->write(bytes);
  countWrite(taken);
  ++counters_.commandsSent;
  return taken == bytes.size();
}

void SerialRobot::Worker::writeMotion(const QByteArray& bytes, bool isStop) {
  if (write(bytes)) counters_.stopWasLast = isStop;
}

bool SerialRobot::Worker::drainOutput(int timeout_ms) {
  const QDeadlineTimer deadline(timeout_ms);
  port_->flush();
  while (port_->bytesToWrite() > 0 && !deadline.hasExpired()) {
    if (!port_->waitForBytesWritten(int(std::max<qint64>(1, deadline.remainingTime())))) break;
  }
  return port_->bytesToWrite() == 0;
}

void SerialRobot::Worker::sendMotion(double now) {
  double v = 0.0, w = 0.0, at = -1e9;
  {
    QMutexLocker lock(&shared_->mutex);
    v = shared_->v_mps;
    w = shared_->w_dps;
    at = shared_->commandAt_s;
  }
  const bool fresh = now - at <= settings_.watchdog_ms / 1000.0;
  const bool wantsMotion = std::abs(v) > 0.0 || std::abs(w) > 0.0;
  if (!fresh && wantsMotion && !watchdogReported_) {
    watchdogReported_ = true;
    qCWarning(lcSerial) << "no command for" << settings_.watchdog_ms << "ms: stopping";
  }
  if (fresh) watchdogReported_ = false;
  if (fresh && wantsMotion && !held_ && !shared_->emergency && !status_.emergencyStopped) {
    QString clamped;
    const QByteArray bytes = dialect_->driveCommand(v, w, &clamped);
    if (!clamped.isEmpty() && !clampReported_) {
      clampReported_ = true;
      qCWarning(lcSerial).noquote() << clamped;
      QMetaObject::invokeMethod(
          robot_, [r = robot_, clamped] { emit r->limitApplied(clamped); }, Qt::QueuedConnection);
    }
    writeMotion(bytes, false);
  } else {
    writeMotion(dialect_->stopCommand(), true);
  }
}

void SerialRobot::Worker::onReadyRead() {
  const QByteArray bytes = port_->readAll();
  if (bytes.isEmpty()) return;
  counters_.bytesRead += bytes.size();
  const double now = now_s(settings_);
  std::vector<SerialEvent> events;
  dialect_->consume(bytes, now, &events);
  process(events, now);
  publishCounters();
}

void SerialRobot::Worker::onError(QSerialPort::SerialPortError e) {
  if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) return;
  if (e != QSerialPort::ResourceError && e != QSerialPort::ReadError &&
      e != QSerialPort::WriteError && e != QSerialPort::PermissionError)
    return;
  const QString reason = port_->errorString();
  QMetaObject::invokeMethod(
      this,
      [this, reason] {
        if (port_->isOpen())
          linkLost(Tr::tr("the serial link on %1 is gone: %2").arg(settings_.portName, reason));
      },
      Qt::QueuedConnection);
}

void SerialRobot::Worker::linkLost(const QString& message) {
  if (port_->isOpen()) {
    // Stop first, then close: the robot hears the dialect's stop sequence (before any stale
    // command in the backlog, which is dropped) whatever made the link look lost, and only then
    // does the port close. A stop that cannot go out (the cable is gone) is counted as such.
    port_->clearError();
    discardUnwritten();
    port_->clear(QSerialPort::Output);
    const bool taken = write(dialect_->linkLostSequence());
    counters_.stopWasLast = taken && drainOutput(kStopDrain_ms);
    discardUnwritten();
    port_->close();
  }
  counters_.portOpen = false;
  linkUp_ = false;
  status_.connected = false;
  held_ = true;
  lastAttempt_s_ = now_s(settings_);
  if (!lostReported_) {
    lostReported_ = true;
    latch(RobotFault::LinkLost, message, true);
  }
  publish(false);
}

void SerialRobot::Worker::countWrite(qint64 accepted) {
  if (accepted > 0) counters_.bytesWritten += accepted;
  publishCounters();
}

void SerialRobot::Worker::discardUnwritten() {
  counters_.bytesWritten -= port_->bytesToWrite();
  publishCounters();
}

}  // namespace retrace::hw::serial
