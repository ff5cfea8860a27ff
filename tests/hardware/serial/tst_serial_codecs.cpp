// Byte-exact encoding and decoding of the Create 2, Kobuki and ros_arduino_bridge protocols.
#include <QTest>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "hardware/serial/ArduinoDialect.h"
#include "hardware/serial/ArduinoProtocol.h"
#include "hardware/serial/Create2Dialect.h"
#include "hardware/serial/Create2Protocol.h"
#include "hardware/serial/KobukiDialect.h"
#include "hardware/serial/KobukiProtocol.h"
#include "hardware/serial/SerialFrameParser.h"
#include "tests/hardware/serial/SerialDialects.h"

using namespace retrace::hw::serial;

namespace {
QByteArray bytes(std::initializer_list<int> values) {
  QByteArray out;
  for (int v : values) out.append(char(v));
  return out;
}
QByteArray create2Frame(int bumps, int mode, int left, int right) {
  return create2::encodeSensorFrame(std::uint8_t(bumps), create2::OiMode(mode), std::uint16_t(left),
                                    std::uint16_t(right));
}
/// A reading of both encoders at `counts`, as the robot of `protocol` sends it.
QByteArray encoderReading(const QString& protocol, qlonglong counts) {
  if (protocol == "create2") return create2Frame(0, 2, int(counts), int(counts));
  if (protocol == "kobuki") {
    kobuki::BasicSensors s;
    s.leftEncoder = s.rightEncoder = std::uint16_t(counts);
    return kobuki::frame(kobuki::encodeBasicSensorPayload(s));
  }
  return QByteArray::number(counts) + ' ' + QByteArray::number(counts) + "\r\n";
}
double metresPerCount(const QString& protocol) {
  if (protocol == "create2") return create2::countsToMetres(1);
  if (protocol == "kobuki") return kobuki::ticksToMetres(1);
  return 1.0 / 1000.0;
}
QByteArray kobukiFrame(std::uint16_t left, std::uint16_t right, std::uint8_t bumper = 0) {
  kobuki::BasicSensors s;
  s.leftEncoder = left;
  s.rightEncoder = right;
  s.bumper = bumper;
  s.battery_dV = 152;
  return kobuki::frame(kobuki::encodeBasicSensorPayload(s));
}
/// A made-up format for the shared frame parser: `AA 55 len payload 00`, lengths 1 to 3.
bool endsInZero(QByteArrayView frame) { return frame.back() == 0; }
const SerialFrameFormat kTestFormat{QByteArrayView("\xAA\x55", 2), 1, 3, &endsInZero};
}  // namespace

class TestSerialCodecs : public QObject {
  Q_OBJECT

 private slots:
  void create2Commands_data();
  void create2Commands();
  void create2SpecChecksumExample();
  void create2Frames_data();
  void create2Frames();
  void create2Units();
  void create2DialectClampsAndSaysSo();
  void kobukiBaseControl_data();
  void kobukiBaseControl();
  void kobukiFirmwareInverse();
  void kobukiFrames_data();
  void kobukiFrames();
  void kobukiUnits();
  void frameParserSkipsBadFramesByTheirHeader();
  void arduinoCommands();
  void arduinoReplies();
  void arduinoDialectOdometry();
  void implausibleEncoderReadingsAreNotTravel_data();
  void implausibleEncoderReadingsAreNotTravel();
};

