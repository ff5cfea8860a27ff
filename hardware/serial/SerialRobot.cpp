#include "hardware/serial/SerialRobot.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QEvent>
#include <QMutex>
#include <QMutexLocker>
#include <QSerialPort>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>

#include "core/Clock.h"
#include "hardware/Logging.h"
#include "hardware/serial/SerialDialect.h"
#include "hardware/sim/Kinematics.h"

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

double now_s(const SerialRobotSettings& settings) {
  return settings.clock ? settings.clock->now_s() : steadyNow_s();
}

const QEvent::Type kEmergencyStopEvent = QEvent::Type(QEvent::registerEventType());
/// How long a stop before a close may take to go out (a full buffer, a slow robot).
constexpr int kStopDrain_ms = 200;
}  // namespace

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

  bool start(QString* error) {
    startedAt_s_ = now_s(settings_);
    if (!openPort(error)) return false;
    if (!settings_.clock) timer_->start(settings_.repeat_period_ms);
    return true;
  }

  void tick() {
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

  void shutdown() {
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

  void sendMotionNow() {
    shared_->sendPending = false;
    if (port_->isOpen()) sendMotion(now_s(settings_));
  }

  void clearFault(bool clearEmergency) {
    if (clearEmergency) status_.emergencyStopped = false;
    if (status_.fault == RobotFault::LinkLost && !linkUp_) {
      qCInfo(lcSerial) << "the link is still down; the fault stays";
      publish(false);
      return;
    }
    if (status_.fault != RobotFault::None) {
      qCInfo(lcSerial) << "operator cleared" << status_.faultMessage;
      status_.fault = RobotFault::None;
      status_.faultMessage.clear();
      held_ = false;
      if (port_->isOpen()) write(dialect_->resumeSequence());
    }
    publish(false);
  }

  bool event(QEvent* e) override {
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

 private:
  bool openPort(QString* error) {
    port_->setPortName(settings_.portName);
    port_->setBaudRate(settings_.baud);
    port_->setDataBits(QSerialPort::Data8);
    port_->setParity(QSerialPort::NoParity);
    port_->setStopBits(QSerialPort::OneStop);
    port_->setFlowControl(QSerialPort::NoFlowControl);
    if (!port_->open(QIODevice::ReadWrite)) {
      if (error)
        *error = Tr::tr("cannot open %1: %2").arg(settings_.portName, port_->errorString());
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

  /// Queues bytes on the port; false when they were dropped (backlog full, port closed).
  bool write(const QByteArray& bytes) {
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

  /// A motion command: remembers whether the last one the port took was a stop.
  void writeMotion(const QByteArray& bytes, bool isStop) {
    if (write(bytes)) counters_.stopWasLast = isStop;
  }

  /// Writes out what the port holds, for at most timeout_ms; true when nothing is left.
  bool drainOutput(int timeout_ms) {
    const QDeadlineTimer deadline(timeout_ms);
    port_->flush();
    while (port_->bytesToWrite() > 0 && !deadline.hasExpired()) {
      if (!port_->waitForBytesWritten(int(std::max<qint64>(1, deadline.remainingTime())))) break;
    }
    return port_->bytesToWrite() == 0;
  }

  void sendMotion(double now) {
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

  void onReadyRead() {
    const QByteArray bytes = port_->readAll();
    if (bytes.isEmpty()) return;
    counters_.bytesRead += bytes.size();
    const double now = now_s(settings_);
    std::vector<SerialEvent> events;
    dialect_->consume(bytes, now, &events);
    process(events, now);
    publishCounters();
  }

  void onError(QSerialPort::SerialPortError e) {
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

  void linkLost(const QString& message) {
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

  void latch(RobotFault fault, const QString& message, bool override) {
    if (status_.fault != RobotFault::None && !override) return;
    status_.fault = fault;
    status_.faultMessage = message;
    held_ = true;
    if (port_->isOpen()) {
      discardUnwritten();
      port_->clear(QSerialPort::Output);
      writeMotion(dialect_->stopCommand(), true);
    }
    qCWarning(lcSerial).noquote() << message;
    QMetaObject::invokeMethod(
        robot_, [r = robot_, fault, message] { emit r->faultRaised(fault, message); },
        Qt::QueuedConnection);
  }

  void process(const std::vector<SerialEvent>& events, double now) {
    bool moved = false;
    for (const SerialEvent& e : events) {
      switch (e.kind) {
        case SerialEvent::Kind::ValidData:
          ++counters_.validFrames;
          lastValidData_s_ = now;
          if (!linkUp_) {
            linkUp_ = true;
            status_.connected = true;
            if (lostReported_) {
              lostReported_ = false;
              status_.faultMessage =
                  Tr::tr("the robot on %1 answers again; stopped until the operator resumes")
                      .arg(settings_.portName);
              qCInfo(lcSerial).noquote() << status_.faultMessage;
            }
          }
          break;
        case SerialEvent::Kind::WheelTravel: {
          const double ds = (e.left_m + e.right_m) / 2.0;
          const double dh_deg =
              (e.left_m - e.right_m) / dialect_->wheelBase_m() * 180.0 / std::numbers::pi;
          odometry_.pose = sim::integrateArc(odometry_.pose, ds, dh_deg);
          odometry_.pose.heading_deg = wrapDeg(odometry_.pose.heading_deg);
          if (lastTravel_s_ > 0 && now > lastTravel_s_) {
            odometry_.v_mps = ds / (now - lastTravel_s_);
            odometry_.w_dps = dh_deg / (now - lastTravel_s_);
          }
          lastTravel_s_ = now;
          odometry_.t_s = now - startedAt_s_;
          moved = true;
          break;
        }
        case SerialEvent::Kind::Fault:
          latch(e.fault, e.message, false);
          break;
        case SerialEvent::Kind::FaultGone:
          break;
        case SerialEvent::Kind::BadData:
          ++counters_.badData;
          if (!badDataReported_) {
            badDataReported_ = true;
            qCWarning(lcSerial).noquote()
                << Tr::tr(
                       "bad data from the robot on %1 (%2); skipped, reported once per connection")
                       .arg(settings_.portName, e.message);
          }
          break;
        case SerialEvent::Kind::Battery:
          status_.battery_pct = e.battery_pct;
          break;
        case SerialEvent::Kind::ImplausibleTravel:
          ++counters_.implausibleReadings;
          if (!implausibleReported_) {
            implausibleReported_ = true;
            qCWarning(lcSerial).noquote()
                << Tr::tr("robot on %1: %2 (reported once per connection)")
                       .arg(settings_.portName, e.message);
          }
          break;
      }
    }
    if (!events.empty()) publish(moved);
  }

  /// Bytes the port took to write out (they leave as the port can send them).
  void countWrite(qint64 accepted) {
    if (accepted > 0) counters_.bytesWritten += accepted;
    publishCounters();
  }

  /// The port's unsent bytes are about to be dropped (clear or close): they never go out.
  void discardUnwritten() {
    counters_.bytesWritten -= port_->bytesToWrite();
    publishCounters();
  }

  void publishCounters() {
    {
      QMutexLocker lock(&shared_->mutex);
      shared_->counters = counters_;
    }
    if (settings_.clock) {
      QMetaObject::invokeMethod(
          robot_, [r = robot_] { emit r->bytesExchanged(); }, Qt::QueuedConnection);
    }
  }

  void publish(bool moved) {
    bool statusChanged = false;
    {
      QMutexLocker lock(&shared_->mutex);
      if (moved) shared_->odometry = odometry_;
      const RobotStatus& old = shared_->status;
      statusChanged = old.connected != status_.connected || old.fault != status_.fault ||
                      old.faultMessage != status_.faultMessage ||
                      old.emergencyStopped != status_.emergencyStopped ||
                      old.battery_pct != status_.battery_pct;
      shared_->status = status_;
      shared_->counters = counters_;
    }
    if (moved) {
      QMetaObject::invokeMethod(
          robot_, [r = robot_, o = odometry_] { emit r->odometryChanged(o); },
          Qt::QueuedConnection);
    }
    if (statusChanged) {
      QMetaObject::invokeMethod(
          robot_, [r = robot_, s = status_] { emit r->statusChanged(s); }, Qt::QueuedConnection);
    }
  }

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

SerialRobot::SerialRobot(std::unique_ptr<SerialDialect> dialect, SerialRobotSettings settings,
                         QObject* parent)
    : Robot(parent), settings_(std::move(settings)), shared_(std::make_shared<Shared>()) {
  shared_->status.protocol = dialect->protocol();
  thread_ = new QThread(this);
  thread_->setObjectName(QStringLiteral("serial:") + settings_.portName);
  worker_ = new Worker(std::move(dialect), settings_, shared_, this);
  worker_->moveToThread(thread_);
  connect(thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_->start();
}

SerialRobot::~SerialRobot() {
  close();
  thread_->quit();
  if (!thread_->wait(5000)) qCCritical(lcSerial) << "the serial worker did not finish";
}

bool SerialRobot::open(QString* error) {
  if (open_) return true;
  bool ok = false;
  QString message;
  QMetaObject::invokeMethod(
      worker_, [&] { ok = worker_->start(&message); }, Qt::BlockingQueuedConnection);
  if (!ok) {
    if (error) *error = message;
    return false;
  }
  open_ = true;
  return true;
}

void SerialRobot::close() {
  if (!open_) return;
  open_ = false;
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->shutdown(); }, Qt::BlockingQueuedConnection);
}

void SerialRobot::command(double v_mps, double w_dps) {
  if (!std::isfinite(v_mps) || !std::isfinite(w_dps)) {
    v_mps = 0.0;
    w_dps = 0.0;
  }
  {
    QMutexLocker lock(&shared_->mutex);
    shared_->v_mps = v_mps;
    shared_->w_dps = w_dps;
    shared_->commandAt_s = now_s(settings_);
  }
  if (open_ && !shared_->sendPending.exchange(true)) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->sendMotionNow(); }, Qt::QueuedConnection);
  }
}

void SerialRobot::step() {
  if (!open_) return;
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->tick(); }, Qt::BlockingQueuedConnection);
}

void SerialRobot::emergencyStop() {
  shared_->emergency = true;
  {
    QMutexLocker lock(&shared_->mutex);
    shared_->v_mps = 0.0;
    shared_->w_dps = 0.0;
    shared_->status.emergencyStopped = true;
  }
  QCoreApplication::postEvent(worker_, new QEvent(kEmergencyStopEvent), Qt::HighEventPriority);
}

void SerialRobot::clearEmergencyStop() {
  shared_->emergency = false;
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->clearFault(true); }, Qt::QueuedConnection);
}

void SerialRobot::clearFault() {
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->clearFault(false); }, Qt::QueuedConnection);
}

OdometrySample SerialRobot::odometry() const {
  QMutexLocker lock(&shared_->mutex);
  return shared_->odometry;
}

RobotStatus SerialRobot::status() const {
  QMutexLocker lock(&shared_->mutex);
  return shared_->status;
}

SerialCounters SerialRobot::counters() const {
  QMutexLocker lock(&shared_->mutex);
  return shared_->counters;
}

}  // namespace retrace::hw::serial
