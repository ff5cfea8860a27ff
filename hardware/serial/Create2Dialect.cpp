#include "hardware/serial/Create2Dialect.h"

#include <QCoreApplication>
#include <cmath>

namespace retrace::hw::serial {

using namespace create2;

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(Create2Robot)
};
constexpr int kFramesToEnterSafe = 70;  // about a second of stream
}  // namespace

void Create2Dialect::reset() {
  parser_.reset();
  travel_.reset();
  seenSafe_ = false;
  framesWithoutSafe_ = 0;
}

QByteArray Create2Dialect::startSequence() {
  QByteArray out;
  out.append(char(kStart));
  out.append(char(kSafe));
  out.append(encodeDriveDirect(0, 0));
  out.append(encodeStream({kBumpsAndWheelDrops, kOiMode, kLeftEncoderCounts, kRightEncoderCounts}));
  return out;
}

QByteArray Create2Dialect::resumeSequence() {
  seenSafe_ = false;
  framesWithoutSafe_ = 0;
  return QByteArray(1, char(kSafe));
}

QByteArray Create2Dialect::shutdownSequence() {
  QByteArray out = encodePauseResumeStream(false);
  out.append(char(kStopOi));
  return out;
}

QByteArray Create2Dialect::driveCommand(double v_mps, double w_dps, QString* clamped) {
  double left = 0.0, right = 0.0;
  wheelSpeedsFromTwist(v_mps, w_dps, kWheelBase_m, &left, &right);
  if (clampWheelSpeeds(kMaxWheelSpeed_mmps / 1000.0, &left, &right) && clamped) {
    *clamped = Tr::tr(
                   "create2: v=%1 m/s, w=%2 deg/s needs a wheel faster than %3 mm/s; both "
                   "wheels scaled down")
                   .arg(v_mps)
                   .arg(w_dps)
                   .arg(kMaxWheelSpeed_mmps);
  }
  return encodeDriveDirect(int(std::lround(right * 1000.0)), int(std::lround(left * 1000.0)));
}

QByteArray Create2Dialect::stopCommand() { return encodeDriveDirect(0, 0); }

QByteArray Create2Dialect::linkLostSequence() {
  // Safe mode (from Full, or back from Passive) puts the robot's own cliff and wheel-drop stops
  // in charge while nobody talks to it; then the stop, the last bytes it hears.
  QByteArray out(1, char(kSafe));
  out.append(stopCommand());
  return out;
}

void Create2Dialect::consume(const QByteArray& bytes, double now_s,
                             std::vector<SerialEvent>* events) {
  const std::vector<Sensors> frames = parser_.feed(bytes);
  reportBadData(parser_.badChecksums(), parser_.skippedBytes(), &reportedBad_, events);
  for (const Sensors& s : frames) {
    if (!s.bumpsAndDrops || !s.mode || !s.leftCounts || !s.rightCounts) continue;
    events->push_back({SerialEvent::Kind::ValidData});
    travel_.add(*s.leftCounts, *s.rightCounts, now_s, events);

    const std::uint8_t b = *s.bumpsAndDrops;
    if (b & (kDropLeft | kDropRight)) {
      SerialEvent f;
      f.kind = SerialEvent::Kind::Fault;
      f.fault = RobotFault::WheelDrop;
      f.message = (b & kDropLeft) && (b & kDropRight) ? Tr::tr("create2: both wheels dropped")
                  : (b & kDropLeft)                   ? Tr::tr("create2: left wheel dropped")
                                                      : Tr::tr("create2: right wheel dropped");
      events->push_back(f);
    }
    if (b & (kBumpLeft | kBumpRight)) {
      SerialEvent f;
      f.kind = SerialEvent::Kind::Fault;
      f.fault = RobotFault::Collision;
      f.message = (b & kBumpLeft) && (b & kBumpRight) ? Tr::tr("create2: front bumper pressed")
                  : (b & kBumpLeft)                   ? Tr::tr("create2: left bumper pressed")
                                                      : Tr::tr("create2: right bumper pressed");
      events->push_back(f);
    }
    const bool driving = *s.mode == OiMode::Safe || *s.mode == OiMode::Full;
    if (driving) {
      seenSafe_ = true;
      framesWithoutSafe_ = 0;
    } else if (seenSafe_) {
      SerialEvent f;
      f.kind = SerialEvent::Kind::Fault;
      f.fault = RobotFault::ModeLost;
      f.message = Tr::tr(
                      "create2: the robot left Safe mode (OI mode %1: cliff, wheel drop or "
                      "charger)")
                      .arg(int(*s.mode));
      events->push_back(f);
      seenSafe_ = false;
    } else if (++framesWithoutSafe_ == kFramesToEnterSafe) {
      SerialEvent f;
      f.kind = SerialEvent::Kind::Fault;
      f.fault = RobotFault::ModeLost;
      f.message =
          Tr::tr("create2: the robot does not enter Safe mode (OI mode %1)").arg(int(*s.mode));
      events->push_back(f);
    }
  }
}

}  // namespace retrace::hw::serial