void TestSerialCodecs::create2Commands_data() {
  QTest::addColumn<QByteArray>("encoded");
  QTest::addColumn<QByteArray>("expected");
  QTest::newRow("spec: drive -200 mm/s radius 500")
      << create2::encodeDrive(-200, 500) << bytes({137, 255, 56, 1, 244});
  QTest::newRow("drive direct stop")
      << create2::encodeDriveDirect(0, 0) << bytes({145, 0, 0, 0, 0});
  QTest::newRow("drive direct right first")
      << create2::encodeDriveDirect(100, -100) << bytes({145, 0, 100, 255, 156});
  QTest::newRow("drive direct clamps")
      << create2::encodeDriveDirect(900, -700) << bytes({145, 1, 244, 254, 12});
  QTest::newRow("stream 7 43 44") << create2::encodeStream({7, 43, 44})
                                  << bytes({148, 3, 7, 43, 44});
  QTest::newRow("pause stream") << create2::encodePauseResumeStream(false) << bytes({150, 0});
  Create2Dialect d;
  QString clamped;
  QTest::newRow("dialect 0.2 m/s straight")
      << d.driveCommand(0.2, 0.0, &clamped) << bytes({145, 0, 200, 0, 200});
  // 90 deg/s to the right: the left wheel runs forward at pi/2 * 0.1175 m/s = 184.6 mm/s.
  QTest::newRow("dialect spin right")
      << d.driveCommand(0.0, 90.0, &clamped) << bytes({145, 255, 71, 0, 185});
  QTest::newRow("dialect start") << d.startSequence()
                                 << bytes({128, 131, 145, 0, 0, 0, 0, 148, 4, 7, 35, 43, 44});
  QTest::newRow("dialect shutdown") << d.shutdownSequence() << bytes({150, 0, 173});
}

void TestSerialCodecs::create2Commands() {
  QFETCH(QByteArray, encoded);
  QFETCH(QByteArray, expected);
  QCOMPARE(encoded.toHex(' '), expected.toHex(' '));
}

void TestSerialCodecs::create2SpecChecksumExample() {
  const QByteArray example = bytes({19, 5, 29, 2, 25, 13, 0, 163});
  QCOMPARE(int(create2::checksum(example.left(7))), 163);
  create2::StreamParser parser;
  QCOMPARE(parser.feed(example).size(), size_t(1));
  QCOMPARE(parser.badChecksums(), 0);
  // 11-byte frames for `148 3 7 43 44`.
  QByteArray frame = bytes({19, 8, 7, 0, 43, 1, 2, 44, 3, 4});
  frame.append(char(create2::checksum(frame)));
  QCOMPARE(frame.size(), 11);
  const auto frames = parser.feed(frame);
  QCOMPARE(frames.size(), size_t(1));
  QCOMPARE(int(*frames[0].leftCounts), 0x0102);
  QCOMPARE(int(*frames[0].rightCounts), 0x0304);
}

void TestSerialCodecs::create2Frames_data() {
  QTest::addColumn<QList<QByteArray>>("reads");
  QTest::addColumn<int>("frames");
  QTest::addColumn<int>("badChecksums");
  const QByteArray a = create2Frame(0, 2, 1000, 2000);
  const QByteArray b = create2Frame(2, 2, 1010, 2020);
  QByteArray corrupt = a;
  corrupt[5] = char(corrupt[5] ^ 1);
  QList<QByteArray> split;
  for (char c : a + b) split.append(QByteArray(1, c));
  QTest::newRow("valid") << QList<QByteArray>{a} << 1 << 0;
  QTest::newRow("corrupted checksum") << QList<QByteArray>{corrupt} << 0 << 1;
  QTest::newRow("corrupted then valid") << QList<QByteArray>{corrupt + a} << 1 << 1;
  QTest::newRow("split byte by byte") << split << 2 << 0;
  QTest::newRow("split in the header")
      << QList<QByteArray>{a.left(1), a.mid(1, 5), a.mid(6)} << 1 << 0;
  QTest::newRow("several in one read") << QList<QByteArray>{a + b + a} << 3 << 0;
  QTest::newRow("garbage with fake headers before")
      << QList<QByteArray>{bytes({0, 19, 19, 200, 7, 19, 10, 1, 2, 3}) + a} << 1 << -1;
}

void TestSerialCodecs::create2Frames() {
  QFETCH(QList<QByteArray>, reads);
  QFETCH(int, frames);
  QFETCH(int, badChecksums);
  create2::StreamParser parser;
  int got = 0;
  for (const QByteArray& r : reads) {
    for (const auto& s : parser.feed(r)) {
      ++got;
      QVERIFY(s.bumpsAndDrops && s.mode && s.leftCounts && s.rightCounts);
      QCOMPARE(int(*s.mode), 2);
      QVERIFY(*s.leftCounts == 1000 || *s.leftCounts == 1010);
    }
  }
  QCOMPARE(got, frames);
  if (badChecksums >= 0) QCOMPARE(parser.badChecksums(), badChecksums);
}

