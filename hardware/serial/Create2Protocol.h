#pragma once

#include <QByteArray>
#include <cstdint>
#include <optional>
#include <vector>

#include "hardware/serial/SerialFrameParser.h"

/// The iRobot Create 2 Open Interface, byte by byte (no I/O): commands, the sensor stream frame and
/// the unit conversions. See docs/hardware.md and the OI specification.
namespace retrace::hw::serial::create2 {

enum Opcode : std::uint8_t {
  kStart = 128,
  kBaud = 129,
  kSafe = 131,
  kFull = 132,
  kDrive = 137,
  kDriveDirect = 145,
  kStream = 148,
  kPauseResumeStream = 150,
  kStopOi = 173,
};

/// Packet 35.
enum class OiMode : std::uint8_t { Off = 0, Passive = 1, Safe = 2, Full = 3 };

enum PacketId : std::uint8_t {
  kBumpsAndWheelDrops = 7,
  kOiMode = 35,
  kLeftEncoderCounts = 43,
  kRightEncoderCounts = 44,
};

/// Packet 7 bits.
enum BumpBits : std::uint8_t { kBumpRight = 1, kBumpLeft = 2, kDropRight = 4, kDropLeft = 8 };

constexpr int kMaxWheelSpeed_mmps = 500;
constexpr int kMaxRadius_mm = 2000;
constexpr double kWheelBase_m = 0.235;
constexpr double kCountsPerRev = 508.8;
constexpr double kWheelDiameter_m = 0.072;
constexpr int kDefaultBaud = 115200;
/// The sensor stream period of the robot.
constexpr int kStreamPeriod_ms = 15;

/// Wheel travel in metres for `counts` encoder counts (N * pi * 72 mm / 508.8).
double countsToMetres(int counts);
/// The signed difference between two raw cumulative readings, wrap-around included.
int countDelta(std::uint16_t previous, std::uint16_t current);

/// `[137][vel hi][vel lo][radius hi][radius lo]`, values clamped to the OI ranges (special radii
/// 0x8000, 0x7FFF, 0xFFFF and 0x0001 pass through).
QByteArray encodeDrive(int velocity_mmps, int radius_mm);
/// `[145][R hi][R lo][L hi][L lo]`: RIGHT wheel first, each clamped to +-500 mm/s.
QByteArray encodeDriveDirect(int right_mmps, int left_mmps);
/// `[148][n][ids...]`.
QByteArray encodeStream(const std::vector<std::uint8_t>& ids);
/// `[150][0|1]`.
QByteArray encodePauseResumeStream(bool resume);
/// The byte that makes the low 8 bits of the sum of `bytes` plus it zero.
std::uint8_t checksum(QByteArrayView bytes);

/// The packets this driver streams (7, 35, 43, 44), decoded.
struct Sensors {
  std::optional<std::uint8_t> bumpsAndDrops;
  std::optional<OiMode> mode;
  std::optional<std::uint16_t> leftCounts;
  std::optional<std::uint16_t> rightCounts;
};

/// The stream frame `[19][N][7][b][35][m][43][hi][lo][44][hi][lo][cs]` for `s`.
QByteArray encodeSensorFrame(std::uint8_t bumpsAndDrops, OiMode mode, std::uint16_t leftCounts,
                             std::uint16_t rightCounts);

/// Data bytes of a packet id, or -1 when this parser does not know it.
int packetSize(std::uint8_t id);

/// Splits a byte stream into checked sensor frames `[19][N][packets...][cs]` (N from 1 to 120,
/// the low 8 bits of the sum of every byte zero). Bytes before a header, frames with a bad
/// checksum and frames whose packet list does not add up are skipped; it then resynchronises on
/// the next header byte.
class StreamParser : public SerialFrameParser {
 public:
  StreamParser();
  std::vector<Sensors> feed(const QByteArray& bytes);
};

}  // namespace retrace::hw::serial::create2
