#pragma once

#include <QByteArray>
#include <QString>
#include <vector>

/// The ros_arduino_bridge ASCII protocol (no I/O): a letter and space-separated arguments ending
/// in CR; replies end in CR LF.
namespace retrace::hw::serial::arduino {

constexpr int kDefaultBaud = 57600;
constexpr double kDefaultPidRate_hz = 30.0;
/// The firmware stops the motors when no `m` came for this long.
constexpr int kFirmwareAutoStop_ms = 2000;

/// Encoder ticks per PID frame for a wheel speed (rounded to the nearest tick).
int ticksPerFrame(double wheel_mps, double ticksPerMetre, double pidRate_hz);
/// The wheel speed a target of `ticks` per PID frame makes.
double wheelSpeed_mps(int ticks, double ticksPerMetre, double pidRate_hz);

/// `m <left> <right>\r`.
QByteArray encodeMotorTargets(int leftTicksPerFrame, int rightTicksPerFrame);
/// `e\r`.
QByteArray encodeReadEncoders();
/// `r\r`.
QByteArray encodeResetEncoders();

struct Reply {
  enum class Kind { Ok, Encoders, Invalid, Number, Garbage };
  Kind kind = Kind::Garbage;
  long long left = 0;   ///< Encoders; Number: the value
  long long right = 0;  ///< Encoders
  QByteArray text;      ///< the line without CR LF
};

/// Splits replies at LF (a CR before it is dropped) and classifies them. Lines longer than
/// 64 bytes are dropped as garbage.
class ReplyParser {
 public:
  std::vector<Reply> feed(const QByteArray& bytes);
  void reset() { line_.clear(); }
  /// Bytes held back waiting for the rest of a frame; bounded by the longest frame.
  qsizetype bufferedBytes() const { return line_.size(); }

 private:
  QByteArray line_;
  bool overlong_ = false;
};

/// A command line the firmware received (for the emulator): letter and integer arguments.
struct CommandLine {
  char letter = 0;
  std::vector<long long> args;
  bool wellFormed = false;
};
/// Splits what the firmware receives at CR.
class CommandParser {
 public:
  std::vector<CommandLine> feed(const QByteArray& bytes);

 private:
  QByteArray line_;
};

}  // namespace retrace::hw::serial::arduino