void TestSerialCodecs::create2Units() {
  QCOMPARE(create2::countsToMetres(1), std::numbers::pi * 0.072 / 508.8);
  // 508.8 counts per revolution: 5088 counts are ten revolutions of the 72 mm wheel.
  QVERIFY(std::abs(create2::countsToMetres(5088) - 10 * std::numbers::pi * 0.072) < 1e-12);
  QCOMPARE(create2::countDelta(65530, 4), 10);
  QCOMPARE(create2::countDelta(4, 65530), -10);
  QCOMPARE(create2::countDelta(100, 350), 250);
}

void TestSerialCodecs::create2DialectClampsAndSaysSo() {
  Create2Dialect d;
  QString clamped;
  QCOMPARE(d.driveCommand(0.3, 0.0, &clamped).toHex(' '), bytes({145, 1, 44, 1, 44}).toHex(' '));
  QVERIFY(clamped.isEmpty());
  // 1 m/s with a turn: scaled so the faster wheel runs at 500 mm/s, the curvature kept.
  const QByteArray out = d.driveCommand(1.0, 20.0, &clamped);
  QVERIFY(clamped.contains("500 mm/s"));
  const int right = std::int16_t((std::uint8_t(out[1]) << 8) | std::uint8_t(out[2]));
  const int left = std::int16_t((std::uint8_t(out[3]) << 8) | std::uint8_t(out[4]));
  QCOMPARE(left, 500);
  const double wr = 20.0 * std::numbers::pi / 180.0 * 0.235 / 2.0;
  QCOMPARE(right, int(std::lround(500.0 * (1.0 - wr) / (1.0 + wr))));
}

void TestSerialCodecs::kobukiBaseControl_data() {
  QTest::addColumn<double>("v_mps");
  QTest::addColumn<double>("w_dps");
  QTest::addColumn<QByteArray>("expected");
  QTest::newRow("spec: 100 mm/s straight")
      << 0.1 << 0.0 << bytes({0xAA, 0x55, 0x06, 0x01, 0x04, 0x64, 0x00, 0x00, 0x00, 0x67});
  // Spin left at 90 deg/s: radius 1, speed = w*b/2 = pi/2 * 115 mm = 180.6 -> 181 (0x00B5).
  {
    QByteArray e = bytes({0xAA, 0x55, 0x06, 0x01, 0x04, 0xB5, 0x00, 0x01, 0x00});
    e.append(char(kobuki::checksum(e.mid(2))));
    QTest::newRow("spin left") << 0.0 << -90.0 << e;
  }
  // Arc: 0.1 m/s turning left at 0.5 rad/s: R = 200 mm, speed = (200 + 115) * 0.5 = 157.5 -> 158.
  {
    QByteArray e = bytes({0xAA, 0x55, 0x06, 0x01, 0x04, 158, 0x00, 200, 0x00});
    e.append(char(kobuki::checksum(e.mid(2))));
    QTest::newRow("arc left") << 0.1 << -0.5 * 180.0 / std::numbers::pi << e;
  }
  // The same arc to the right: R = -200, speed = (-200 - 115) * -0.5 = 157.5 -> 158.
  {
    QByteArray e = bytes({0xAA, 0x55, 0x06, 0x01, 0x04, 158, 0x00, 0x38, 0xFF});
    e.append(char(kobuki::checksum(e.mid(2))));
    QTest::newRow("arc right") << 0.1 << 0.5 * 180.0 / std::numbers::pi << e;
  }
  QTest::newRow("stop") << 0.0 << 0.0 << bytes({0xAA, 0x55, 0x06, 0x01, 0x04, 0, 0, 0, 0, 0x03});
}

