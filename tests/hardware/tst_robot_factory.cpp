// Robot URIs: parsing (shared with the serial drivers) and building the simulated robot.
#include <QSignalSpy>
#include <QTest>

#include "core/Clock.h"
#include "hardware/Robot.h"
#include "hardware/RobotFactory.h"
#include "hardware/sim/SimRobot.h"
#include "hardware/sim/SimRobotLink.h"
#include "hardware/sim/Simulation.h"

using namespace retrace;
using namespace retrace::hw;

using Query = QList<QPair<QString, QString>>;

class TestRobotFactory : public QObject {
  Q_OBJECT

 private slots:
  void parsesUris_data();
  void parsesUris();
  void rejectsMalformedUris_data();
  void rejectsMalformedUris();
  void readsTypedQueryValues();
  void rejectsBadQueryValues_data();
  void rejectsBadQueryValues();
  void rejectsUnknownKeys();
  void unknownSchemeNamesTheKnownOnes();
  void simNeedsAWorld();
  void simWithWorldAndClockBuildsStandaloneRobot();
  void simWithSimulationDrivesItsRobot();
  void simRejectsBadSettings_data();
  void simRejectsBadSettings();
};

void TestRobotFactory::parsesUris_data() {
  QTest::addColumn<QString>("uri");
  QTest::addColumn<QString>("scheme");
  QTest::addColumn<QString>("path");
  QTest::addColumn<Query>("query");
  QTest::newRow("sim") << "sim:"
                       << "sim"
                       << "" << Query{};
  QTest::newRow("sim with settings") << "sim:?seed=3&wheel_base_m=0.25"
                                     << "sim"
                                     << "" << Query{{"seed", "3"}, {"wheel_base_m", "0.25"}};
  QTest::newRow("create2") << "create2:/dev/ttyUSB0"
                           << "create2"
                           << "/dev/ttyUSB0" << Query{};
  QTest::newRow("kobuki, upper-case scheme") << "KOBUKI:/dev/ttyUSB1"
                                             << "kobuki"
                                             << "/dev/ttyUSB1" << Query{};
  QTest::newRow("arduino with settings")
      << "arduino:/dev/ttyACM0?ticks_per_m=1000&base_m=0.3&baud=57600"
      << "arduino"
      << "/dev/ttyACM0" << Query{{"ticks_per_m", "1000"}, {"base_m", "0.3"}, {"baud", "57600"}};
  QTest::newRow("windows port") << "create2:COM3?baud=115200"
                                << "create2"
                                << "COM3" << Query{{"baud", "115200"}};
  QTest::newRow("percent-encoded path") << "kobuki:/dev/serial/by-id/usb-FTDI%20x"
                                        << "kobuki"
                                        << "/dev/serial/by-id/usb-FTDI x" << Query{};
  QTest::newRow("empty value, trailing ?") << "arduino:/dev/ttyACM0?name="
                                           << "arduino"
                                           << "/dev/ttyACM0" << Query{{"name", ""}};
  QTest::newRow("empty query") << "create2:/dev/ttyUSB0?"
                               << "create2"
                               << "/dev/ttyUSB0" << Query{};
}

void TestRobotFactory::parsesUris() {
  QFETCH(QString, uri);
  QFETCH(QString, scheme);
  QFETCH(QString, path);
  QFETCH(Query, query);
  QString error;
  const std::optional<RobotUri> parsed = parseRobotUri(uri, &error);
  QVERIFY2(parsed, qPrintable(error));
  QCOMPARE(parsed->scheme, scheme);
  QCOMPARE(parsed->path, path);
  QCOMPARE(parsed->query, query);
  QCOMPARE(parsed->text, uri);
}

void TestRobotFactory::rejectsMalformedUris_data() {
  QTest::addColumn<QString>("uri");
  QTest::addColumn<QString>("message");
  QTest::newRow("no scheme")
      << "/dev/ttyUSB0"
      << "'/dev/ttyUSB0' is not a robot URI (expected scheme:path?key=value, "
         "e.g. sim: or create2:/dev/ttyUSB0)";
  QTest::newRow("empty") << ""
                         << "'' is not a robot URI";
  QTest::newRow("empty scheme") << ":/dev/ttyUSB0"
                                << "bad robot scheme '' in ':/dev/ttyUSB0'";
  QTest::newRow("digit first") << "2create:/dev/x"
                               << "bad robot scheme '2create'";
  QTest::newRow("key without value")
      << "arduino:/dev/ttyACM0?ticks_per_m"
      << "bad query item 'ticks_per_m' in 'arduino:/dev/ttyACM0?ticks_per_m' (expected key=value)";
  QTest::newRow("value without key") << "arduino:/dev/ttyACM0?=3"
                                     << "bad query item '=3'";
  QTest::newRow("empty item") << "arduino:/dev/ttyACM0?baud=1&&base_m=2"
                              << "bad query item ''";
  QTest::newRow("key twice") << "arduino:/dev/ttyACM0?baud=1&baud=2"
                             << "key 'baud' given twice in 'arduino:/dev/ttyACM0?baud=1&baud=2'";
}

