#pragma once

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <memory>
#include <random>

#include "core/Pose.h"

class QSocketNotifier;
class QTimer;

namespace retrace {
class Clock;
}

namespace retrace::hw::serial {

/// Failures a firmware emulator can be switched into.
enum class EmulatorFault {
  Silence,      ///< sends nothing (commands are still obeyed)
  Garbage,      ///< bursts of random bytes before one write in three
  BadChecksum,  ///< every frame's checksum is wrong
  Bump,         ///< the bumper is pressed
  WheelDrop,    ///< a wheel is dropped (the Create 2 also falls back to Passive)
  // Corrupted links: each replaces every write (frame or reply) of the firmware, so nothing valid
  // arrives while it is on (commands are still obeyed).
  Noise,            ///< random bytes of the same length
  Truncated,        ///< the first half of the write only
  HeaderOnly,       ///< the protocol's header bytes only (Create 2 `19`, Kobuki `AA 55`)
  OversizedLength,  ///< a frame whose length field is beyond any real frame
  Flood,            ///< 40 kB of random bytes (about 2 MB/s at the Create 2's stream rate)
  /// Every tenth encoder reading is off by far more than the wheels can travel between two
  /// readings, in a frame that is otherwise valid (checksums included).
  EncoderJump,
};

struct EmulatorSettings {
  double wheel_base_m = 0.235;
  int tick_period_ms = 5;  ///< integration step of the simulated base
  Pose2D start;
  std::uint64_t seed = 1;  ///< garbage bytes
};

/// A robot's firmware on the master side of a pseudo-terminal: the driver opens slavePath() as
/// its serial port. The base moves with hardware/sim/Kinematics at the wheel speeds the commands
/// set, and encoders count the wheels' travel. By default time is the wall clock, integrated
/// every tick; with setClock() it is that clock, and the owner calls step() after moving it (no
/// timer runs), so that a test drives the firmware in simulated time. A subclass speaks the
/// protocol. unplug() closes the pty (the port vanishes); plugIn() opens a
/// new one, re-pointing linkPath() when one is set.
class FirmwareEmulator : public QObject {
  Q_OBJECT

 public:
  ~FirmwareEmulator() override;

  /// Drives the firmware from `clock` instead of the wall clock; call before start(). The clock
  /// must outlive the emulator.
  void setClock(const Clock* clock) { externalClock_ = clock; }
  /// Opens the pty and starts the firmware; false with *error on failure.
  bool start(QString* error);
  /// Integrates the motion up to now and sends what is due (stream frames). With the wall clock a
  /// timer does this every tick_period_ms; with setClock() the owner calls it.
  void step() { tick(); }
  /// The /dev/pts/N path of the current pty (empty while unplugged).
  QString slavePath() const { return slavePath_; }
  /// A stable path (a symlink to the slave) that survives unplug/plugIn; set before start().
  void setLinkPath(const QString& path) { linkPath_ = path; }
  QString linkPath() const { return linkPath_; }
  void unplug();
  bool plugIn(QString* error);
  bool pluggedIn() const { return master_ >= 0; }

  void setFault(EmulatorFault fault, bool on);
  bool fault(EmulatorFault fault) const { return (faults_ & (1u << unsigned(fault))) != 0; }

  Pose2D truth() const { return truth_; }
  void setTruth(const Pose2D& pose) { truth_ = pose; }
  double leftWheel_mps() const { return left_mps_; }
  double rightWheel_mps() const { return right_mps_; }
  /// Total wheel travel (signed), metres.
  double leftTravel_m() const { return leftTravel_m_; }
  double rightTravel_m() const { return rightTravel_m_; }
  /// Time the emulator has run, seconds.
  double time_s() const { return t_s_; }
  /// Bytes received from the driver since start.
  long long bytesReceived() const { return received_; }
  /// Bytes written to the driver since start (garbage included; what a full pty dropped not).
  long long bytesSent() const { return sent_; }
  /// The last bytes received from the driver (at most kReceivedTailBytes), oldest first: what
  /// the robot heard last.
  QByteArray receivedTail() const { return receivedTail_; }
  static constexpr qsizetype kReceivedTailBytes = 4096;
  /// Reads what the driver wrote and is waiting in the pty now, without the event loop (after the
  /// driver's process ended, say).
  void drain() { readMaster(); }
  /// Brings the integration up to now (also done every tick).
  void advance();

 signals:
  /// The wheel speeds changed because of a command (or the firmware's own stop).
  void wheelSpeedsChanged(double left_mps, double right_mps);

 protected:
  FirmwareEmulator(EmulatorSettings settings, QObject* parent);
  /// Bytes the driver wrote.
  virtual void onReceived(const QByteArray& bytes) = 0;
  /// Called every tick after the motion is integrated (stream frames from here).
  virtual void onTick() = 0;
  /// A new pty: forget protocol state (modes, streams).
  virtual void onPlugIn() {}
  /// The protocol's frame header (for HeaderOnly); empty when it has none.
  virtual QByteArray headerBytes() const = 0;
  /// `frame` with a length field beyond any real frame's, otherwise consistent (checksum
  /// included), for OversizedLength.
  virtual QByteArray oversized(const QByteArray& frame) const = 0;
  /// While EncoderJump is on: true for every tenth encoder reading, which the subclass then
  /// corrupts by far more than the wheels can travel.
  bool encoderJumpDue();
  /// Writes to the driver (nothing while Silence; random bytes are mixed in while Garbage).
  void send(const QByteArray& bytes);
  void setWheelSpeeds(double left_mps, double right_mps);
  std::mt19937_64& random() { return random_; }
  const EmulatorSettings& settings() const { return settings_; }

 private:
  void readMaster();
  void tick();

  EmulatorSettings settings_;
  int master_ = -1;
  int slave_ = -1;
  QString slavePath_;
  QString linkPath_;
  QSocketNotifier* notifier_ = nullptr;
  QTimer* timer_ = nullptr;
  QElapsedTimer clock_;
  const Clock* externalClock_ = nullptr;
  double t_s_ = 0.0;
  unsigned faults_ = 0;
  Pose2D truth_;
  double left_mps_ = 0.0;
  double right_mps_ = 0.0;
  double leftTravel_m_ = 0.0;
  double rightTravel_m_ = 0.0;
  long long received_ = 0;
  long long sent_ = 0;
  QByteArray receivedTail_;
  int encoderReadings_ = 0;
  std::mt19937_64 random_;
};

/// The emulator for a protocol name ("create2", "kobuki", "arduino"); null when unknown.
/// Arduino uses ticks_per_m 1000, base_m 0.3 and pid_rate_hz 30 unless given.
std::unique_ptr<FirmwareEmulator> makeFirmwareEmulator(const QString& protocol, const Pose2D& start,
                                                       QObject* parent = nullptr);

}  // namespace retrace::hw::serial
