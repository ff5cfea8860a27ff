#pragma once

#include <QByteArray>
#include <QString>
#include <algorithm>
#include <cmath>
#include <vector>

#include "hardware/Robot.h"

namespace retrace::hw::serial {

/// Something a dialect read from the robot.
struct SerialEvent {
  enum class Kind {
    ValidData,    ///< a well-formed frame or reply arrived (the link is alive)
    WheelTravel,  ///< the wheels moved by left_m / right_m since the last reading
    Fault,        ///< a fault condition is present (bumper, wheel drop, mode lost, no reply)
    FaultGone,    ///< the condition of a Collision / WheelDrop fault is no longer present
    BadData,      ///< bytes that did not parse (garbage, bad checksum, unknown reply)
    Battery,      ///< battery_pct
    /// A well-formed reading of the encoders that implies a wheel faster than the robot can
    /// drive (left_m / right_m: the travel it claims); not integrated (see WheelTravelFilter).
    ImplausibleTravel,
  };
  Kind kind = Kind::ValidData;
  double left_m = 0.0;
  double right_m = 0.0;
  RobotFault fault = RobotFault::None;
  QString message;
  double battery_pct = -1.0;
};

/// One serial protocol as the driver's worker sees it: bytes to send and what received bytes
/// mean. No I/O: the worker writes what it returns and feeds it what it reads.
class SerialDialect {
 public:
  virtual ~SerialDialect() = default;
  virtual QString protocol() const = 0;
  virtual double wheelBase_m() const = 0;
  /// A new connection: forget partial frames and previous encoder readings.
  virtual void reset() = 0;
  /// Sent right after the port opens (mode changes, stream requests).
  virtual QByteArray startSequence() = 0;
  /// Sent after the operator clears a fault (e.g. back into Safe mode).
  virtual QByteArray resumeSequence() { return {}; }
  /// Sent before the port closes, after a stop.
  virtual QByteArray shutdownSequence() = 0;
  /// A motion command for left/right wheel speeds in m/s, clamped to the robot's limits; when it
  /// had to clamp, *clamped says how (translated, one line).
  virtual QByteArray driveCommand(double v_mps, double w_dps, QString* clamped) = 0;
  virtual QByteArray stopCommand() = 0;
  /// Written when the link is lost, before the port closes: what leaves the robot stopped and
  /// safe for as long as nobody talks to it. It ends with stopCommand(); a dialect whose protocol
  /// has a safe mode asks for it first.
  virtual QByteArray linkLostSequence() { return stopCommand(); }
  /// Sent at every repeat tick after the motion command (e.g. an encoder poll).
  virtual QByteArray pollCommand(double now_s) {
    (void)now_s;
    return {};
  }
  /// Decodes received bytes.
  virtual void consume(const QByteArray& bytes, double now_s, std::vector<SerialEvent>* events) = 0;
  /// Checks timeouts of pending replies.
  virtual void checkTimeouts(double now_s, std::vector<SerialEvent>* events) {
    (void)now_s;
    (void)events;
  }
};

/// Left and right wheel speeds of a differential drive for v and w (> 0 turns right).
inline void wheelSpeedsFromTwist(double v_mps, double w_dps, double wheelBase_m, double* left_mps,
                                 double* right_mps) {
  const double w_radps = w_dps * 3.14159265358979323846 / 180.0;
  *left_mps = v_mps + w_radps * wheelBase_m / 2.0;
  *right_mps = v_mps - w_radps * wheelBase_m / 2.0;
}

/// Scales both wheel speeds down so that neither exceeds max_mps (the path's curvature is kept).
/// True when it had to.
inline bool clampWheelSpeeds(double max_mps, double* left_mps, double* right_mps) {
  const double m = std::max(std::abs(*left_mps), std::abs(*right_mps));
  if (m <= max_mps || m <= 0.0) return false;
  *left_mps *= max_mps / m;
  *right_mps *= max_mps / m;
  return true;
}

/// Appends one BadData event when the parser's running count of bad checksums and skipped bytes
/// has grown since `*reported` (then updated), so corruption is reported as it accumulates, not
/// once per byte. Shared by the dialects whose frames carry checksums.
void reportBadData(int badChecksums, int skippedBytes, int* reported,
                   std::vector<SerialEvent>* events);

}  // namespace retrace::hw::serial
