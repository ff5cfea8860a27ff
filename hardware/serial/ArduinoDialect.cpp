#include "hardware/serial/ArduinoDialect.h"

#include <QCoreApplication>
#include <cmath>

namespace retrace::hw::serial {

using namespace arduino;

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(ArduinoRobot)
};
constexpr size_t kMaxPending = 16;
}  // namespace

void ArduinoDialect::reset() {
  parser_.reset();
  pending_s_.clear();
  travel_.reset();
}

QByteArray ArduinoDialect::sent(QByteArray command) {
  if (pending_s_.size() < kMaxPending) pending_s_.push_back(now_s_);
  return command;
}

QByteArray ArduinoDialect::startSequence() { return sent(encodeMotorTargets(0, 0)); }

QByteArray ArduinoDialect::driveCommand(double v_mps, double w_dps, QString* clamped) {
  double left = 0.0, right = 0.0;
  wheelSpeedsFromTwist(v_mps, w_dps, base_.base_m, &left, &right);
  if (clampWheelSpeeds(base_.max_wheel_mps, &left, &right) && clamped) {
    *clamped = Tr::tr(
                   "arduino: v=%1 m/s, w=%2 deg/s needs a wheel faster than max_wheel_mps=%3; "
                   "both wheels scaled down")
                   .arg(v_mps)
                   .arg(w_dps)
                   .arg(base_.max_wheel_mps);
  }
  return sent(encodeMotorTargets(ticksPerFrame(left, base_.ticks_per_m, base_.pid_rate_hz),
                                 ticksPerFrame(right, base_.ticks_per_m, base_.pid_rate_hz)));
}

QByteArray ArduinoDialect::stopCommand() { return sent(encodeMotorTargets(0, 0)); }

QByteArray ArduinoDialect::pollCommand(double now_s) {
  now_s_ = now_s;
  return sent(encodeReadEncoders());
}

void ArduinoDialect::checkTimeouts(double now_s, std::vector<SerialEvent>* events) {
  now_s_ = now_s;
  if (!pending_s_.empty() && now_s - pending_s_.front() > base_.reply_timeout_ms / 1000.0) {
    SerialEvent e;
    e.kind = SerialEvent::Kind::BadData;
    e.message = Tr::tr("no reply within %1 ms").arg(base_.reply_timeout_ms);
    events->push_back(e);
    pending_s_.clear();
  }
}

void ArduinoDialect::consume(const QByteArray& bytes, double now_s,
                             std::vector<SerialEvent>* events) {
  now_s_ = now_s;
  for (const Reply& r : parser_.feed(bytes)) {
    // A bare number answers `b`, which the driver never sends: noise that happened to parse.
    if (r.kind == Reply::Kind::Garbage || r.kind == Reply::Kind::Number) {
      SerialEvent e;
      e.kind = SerialEvent::Kind::BadData;
      e.message = Tr::tr("unexpected reply '%1'").arg(QString::fromLatin1(r.text.left(32)));
      events->push_back(e);
      continue;
    }
    if (!pending_s_.empty()) pending_s_.pop_front();
    if (r.kind == Reply::Kind::Invalid) {
      SerialEvent e;
      e.kind = SerialEvent::Kind::BadData;
      e.message = Tr::tr("the firmware answered 'Invalid Command' (is it ros_arduino_bridge?)");
      events->push_back(e);
      continue;
    }
    events->push_back({SerialEvent::Kind::ValidData});
    if (r.kind != Reply::Kind::Encoders) continue;
    travel_.add(r.left, r.right, now_s, events);
  }
}

}  // namespace retrace::hw::serial