void TestSerialCodecs::kobukiBaseControl() {
  QFETCH(double, v_mps);
  QFETCH(double, w_dps);
  QFETCH(QByteArray, expected);
  QCOMPARE(kobuki::encodeBaseControl(kobuki::baseControlFromTwist(v_mps, w_dps)).toHex(' '),
           expected.toHex(' '));
  KobukiDialect d;
  QString clamped;
  QCOMPARE(d.driveCommand(v_mps, w_dps, &clamped).toHex(' '), expected.toHex(' '));
  QVERIFY(clamped.isEmpty());
}

void TestSerialCodecs::kobukiFirmwareInverse() {
  double left = 0, right = 0;
  kobuki::wheelSpeedsFromBaseControl({158, 200}, 0.23, &left, &right);
  QVERIFY(std::abs(right - 0.158) < 1e-12);  // the outer wheel runs at `speed`
  QVERIFY(std::abs(left - 0.158 * 0.085 / 0.315) < 1e-12);
  kobuki::wheelSpeedsFromBaseControl({181, 1}, 0.23, &left, &right);
  QCOMPARE(left, -0.181);
  QCOMPARE(right, 0.181);
  KobukiDialect d;
  QString clamped;
  d.driveCommand(2.0, 0.0, &clamped);
  QVERIFY(clamped.contains("700 mm/s"));
}

void TestSerialCodecs::kobukiFrames_data() {
  QTest::addColumn<QList<QByteArray>>("reads");
  QTest::addColumn<int>("frames");
  QTest::addColumn<int>("badChecksums");
  const QByteArray a = kobukiFrame(100, 200);
  const QByteArray b = kobukiFrame(65535, 3, kobuki::kBumperLeft);
  QByteArray corrupt = a;
  corrupt[10] = char(corrupt[10] ^ 0x10);
  QList<QByteArray> split;
  for (char c : a + b) split.append(QByteArray(1, c));
  // A frame with another sub-payload (id 0x04, length 2) before the basic sensor data.
  QByteArray other = bytes({0x04, 0x02, 0x11, 0x22});
  kobuki::BasicSensors s;
  s.leftEncoder = 100;
  const QByteArray mixed = kobuki::frame(other + kobuki::encodeBasicSensorPayload(s));
  QTest::newRow("valid") << QList<QByteArray>{a} << 1 << 0;
  QTest::newRow("corrupted checksum") << QList<QByteArray>{corrupt} << 0 << 1;
  QTest::newRow("corrupted then valid") << QList<QByteArray>{corrupt + b} << 1 << 1;
  QTest::newRow("split byte by byte") << split << 2 << 0;
  QTest::newRow("several in one read") << QList<QByteArray>{a + b + a} << 3 << 0;
  QTest::newRow("garbage before") << QList<QByteArray>{bytes({0x55, 0xAA, 0x01, 0xAA}) + a} << 1
                                  << -1;
  QTest::newRow("other sub-payload first") << QList<QByteArray>{mixed} << 1 << 0;
}

void TestSerialCodecs::kobukiFrames() {
  QFETCH(QList<QByteArray>, reads);
  QFETCH(int, frames);
  QFETCH(int, badChecksums);
  kobuki::FrameParser parser;
  int got = 0;
  for (const QByteArray& r : reads) {
    for (const auto& s : parser.feed(r)) {
      ++got;
      QVERIFY(s.leftEncoder == 100 || s.leftEncoder == 65535);
    }
  }
  QCOMPARE(got, frames);
  if (badChecksums >= 0) QCOMPARE(parser.badChecksums(), badChecksums);
}

void TestSerialCodecs::kobukiUnits() {
  QCOMPARE(kobuki::ticksToMetres(1), 0.0024369 * 0.035);
  QCOMPARE(kobuki::tickDelta(65535, 3), 4);
  QCOMPARE(kobuki::tickDelta(3, 65535), -4);
  // The wrap-around through the dialect: +4 ticks on the left, +10 on the right.
  KobukiDialect d;
  std::vector<SerialEvent> events;
  d.consume(kobukiFrame(65535, 65530), 0.0, &events);
  events.clear();
  d.consume(kobukiFrame(3, 4), 0.02, &events);
  bool found = false;
  for (const auto& e : events) {
    if (e.kind != SerialEvent::Kind::WheelTravel) continue;
    found = true;
    QCOMPARE(e.left_m, kobuki::ticksToMetres(4));
    QCOMPARE(e.right_m, kobuki::ticksToMetres(10));
  }
  QVERIFY(found);
}