void TestRobotFactory::rejectsMalformedUris() {
  QFETCH(QString, uri);
  QFETCH(QString, message);
  QString error;
  QVERIFY(!parseRobotUri(uri, &error));
  QVERIFY2(error.startsWith(message), qPrintable(error));
  error.clear();
  QVERIFY(!makeRobot(uri, {}, &error));
  QVERIFY2(error.startsWith(message), qPrintable(error));
}

void TestRobotFactory::readsTypedQueryValues() {
  QString error;
  const auto uri =
      parseRobotUri("arduino:/dev/ttyACM0?ticks_per_m=1000&base_m=0.3&baud=57600", &error);
  QVERIFY(uri);
  double ticks = 0, base = 0, absent = 7.5;
  int baud = 0;
  QVERIFY(uri->readDouble("ticks_per_m", &ticks, 1.0, 1e6, &error));
  QVERIFY(uri->readDouble("base_m", &base, 0.01, 2.0, &error));
  QVERIFY(uri->readInt("baud", &baud, 300, 4000000, &error));
  QVERIFY(uri->readDouble("pid_rate", &absent, 1.0, 100.0, &error));
  QCOMPARE(ticks, 1000.0);
  QCOMPARE(base, 0.3);
  QCOMPARE(baud, 57600);
  QCOMPARE(absent, 7.5);  // absent keys keep the default
  QVERIFY(uri->has("baud"));
  QVERIFY(!uri->has("pid_rate"));
  QCOMPARE(uri->value("base_m"), QStringLiteral("0.3"));
  QVERIFY(uri->checkKeys({"ticks_per_m", "base_m", "baud", "pid_rate"}, &error));
}

void TestRobotFactory::rejectsBadQueryValues_data() {
  QTest::addColumn<QString>("uri");
  QTest::addColumn<QString>("message");
  const QString base = "arduino:/dev/ttyACM0?ticks_per_m=%1&base_m=%2&baud=%3";
  QTest::newRow("ticks not a number")
      << base.arg("many", "0.3", "57600")
      << "bad value 'many' for ticks_per_m in 'arduino:/dev/ttyACM0?ticks_per_m=many&base_m=0.3&"
         "baud=57600' (expected a number)";
  QTest::newRow("empty ticks") << base.arg("", "0.3", "57600") << "bad value '' for ticks_per_m";
  QTest::newRow("infinite base") << base.arg("1000", "inf", "57600")
                                 << "bad value 'inf' for base_m";
  QTest::newRow("negative base") << base.arg("1000", "-0.3", "57600")
                                 << "base_m=-0.3 is out of range in";
  QTest::newRow("fractional baud")
      << base.arg("1000", "0.3", "57600.5") << "bad value '57600.5' for baud in";
  QTest::newRow("baud too high") << base.arg("1000", "0.3", "99999999")
                                 << "baud=99999999 is out of range in";
  QTest::newRow("base with unit") << base.arg("1000", "30cm", "57600")
                                  << "bad value '30cm' for base_m";
}

void TestRobotFactory::rejectsBadQueryValues() {
  QFETCH(QString, uri);
  QFETCH(QString, message);
  QString error;
  const auto parsed = parseRobotUri(uri, &error);
  QVERIFY2(parsed, qPrintable(error));
  double ticks = 0, base = 0;
  int baud = 0;
  const bool ok = parsed->readDouble("ticks_per_m", &ticks, 1.0, 1e6, &error) &&
                  parsed->readDouble("base_m", &base, 0.01, 2.0, &error) &&
                  parsed->readInt("baud", &baud, 300, 4000000, &error);
  QVERIFY(!ok);
  QVERIFY2(error.startsWith(message), qPrintable(error));
}

void TestRobotFactory::rejectsUnknownKeys() {
  QString error;
  const auto uri = parseRobotUri("arduino:/dev/ttyACM0?ticks_per_m=1000&speed=3", &error);
  QVERIFY(uri);
  QVERIFY(!uri->checkKeys({"ticks_per_m", "base_m", "baud"}, &error));
  QCOMPARE(error,
           QStringLiteral("unknown key 'speed' for arduino: (known: ticks_per_m, base_m, baud)"));
}