void TestSerialCodecs::frameParserSkipsBadFramesByTheirHeader() {
  // Garbage, a length over the limit, a payload the reader refuses, a bad checksum, a good frame
  // and the first byte of the next header.
  const QByteArray stream = bytes({'x',  0xAA, 0x55, 5, 0xAA, 0x55, 2, 'r', 'e', 0, 0xAA,
                                   0x55, 1,    'k',  7, 0xAA, 0x55, 2, 'o', 'k', 0, 0xAA});
  const auto readAll = [](SerialFrameParser& parser, const QList<QByteArray>& reads) {
    QList<QByteArray> taken;
    for (const QByteArray& read : reads) {
      parser.feedFrames(read, [&](QByteArrayView payload) {
        if (payload.startsWith('r')) return false;
        taken.append(payload.toByteArray());
        return true;
      });
    }
    return taken;
  };
  SerialFrameParser whole(kTestFormat);
  QCOMPARE(readAll(whole, {stream}), QList<QByteArray>{"ok"});
  QCOMPARE(whole.badChecksums(), 1);
  // 'x'; the long frame's header and length; the refused frame (6); the bad one (5).
  QCOMPARE(whole.skippedBytes(), 1 + 3 + 6 + 5);
  QCOMPARE(whole.bufferedBytes(), 1);
  QList<QByteArray> oneByOne;
  for (char c : stream) oneByOne.append(QByteArray(1, c));
  SerialFrameParser split(kTestFormat);
  QCOMPARE(readAll(split, oneByOne), QList<QByteArray>{"ok"});
  QCOMPARE(split.badChecksums(), 1);
  QCOMPARE(split.bufferedBytes(), 1);
}

void TestSerialCodecs::arduinoCommands() {
  // 0.1 m/s with 1000 ticks/m and the PID at 30 Hz: 3.33 ticks per frame -> 3.
  QCOMPARE(arduino::ticksPerFrame(0.1, 1000, 30), 3);
  QCOMPARE(arduino::ticksPerFrame(-0.2, 1000, 30), -7);
  QCOMPARE(arduino::encodeMotorTargets(3, -3), QByteArray("m 3 -3\r"));
  QCOMPARE(arduino::encodeReadEncoders(), QByteArray("e\r"));
  ArduinoBaseSettings base;
  base.ticks_per_m = 2000;
  base.base_m = 0.3;
  ArduinoDialect d(base);
  QString clamped;
  // 90 deg/s to the right: wheels +-0.2356 m/s, 2000 ticks/m / 30 Hz -> +-15.7 -> 16 and -16.
  QCOMPARE(d.driveCommand(0.0, 90.0, &clamped), QByteArray("m 16 -16\r"));
  QCOMPARE(d.driveCommand(0.15, 0.0, &clamped), QByteArray("m 10 10\r"));
  QVERIFY(clamped.isEmpty());
  QCOMPARE(d.driveCommand(2.0, 0.0, &clamped), QByteArray("m 33 33\r"));
  QVERIFY(clamped.contains("max_wheel_mps"));
  QCOMPARE(d.stopCommand(), QByteArray("m 0 0\r"));
}