void TestRobotFactory::unknownSchemeNamesTheKnownOnes() {
  QString error;
  QVERIFY(!makeRobot("roomba:/dev/ttyUSB0", {}, &error));
  QCOMPARE(error,
           QStringLiteral("unknown robot scheme 'roomba' (known: sim, create2, kobuki, arduino)"));
  QCOMPARE(knownRobotSchemes(), (QStringList{"sim", "create2", "kobuki", "arduino"}));
}

void TestRobotFactory::simNeedsAWorld() {
  QString error;
  QVERIFY(!makeRobot("sim:", {}, &error));
  QCOMPARE(error, QStringLiteral("'sim:' needs a simulated world, and none is loaded"));
}

void TestRobotFactory::simWithWorldAndClockBuildsStandaloneRobot() {
  sim::World world;
  SimulatedClock clock;
  QString error;
  std::unique_ptr<Robot> robot =
      makeRobot("sim:?wheel_base_m=0.4", {nullptr, &world, &clock}, &error);
  QVERIFY2(robot, qPrintable(error));
  QCOMPARE(robot->uri(), QStringLiteral("sim:?wheel_base_m=0.4"));
  auto* simRobot = qobject_cast<sim::SimRobot*>(robot.get());
  QVERIFY(simRobot);
  QCOMPARE(simRobot->settings().wheel_base_m, 0.4);
  QVERIFY(robot->open(&error));
  robot->command(0.5, 0.0);
  clock.set(1.0);
  simRobot->advance();
  QCOMPARE_GT(simRobot->groundTruth().z_m, 0.1);
}

void TestRobotFactory::simWithSimulationDrivesItsRobot() {
  sim::World world;
  world.robot.odometry_noise = 0.0;
  sim::Simulation simulation(world);
  QString error;
  std::unique_ptr<Robot> robot = makeRobot("sim:?seed=9", {&simulation, nullptr, nullptr}, &error);
  QVERIFY2(robot, qPrintable(error));
  QVERIFY(qobject_cast<sim::SimRobotLink*>(robot.get()));
  QCOMPARE(simulation.robot().settings().odometry_seed, std::uint64_t(9));
  QSignalSpy odometry(robot.get(), &Robot::odometryChanged);
  QSignalSpy statuses(robot.get(), &Robot::statusChanged);
  QVERIFY(robot->open(&error));
  QVERIFY(robot->status().connected);
  robot->close();  // status changes of the simulation's robot come through the link
  QCOMPARE(statuses.size(), 1);
  QVERIFY(!statuses.last().at(0).value<RobotStatus>().connected);
  QVERIFY(robot->open(&error));
  QCOMPARE(statuses.size(), 2);
  QVERIFY(statuses.last().at(0).value<RobotStatus>().connected);
  for (int k = 0; k < 10; ++k) {
    robot->command(0.5, 0.0);
    simulation.step(0.1);
  }
  QCOMPARE(odometry.size(), 10);
  QCOMPARE(robot->odometry().pose, simulation.robot().groundTruth());
  QCOMPARE_GT(simulation.robot().groundTruth().z_m, 0.2);
  robot->emergencyStop();
  QVERIFY(simulation.robot().status().emergencyStopped);
  robot->clearEmergencyStop();
  robot.reset();  // dropping the link closes the robot
  QVERIFY(!simulation.robot().status().connected);
}

void TestRobotFactory::simRejectsBadSettings_data() {
  QTest::addColumn<QString>("uri");
  QTest::addColumn<QString>("message");
  QTest::newRow("unknown key") << "sim:?speed=2"
                               << "unknown key 'speed' for sim: (known: seed, wheel_base_m)";
  QTest::newRow("bad seed") << "sim:?seed=x"
                            << "bad value 'x' for seed in 'sim:?seed=x'";
  QTest::newRow("negative seed") << "sim:?seed=-1"
                                 << "seed=-1 is out of range";
  QTest::newRow("zero wheel base") << "sim:?wheel_base_m=0"
                                   << "wheel_base_m=0 is out of range";
  QTest::newRow("a path") << "sim:hall"
                          << "sim: takes no path, got 'hall' in 'sim:hall'";
}

void TestRobotFactory::simRejectsBadSettings() {
  QFETCH(QString, uri);
  QFETCH(QString, message);
  sim::World world;
  SimulatedClock clock;
  QString error;
  QVERIFY(!makeRobot(uri, {nullptr, &world, &clock}, &error));
  QVERIFY2(error.startsWith(message), qPrintable(error));
}

QTEST_GUILESS_MAIN(TestRobotFactory)
#include "tst_robot_factory.moc"