void TestSerialCodecs::arduinoReplies() {
  arduino::ReplyParser p;
  auto r = p.feed("OK\r\n123 -45\r\nInvalid Command\r\n576");
  QCOMPARE(r.size(), size_t(3));
  QCOMPARE(r[0].kind, arduino::Reply::Kind::Ok);
  QCOMPARE(r[1].kind, arduino::Reply::Kind::Encoders);
  QCOMPARE(r[1].left, 123);
  QCOMPARE(r[1].right, -45);
  QCOMPARE(r[2].kind, arduino::Reply::Kind::Invalid);
  r = p.feed("00\r\n");
  QCOMPARE(r.size(), size_t(1));
  QCOMPARE(r[0].kind, arduino::Reply::Kind::Number);
  QCOMPARE(r[0].left, 57600);
  r = p.feed(QByteArray("\x01\xff zz 1 2 3\r\n") + QByteArray(100, 'x') + "\r\nOK\r\n");
  QCOMPARE(r.size(), size_t(3));
  QCOMPARE(r[0].kind, arduino::Reply::Kind::Garbage);
  QCOMPARE(r[1].kind, arduino::Reply::Kind::Garbage);
  QCOMPARE(r[2].kind, arduino::Reply::Kind::Ok);
}

void TestSerialCodecs::arduinoDialectOdometry() {
  ArduinoBaseSettings base;
  base.ticks_per_m = 1000;
  base.base_m = 0.3;
  ArduinoDialect d(base);
  std::vector<SerialEvent> events;
  d.consume("10 20\r\n", 1.0, &events);
  events.clear();
  d.consume("60 120\r\n", 1.5, &events);
  bool found = false;
  for (const auto& e : events) {
    if (e.kind != SerialEvent::Kind::WheelTravel) continue;
    found = true;
    QCOMPARE(e.left_m, 0.05);
    QCOMPARE(e.right_m, 0.1);
  }
  QVERIFY(found);
  // A jump no base makes is garbage, not travel.
  events.clear();
  d.consume("900000 120\r\n", 1.52, &events);
  for (const auto& e : events) QVERIFY(e.kind != SerialEvent::Kind::WheelTravel);
}

void TestSerialCodecs::implausibleEncoderReadingsAreNotTravel_data() {
  QTest::addColumn<QString>("protocol");
  QTest::addColumn<QList<qlonglong>>("counts");  // both wheels, one reading every 20 ms
  for (const char* protocol : {"create2", "kobuki", "arduino"}) {
    // 12000 counts in 20 ms: 266 m/s on a Create 2, 51 m/s on a Kobuki, 600 m/s on the Arduino
    // base (valid checksums all the same).
    QTest::addRow("%s: one absurd reading", protocol)
        << QString(protocol) << QList<qlonglong>{1000, 13000, 1007};
    QTest::addRow("%s: the counters reset", protocol)
        << QString(protocol) << QList<qlonglong>{1000, 0, 7};
  }
}

/// Issue 14: Create 2 frames with valid checksums but absurd encoder jumps drove the odometry to
/// 23 m at 788 m/s. Such a reading moves nothing, and costs no travel: the next good reading
/// counts from the last good one (or, after a reset, from the reset).
void TestSerialCodecs::implausibleEncoderReadingsAreNotTravel() {
  QFETCH(QString, protocol);
  QFETCH(QList<qlonglong>, counts);
  const auto dialect = retrace::test::dialectFor(protocol);
  std::vector<SerialEvent> first, absurd, next;
  dialect->consume(encoderReading(protocol, counts[0]), 1.0, &first);
  dialect->consume(encoderReading(protocol, counts[1]), 1.02, &absurd);
  dialect->consume(encoderReading(protocol, counts[2]), 1.04, &next);
  for (const auto& e : absurd) {
    QVERIFY2(e.kind != SerialEvent::Kind::WheelTravel,
             qPrintable(QString("travel %1 m, %2 m").arg(e.left_m).arg(e.right_m)));
  }
  QVERIFY(std::any_of(absurd.begin(), absurd.end(), [](const SerialEvent& e) {
    return e.kind == SerialEvent::Kind::ImplausibleTravel;
  }));
  int travels = 0;
  for (const auto& e : next) {
    if (e.kind != SerialEvent::Kind::WheelTravel) continue;
    ++travels;
    QCOMPARE(e.left_m, 7 * metresPerCount(protocol));
    QCOMPARE(e.right_m, 7 * metresPerCount(protocol));
  }
  QCOMPARE(travels, 1);
}

QTEST_GUILESS_MAIN(TestSerialCodecs)
#include "tst_serial_codecs.moc"
