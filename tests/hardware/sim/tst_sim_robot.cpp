// The simulated robot's dynamics: kinematics against closed-form predictions, limits, watchdog,
// collisions, odometry noise, emergency stop, failure injection and determinism.
#include <QLoggingCategory>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/Clock.h"
#include "hardware/sim/Collision.h"
#include "hardware/sim/SimRobot.h"

using namespace retrace;
using namespace retrace::sim;

Q_DECLARE_METATYPE(retrace::sim::World)

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

RobotSpec testSpec() {
  RobotSpec spec;
  spec.max_speed_mps = 1.2;
  spec.max_accel_mps2 = 1.0;
  spec.max_turn_dps = 90.0;
  spec.max_turn_accel_dps2 = 360.0;
  spec.latency_s = 0.05;
  spec.odometry_noise = 0.0;
  spec.radius_m = 0.25;
  spec.watchdog_s = 0.5;
  return spec;
}

World emptyWorld(RobotSpec spec = testSpec()) {
  World world;
  world.name = QStringLiteral("empty");
  world.robot = spec;
  return world;
}

/// A robot in a world on a simulated clock, driven like a controller would: a command every
/// control period.
struct Rig {
  World world;
  SimulatedClock clock;
  std::unique_ptr<SimRobot> robot;

  explicit Rig(World w, SimRobotSettings settings = {}) : world(std::move(w)) {
    robot = std::make_unique<SimRobot>(world, clock, settings);
    robot->open(nullptr);
  }
  void runTo(double t_s) {
    clock.set(t_s);
    robot->advance();
  }
  /// Sends (v, w) every period from `from_s` until `until_s`, then stop() at until_s.
  void drive(double v_mps, double w_dps, double from_s, double until_s, double period_s = 0.1) {
    for (int k = 0; from_s + k * period_s < until_s - 1e-9; ++k) {
      runTo(from_s + k * period_s);
      robot->command(v_mps, w_dps);
    }
    runTo(until_s);
    robot->stop();
  }
};

/// Distance covered by a speed that ramps at `accel` from 0 to `peak`, tau seconds after the
/// ramp starts.
double rampArea(double tau, double peak, double accel) {
  if (tau <= 0.0) return 0.0;
  const double rise = peak / accel;
  if (tau <= rise) return 0.5 * accel * tau * tau;
  return 0.5 * peak * rise + peak * (tau - rise);
}

/// Closed-form travel at time t of a command `peak` sent from t0 to t1 (stop at t1), with
/// actuation latency and a trapezoidal speed profile (t1 - t0 >= peak / accel).
double trapezoid(double t, double t0, double t1, double latency, double peak, double accel) {
  return rampArea(t - t0 - latency, peak, accel) - rampArea(t - t1 - latency, peak, accel);
}

Vec2 at(const Pose2D& p) { return {p.x_m, p.z_m}; }

}  // namespace

namespace retrace {
char* toString(const Pose2D& p) {
  return QTest::toString(QStringLiteral("(%1, %2, %3 deg)")
                             .arg(p.x_m, 0, 'g', 17)
                             .arg(p.z_m, 0, 'g', 17)
                             .arg(p.heading_deg, 0, 'g', 17));
}
namespace sim {
char* toString(const Twist& t) {
  return QTest::toString(QStringLiteral("(%1 m/s, %2 deg/s)").arg(t.v_mps).arg(t.w_dps));
}
}  // namespace sim
}  // namespace retrace

namespace {

QStringList* g_messages = nullptr;
void captureMessage(QtMsgType, const QMessageLogContext&, const QString& message) {
  if (g_messages) g_messages->append(message);
}

}  // namespace

class TestSimRobot : public QObject {
  Q_OBJECT

 private slots:
  void straightRunEndsWhereKinematicsPredicts_data();
  void straightRunEndsWhereKinematicsPredicts();
  void inPlaceTurnEndsAtPredictedHeading_data();
  void inPlaceTurnEndsAtPredictedHeading();
  void arcStaysOnPredictedCircle();
  void limitsAreClampedAndLoggedOnce_data();
  void limitsAreClampedAndLoggedOnce();
  void accelerationIsLimited();
  void watchdogStopsRobotAfterLastCommand();
  void repeatedCommandsKeepRobotGoing();
  void drivingIntoObstacleIsOneCollision_data();
  void drivingIntoObstacleIsOneCollision();
  void collisionBlocksUntilRobotMovesAway();
  void clearFaultAllowsMotionAgain();
  void movingActorHitsStandingRobot();
  void doorBlocksWhileClosed_data();
  void doorBlocksWhileClosed();
  void odometryEqualsTruthWithoutNoise();
  void odometryNoiseMatchesConfiguredSigma();
  void emergencyStopActsWithinSameStep();
  void stalledWheelMakesRobotCurve_data();
  void stalledWheelMakesRobotCurve();
  void linkLossIgnoresCommandsAndWatchdogStops();
  void teleportPlacesRobot();
  void commandsBeforeOpenAreIgnored();
  void sameSeedGivesBitIdenticalTrajectory();
};

void TestSimRobot::straightRunEndsWhereKinematicsPredicts_data() {
  QTest::addColumn<double>("heading_deg");
  QTest::addColumn<double>("substep_s");
  QTest::addColumn<double>("period_s");
  QTest::newRow("+z, 5 ms sub-steps") << 0.0 << 0.005 << 0.1;
  QTest::newRow("37 deg, 1 ms sub-steps") << 37.0 << 0.001 << 0.1;
  QTest::newRow("-120 deg, 3.7 ms sub-steps, 50 ms control") << -120.0 << 0.0037 << 0.05;
}

void TestSimRobot::straightRunEndsWhereKinematicsPredicts() {
  QFETCH(double, heading_deg);
  QFETCH(double, substep_s);
  QFETCH(double, period_s);
  SimRobotSettings settings;
  settings.max_substep_s = substep_s;
  Rig rig(emptyWorld(), settings);
  const Pose2D start{1.0, -2.0, heading_deg};
  rig.robot->setPose(start);
  const RobotSpec spec = rig.world.robot;
  const double h = heading_deg * kDeg;
  auto check = [&](double t) {
    const double d = trapezoid(t, 0.0, 4.0, spec.latency_s, 0.5, spec.max_accel_mps2);
    const Pose2D p = rig.robot->groundTruth();
    QVERIFY2(std::hypot(p.x_m - (start.x_m + d * std::sin(h)),
                        p.z_m - (start.z_m + d * std::cos(h))) < 1e-6,
             qPrintable(QStringLiteral("t=%1: at (%2, %3), expected %4 m along the heading")
                            .arg(t)
                            .arg(p.x_m)
                            .arg(p.z_m)
                            .arg(d)));
    QCOMPARE_LT(std::abs(wrapDeg(p.heading_deg - heading_deg)), 1e-9);
  };
  // Until the latency has passed, nothing moves.
  rig.robot->command(0.5, 0.0);
  rig.runTo(0.05);
  QCOMPARE(rig.robot->groundTruth(), start);
  rig.drive(0.5, 0.0, period_s, 4.0, period_s);
  check(4.0);
  rig.runTo(4.3);
  check(4.3);
  rig.runTo(6.0);
  check(6.0);
  // 0.5 m/s for 4 s: the symmetric ramps cancel, so exactly 2 m.
  const Pose2D end = rig.robot->groundTruth();
  QCOMPARE_LT(std::abs(std::hypot(end.x_m - start.x_m, end.z_m - start.z_m) - 2.0), 1e-6);
  QCOMPARE(rig.robot->actualTwist(), Twist{});
}

void TestSimRobot::inPlaceTurnEndsAtPredictedHeading_data() {
  QTest::addColumn<double>("w_dps");
  QTest::addColumn<double>("duration_s");
  QTest::newRow("90 deg/s for 1 s: right 90") << 90.0 << 1.0;
  QTest::newRow("-90 deg/s for 1 s: left 90") << -90.0 << 1.0;
  QTest::newRow("60 deg/s for 2.5 s: 150") << 60.0 << 2.5;
  QTest::newRow("90 deg/s for 3 s: wraps past 180") << 90.0 << 3.0;
}

void TestSimRobot::inPlaceTurnEndsAtPredictedHeading() {
  QFETCH(double, w_dps);
  QFETCH(double, duration_s);
  Rig rig(emptyWorld());
  const Pose2D start{0.5, 0.5, 10.0};
  rig.robot->setPose(start);
  const RobotSpec spec = rig.world.robot;
  rig.drive(0.0, w_dps, 0.0, duration_s);
  rig.runTo(duration_s + 1.0);
  const double sign = w_dps < 0 ? -1.0 : 1.0;
  const double turned = sign * trapezoid(duration_s + 1.0, 0.0, duration_s, spec.latency_s,
                                         std::abs(w_dps), spec.max_turn_accel_dps2);
  QCOMPARE_LT(std::abs(turned - w_dps * duration_s), 1e-9);  // the ramps cancel
  const Pose2D end = rig.robot->groundTruth();
  QCOMPARE_LT(std::abs(wrapDeg(end.heading_deg - (start.heading_deg + turned))), 0.1);
  QCOMPARE_LT(std::abs(wrapDeg(end.heading_deg - (start.heading_deg + turned))), 1e-6);
  QCOMPARE_LT(std::hypot(end.x_m - start.x_m, end.z_m - start.z_m), 1e-12);
}

void TestSimRobot::arcStaysOnPredictedCircle() {
  // Ramps of equal duration (0.5 m/s at 1 m/s^2, 45 deg/s at 90 deg/s^2) keep the curvature
  // constant, so the whole path lies on one circle of radius v / w, to the right of the start.
  RobotSpec spec = testSpec();
  spec.max_turn_accel_dps2 = 90.0;
  Rig rig(emptyWorld(spec));
  const Pose2D start{2.0, 3.0, 30.0};
  rig.robot->setPose(start);
  const double v = 0.5;
  const double w = 45.0;
  const double radius = v / (w * kDeg);
  const double h0 = start.heading_deg * kDeg;
  const Vec2 centre{start.x_m + radius * std::cos(h0), start.z_m - radius * std::sin(h0)};
  double worst = 0.0;
  QObject::connect(rig.robot.get(), &hw::Robot::odometryChanged, [&](const hw::OdometrySample&) {
    const Pose2D p = rig.robot->groundTruth();
    worst = std::max(worst, std::abs(std::hypot(p.x_m - centre.x, p.z_m - centre.z) - radius));
  });
  rig.drive(v, w, 0.0, 6.0);
  rig.runTo(7.0);
  QCOMPARE_LT(worst, 1e-3);
  QCOMPARE_LT(worst, 1e-9);
  // The end pose: turned w * 6 s = 270 deg along the circle.
  const double h1 = (start.heading_deg + w * 6.0) * kDeg;
  const Pose2D end = rig.robot->groundTruth();
  QCOMPARE_LT(std::abs(wrapDeg(end.heading_deg - h1 / kDeg)), 1e-6);
  QCOMPARE_LT(std::abs(end.x_m - (centre.x - radius * std::cos(h1))), 1e-6);
  QCOMPARE_LT(std::abs(end.z_m - (centre.z + radius * std::sin(h1))), 1e-6);
}

void TestSimRobot::limitsAreClampedAndLoggedOnce_data() {
  QTest::addColumn<double>("v_mps");
  QTest::addColumn<double>("w_dps");
  QTest::addColumn<double>("expected_v");
  QTest::addColumn<double>("expected_w");
  QTest::addColumn<int>("clampMessages");
  QTest::newRow("too fast forward") << 5.0 << 0.0 << 1.2 << 0.0 << 1;
  QTest::newRow("too fast backward") << -3.0 << 0.0 << -1.2 << 0.0 << 1;
  QTest::newRow("turning too fast") << 0.0 << -500.0 << 0.0 << -90.0 << 1;
  QTest::newRow("both") << 2.0 << 200.0 << 1.2 << 90.0 << 2;
  QTest::newRow("within limits") << 0.7 << 45.0 << 0.7 << 45.0 << 0;
}

void TestSimRobot::limitsAreClampedAndLoggedOnce() {
  QFETCH(double, v_mps);
  QFETCH(double, w_dps);
  QFETCH(double, expected_v);
  QFETCH(double, expected_w);
  QFETCH(int, clampMessages);
  QLoggingCategory::setFilterRules(QStringLiteral("retrace.hardware.sim.info=true"));
  QStringList messages;
  g_messages = &messages;
  const QtMessageHandler previous = qInstallMessageHandler(captureMessage);
  {
    Rig rig(emptyWorld());
    rig.drive(v_mps, w_dps, 0.0, 3.0);  // the stop sent at 3 s has not arrived yet
    QCOMPARE(rig.robot->actualTwist(), (Twist{expected_v, expected_w}));
  }
  qInstallMessageHandler(previous);
  g_messages = nullptr;
  QCOMPARE(messages.filter(QStringLiteral("clamped")).size(), clampMessages);
}

void TestSimRobot::accelerationIsLimited() {
  Rig rig(emptyWorld());
  rig.robot->command(1.0, 90.0);
  rig.runTo(0.05 + 0.125);  // latency, then 0.125 s of ramp
  QCOMPARE_LT(std::abs(rig.robot->actualTwist().v_mps - 0.125), 1e-12);
  QCOMPARE_LT(std::abs(rig.robot->actualTwist().w_dps - 45.0), 1e-9);
  rig.runTo(0.05 + 0.3);
  QCOMPARE_LT(std::abs(rig.robot->actualTwist().v_mps - 0.3), 1e-12);
  QCOMPARE(rig.robot->actualTwist().w_dps, 90.0);
}

void TestSimRobot::watchdogStopsRobotAfterLastCommand() {
  // One command at t=0: it acts at 0.05, the watchdog fires 0.5 s later (0.55) and the robot
  // brakes at 1 m/s^2 to rest at 1.05, having covered 0.125 + 0.125 m.
  Rig rig(emptyWorld());
  rig.robot->command(0.5, 0.0);
  rig.runTo(0.54);
  QCOMPARE_LT(std::abs(rig.robot->actualTwist().v_mps - 0.49), 1e-9);
  rig.runTo(0.80);
  QCOMPARE_LT(std::abs(rig.robot->actualTwist().v_mps - 0.25), 1e-9);
  rig.runTo(1.05 + 1e-9);
  QCOMPARE(rig.robot->actualTwist(), Twist{});
  const Pose2D rest = rig.robot->groundTruth();
  QCOMPARE_LT(std::abs(rest.z_m - 0.25), 1e-9);
  rig.runTo(5.0);
  QCOMPARE(rig.robot->groundTruth(), rest);
}

void TestSimRobot::repeatedCommandsKeepRobotGoing() {
  Rig rig(emptyWorld());
  for (int k = 0; k < 15; ++k) {
    rig.runTo(0.4 * k);  // less than the watchdog between commands
    rig.robot->command(0.5, 0.0);
    if (k > 2) QCOMPARE(rig.robot->actualTwist().v_mps, 0.5);
  }
  rig.runTo(6.0);
  QCOMPARE_LT(
      std::abs(rig.robot->groundTruth().z_m - trapezoid(6.0, 0.0, 5.6 + 0.5, 0.05, 0.5, 1.0)),
      1e-9);
}

void TestSimRobot::drivingIntoObstacleIsOneCollision_data() {
  QTest::addColumn<World>("world");
  QTest::addColumn<QString>("name");
  World walls = emptyWorld();
  for (int i = 0; i < 3; ++i)  // three walls elsewhere, then the one ahead
    walls.walls.push_back(Wall{{-10.0 + i, -5.0}, {-10.0 + i, -4.0}, 2.6, {}});
  walls.walls.push_back(Wall{{-5.0, 2.0}, {5.0, 2.0}, 2.6, {}});
  QTest::newRow("wall") << walls << QStringLiteral("wall 3");
  World boxes = emptyWorld();
  boxes.boxes.push_back(Box{{4.0, 4.0}, 0.5, 0.5, 1.0, 0.0, {}});
  boxes.boxes.push_back(Box{{0.1, 2.3}, 1.0, 0.4, 1.0, 30.0, {}});
  QTest::newRow("rotated box") << boxes << QStringLiteral("box 1");
  World door = emptyWorld();
  door.walls.push_back(Wall{{-5.0, 2.0}, {5.0, 2.0}, 2.6, {}});
  door.doors.push_back(Door{0, 4.55, 0.9, 2.1, -1.0, {}});
  QTest::newRow("closed door") << door << QStringLiteral("door 0");
  World person = emptyWorld();
  person.actors.push_back(
      Actor{QStringLiteral("person"), {{0.0, 2.5}}, 1.2, 0.0, false, 0.3, 1.7, {}});
  QTest::newRow("standing person") << person << QStringLiteral("person 0");
}

void TestSimRobot::drivingIntoObstacleIsOneCollision() {
  QFETCH(World, world);
  QFETCH(QString, name);
  Rig rig(world);
  QSignalSpy faults(rig.robot.get(), &hw::Robot::faultRaised);
  rig.drive(0.5, 0.0, 0.0, 10.0);
  rig.runTo(12.0);
  QCOMPARE(faults.size(), 1);
  QCOMPARE(faults.at(0).at(0).value<hw::RobotFault>(), hw::RobotFault::Collision);
  QVERIFY2(faults.at(0).at(1).toString().contains(name), qPrintable(faults.at(0).at(1).toString()));
  QCOMPARE(rig.robot->collisionCount(), 1);
  QCOMPARE(rig.robot->status().fault, hw::RobotFault::Collision);
  QVERIFY(rig.robot->status().faultMessage.contains(name));
  QCOMPARE(rig.robot->actualTwist(), Twist{});
  // Stopped in front of the obstacle, not in it, and close to it.
  const Pose2D p = rig.robot->groundTruth();
  QVERIFY(!deepestContact(rig.world, at(p), rig.world.robot.radius_m, 12.0));
  QVERIFY(deepestContact(rig.world, at(p), rig.world.robot.radius_m + 1e-6, 12.0));
  QCOMPARE_GT(p.z_m, 1.0);
}

void TestSimRobot::collisionBlocksUntilRobotMovesAway() {
  World world = emptyWorld();
  world.walls.push_back(Wall{{-5.0, 2.0}, {5.0, 2.0}, 2.6, {}});
  Rig rig(world);
  QSignalSpy faults(rig.robot.get(), &hw::Robot::faultRaised);
  rig.drive(0.5, 0.0, 0.0, 6.0);
  QCOMPARE(faults.size(), 1);
  const Pose2D stopped = rig.robot->groundTruth();
  QCOMPARE_LT(std::abs(stopped.z_m - 1.75), 1e-6);
  // Forward (or forward while turning) is refused: no motion, no second report.
  rig.drive(0.5, 0.0, 6.0, 8.0);
  QCOMPARE(rig.robot->groundTruth(), stopped);
  rig.drive(0.3, 30.0, 8.0, 9.0);
  QCOMPARE(rig.robot->groundTruth().x_m, stopped.x_m);
  QCOMPARE(rig.robot->groundTruth().z_m, stopped.z_m);
  QCOMPARE(faults.size(), 1);
  QCOMPARE(rig.robot->collisionCount(), 1);
  // Backing away clears the fault.
  rig.robot->setPose(stopped);
  rig.robot->clearFault();
  rig.drive(0.5, 0.0, 10.0, 12.0);
  QCOMPARE(faults.size(), 2);
  QSignalSpy statuses(rig.robot.get(), &hw::Robot::statusChanged);
  rig.drive(-0.3, 0.0, 14.0, 15.0);
  rig.runTo(16.0);
  QCOMPARE_LT(rig.robot->groundTruth().z_m, 1.75 - 0.2);
  QCOMPARE(rig.robot->status().fault, hw::RobotFault::None);
  QVERIFY(!statuses.isEmpty());
  QCOMPARE(statuses.last().at(0).value<hw::RobotStatus>().fault, hw::RobotFault::None);
  // And hitting the wall again is a new collision.
  rig.drive(0.5, 0.0, 16.0, 20.0);
  QCOMPARE(faults.size(), 3);
  QCOMPARE(rig.robot->collisionCount(), 3);
}

void TestSimRobot::clearFaultAllowsMotionAgain() {
  World world = emptyWorld();
  world.boxes.push_back(Box{{0.0, 2.0}, 1.0, 1.0, 1.0, 0.0, {}});
  Rig rig(world);
  rig.drive(0.5, 0.0, 0.0, 6.0);
  QCOMPARE(rig.robot->status().fault, hw::RobotFault::Collision);
  // Turn away in place (allowed while in contact), clear, drive on to the right and back.
  rig.drive(0.0, 90.0, 6.0, 7.2);
  rig.runTo(7.8);
  QCOMPARE_LT(std::abs(rig.robot->groundTruth().heading_deg - 108.0), 1e-6);
  rig.robot->clearFault();
  QCOMPARE(rig.robot->status().fault, hw::RobotFault::None);
  rig.drive(0.5, 0.0, 8.0, 10.0);
  rig.runTo(11.0);
  QCOMPARE_GT(rig.robot->groundTruth().x_m, 0.9);
  QCOMPARE(rig.robot->collisionCount(), 1);
}

void TestSimRobot::movingActorHitsStandingRobot() {
  World world = emptyWorld();
  world.actors.push_back(
      Actor{QStringLiteral("person"), {{0.0, 5.0}, {0.0, -5.0}}, 1.0, 1.0, false, 0.25, 1.7, {}});
  Rig rig(world);
  QSignalSpy faults(rig.robot.get(), &hw::Robot::faultRaised);
  // The person starts walking at 1 s from 5 m away; contact at 0.5 m, i.e. at t = 5.5 s.
  rig.runTo(5.49);
  QCOMPARE(faults.size(), 0);
  rig.runTo(5.51);
  QCOMPARE(faults.size(), 1);
  QVERIFY(faults.at(0).at(1).toString().contains(QStringLiteral("person 0")));
  rig.runTo(20.0);  // the person walks through and away
  QCOMPARE(faults.size(), 1);
  QCOMPARE(rig.robot->groundTruth(), Pose2D{});
}

void TestSimRobot::doorBlocksWhileClosed_data() {
  QTest::addColumn<double>("opens_at_s");
  QTest::addColumn<bool>("passes");
  QTest::newRow("never opens") << -1.0 << false;
  QTest::newRow("opens at 20 s, too late") << 20.0 << false;
  QTest::newRow("open from the start") << 0.0 << true;
  QTest::newRow("opens at 2 s, in time") << 2.0 << true;
}

void TestSimRobot::doorBlocksWhileClosed() {
  QFETCH(double, opens_at_s);
  QFETCH(bool, passes);
  World world = emptyWorld();
  world.walls.push_back(Wall{{-5.0, 2.0}, {5.0, 2.0}, 2.6, {}});
  // A 0.9 m opening from x = -0.45 to 0.45: 0.2 m of clearance on each side of the robot.
  world.doors.push_back(Door{0, 4.55, 0.9, 2.1, opens_at_s, {}});
  Rig rig(world);
  rig.drive(0.5, 0.0, 0.0, 8.0);
  rig.runTo(9.0);
  if (passes) {
    QCOMPARE(rig.robot->collisionCount(), 0);
    QCOMPARE_LT(std::abs(rig.robot->groundTruth().z_m - 4.0), 1e-6);
  } else {
    QCOMPARE(rig.robot->collisionCount(), 1);
    QVERIFY(rig.robot->status().faultMessage.contains(QStringLiteral("door 0")));
    QCOMPARE_LT(std::abs(rig.robot->groundTruth().z_m - 1.75), 1e-6);
  }
}

void TestSimRobot::odometryEqualsTruthWithoutNoise() {
  Rig rig(emptyWorld());
  rig.robot->setPose({1.0, 2.0, 33.0});
  rig.drive(0.6, 40.0, 0.0, 2.0);
  rig.drive(0.0, -90.0, 2.5, 3.5);
  rig.drive(-0.3, 10.0, 4.0, 5.0);
  rig.runTo(6.0);
  QCOMPARE(rig.robot->odometry().pose, rig.robot->groundTruth());
  QCOMPARE(rig.robot->odometry().t_s, 6.0);
  QCOMPARE_GT(std::abs(rig.robot->groundTruth().z_m - 2.0), 0.1);  // it did move
}

void TestSimRobot::odometryNoiseMatchesConfiguredSigma() {
  // sigma = 0.02: after 1 m the distance error has a standard deviation of 0.02 m, after a
  // 90-degree turn the heading error one of 0.02 * sqrt(pi/2) rad.
  RobotSpec spec = testSpec();
  spec.odometry_noise = 0.02;
  constexpr int kRuns = 200;
  double sumD = 0, sumD2 = 0, sumH = 0, sumH2 = 0;
  for (int run = 0; run < kRuns; ++run) {
    SimRobotSettings settings;
    settings.odometry_seed = 1000 + run;
    Rig rig(emptyWorld(spec), settings);
    rig.drive(0.5, 0.0, 0.0, 2.0);
    rig.runTo(3.0);
    const double truthD = rig.robot->groundTruth().z_m;
    QCOMPARE_LT(std::abs(truthD - 1.0), 1e-9);
    const Pose2D odo = rig.robot->odometry().pose;
    const double errD = std::hypot(odo.x_m, odo.z_m) - truthD;
    sumD += errD;
    sumD2 += errD * errD;
    rig.drive(0.0, 90.0, 3.0, 4.0);
    rig.runTo(5.0);
    const double errH =
        wrapDeg(rig.robot->odometry().pose.heading_deg - rig.robot->groundTruth().heading_deg) *
        kDeg;
    sumH += errH;
    sumH2 += errH * errH;
  }
  const double meanD = sumD / kRuns;
  const double sdD = std::sqrt(sumD2 / kRuns - meanD * meanD);
  const double meanH = sumH / kRuns;
  const double sdH = std::sqrt(sumH2 / kRuns - meanH * meanH);
  const double expectedSdH = 0.02 * std::sqrt(std::numbers::pi / 2.0);
  qInfo("distance error after 1 m: mean %.5f m, sd %.5f m (configured 0.02)", meanD, sdD);
  qInfo("heading error after 90 deg: mean %.5f rad, sd %.5f rad (expected %.5f)", meanH, sdH,
        expectedSdH);
  QCOMPARE_LT(std::abs(meanD), 3.0 * 0.02 / std::sqrt(double(kRuns)));
  QCOMPARE_GT(sdD, 0.8 * 0.02);
  QCOMPARE_LT(sdD, 1.2 * 0.02);
  QCOMPARE_LT(std::abs(meanH), 3.0 * expectedSdH / std::sqrt(double(kRuns)));
  QCOMPARE_GT(sdH, 0.8 * expectedSdH);
  QCOMPARE_LT(sdH, 1.2 * expectedSdH);
}

void TestSimRobot::emergencyStopActsWithinSameStep() {
  Rig rig(emptyWorld());
  QSignalSpy statuses(rig.robot.get(), &hw::Robot::statusChanged);
  rig.drive(0.8, 20.0, 0.0, 2.0);  // the stop sent at 2.0 is still in flight
  QCOMPARE_GT(rig.robot->actualTwist().v_mps, 0.7);
  const Pose2D before = rig.robot->groundTruth();
  rig.robot->emergencyStop();
  QCOMPARE(rig.robot->actualTwist(), Twist{});
  QVERIFY(rig.robot->status().emergencyStopped);
  QVERIFY(!statuses.isEmpty());
  QVERIFY(statuses.last().at(0).value<hw::RobotStatus>().emergencyStopped);
  rig.runTo(2.005);
  QCOMPARE(rig.robot->groundTruth(), before);
  // Commands are refused until cleared.
  rig.drive(0.5, 0.0, 2.1, 3.0);
  rig.runTo(4.0);
  QCOMPARE(rig.robot->groundTruth(), before);
  rig.robot->clearEmergencyStop();
  QVERIFY(!rig.robot->status().emergencyStopped);
  rig.runTo(5.0);
  QCOMPARE(rig.robot->groundTruth(), before);  // clearing alone does not move it
  rig.drive(0.5, 0.0, 5.0, 6.0);
  rig.runTo(7.0);
  QCOMPARE_GT(std::hypot(rig.robot->groundTruth().x_m - before.x_m,
                         rig.robot->groundTruth().z_m - before.z_m),
              0.4);
}

void TestSimRobot::stalledWheelMakesRobotCurve_data() {
  QTest::addColumn<int>("wheel");
  QTest::addColumn<double>("turnSign");
  QTest::newRow("left wheel stalled: curves left") << int(Wheel::Left) << -1.0;
  QTest::newRow("right wheel stalled: curves right") << int(Wheel::Right) << 1.0;
}

void TestSimRobot::stalledWheelMakesRobotCurve() {
  QFETCH(int, wheel);
  QFETCH(double, turnSign);
  SimRobotSettings settings;
  settings.wheel_base_m = 0.3;
  Rig rig(emptyWorld(), settings);
  rig.robot->setStalledWheel(Wheel(wheel));
  // The base pivots around the stalled wheel, b/2 to the side of the centre.
  const Vec2 pivot{turnSign * 0.15, 0.0};
  double worst = 0.0;
  QObject::connect(rig.robot.get(), &hw::Robot::odometryChanged, [&](const hw::OdometrySample&) {
    const Pose2D p = rig.robot->groundTruth();
    worst = std::max(worst, std::abs(std::hypot(p.x_m - pivot.x, p.z_m - pivot.z) - 0.15));
  });
  rig.drive(0.2, 0.0, 0.0, 1.0);
  rig.runTo(1.3);  // stopped
  // Half the speed forward, w = -+v_other / b: 0.2 m/s -> 0.1 m/s and 38.2 deg/s.
  const double turned = turnSign * trapezoid(1.3, 0.0, 1.0, 0.05, 0.2, 1.0) / 0.3 / kDeg;
  QCOMPARE_LT(std::abs(wrapDeg(rig.robot->groundTruth().heading_deg - turned)), 1e-6);
  QCOMPARE_GT(turnSign * rig.robot->groundTruth().heading_deg, 20.0);
  QCOMPARE_LT(worst, 1e-9);
  // Repaired, it drives straight again.
  rig.robot->setStalledWheel(Wheel::None);
  const Pose2D p0 = rig.robot->groundTruth();
  rig.drive(0.2, 0.0, 2.0, 3.0);
  rig.runTo(4.0);
  QCOMPARE_LT(std::abs(rig.robot->groundTruth().heading_deg - p0.heading_deg), 1e-9);
}

void TestSimRobot::linkLossIgnoresCommandsAndWatchdogStops() {
  Rig rig(emptyWorld());
  QSignalSpy faults(rig.robot.get(), &hw::Robot::faultRaised);
  for (int k = 0; k < 20; ++k) {
    rig.runTo(0.1 * k);
    rig.robot->command(0.5, 0.0);
  }
  const double lastArrival = 1.9 + 0.05;
  const double lostAt = 1.97;
  rig.runTo(lostAt);
  rig.robot->setLinkLost(true);
  QVERIFY(!rig.robot->status().connected);
  QCOMPARE(rig.robot->status().fault, hw::RobotFault::LinkLost);
  QCOMPARE(faults.size(), 1);
  QCOMPARE(faults.at(0).at(0).value<hw::RobotFault>(), hw::RobotFault::LinkLost);
  // Commands sent meanwhile are lost; the last one that arrived (sent at 1.9, acting at 1.95)
  // runs out after the watchdog and the robot brakes: at rest by 1.95 + 0.5 + 0.5.
  for (int k = 0; k < 20; ++k) {
    rig.runTo(lostAt + 0.05 * k);
    rig.robot->command(0.5, 0.0);
  }
  rig.runTo(lastArrival + 0.99);
  QCOMPARE_GT(rig.robot->actualTwist().v_mps, 0.0);
  rig.runTo(lastArrival + 1.0 + 1e-9);
  QCOMPARE(rig.robot->actualTwist(), Twist{});
  const Pose2D rest = rig.robot->groundTruth();
  rig.runTo(5.0);
  QCOMPARE(rig.robot->groundTruth(), rest);
  rig.robot->setLinkLost(false);
  QVERIFY(rig.robot->status().connected);
  QCOMPARE(rig.robot->status().fault, hw::RobotFault::None);
  rig.drive(0.5, 0.0, 5.0, 6.0);
  rig.runTo(7.0);
  QCOMPARE_GT(rig.robot->groundTruth().z_m, rest.z_m + 0.4);
  QCOMPARE(faults.size(), 1);
}

void TestSimRobot::teleportPlacesRobot() {
  Rig rig(emptyWorld());
  rig.drive(0.5, 0.0, 0.0, 1.0);
  rig.runTo(0.5);
  const Pose2D place{3.0, -1.0, 135.0};
  rig.robot->setPose(place);
  QCOMPARE(rig.robot->groundTruth(), place);
  QCOMPARE(rig.robot->odometry().pose, place);
  QCOMPARE(rig.robot->actualTwist(), Twist{});
  rig.runTo(3.0);  // commands in flight were dropped
  QCOMPARE(rig.robot->groundTruth(), place);
}

void TestSimRobot::commandsBeforeOpenAreIgnored() {
  World world = emptyWorld();
  SimulatedClock clock;
  SimRobot robot(world, clock);
  QVERIFY(!robot.status().connected);
  QTest::ignoreMessage(QtWarningMsg, "command ignored: the simulated robot is not open");
  robot.command(0.5, 0.0);
  clock.set(2.0);
  robot.advance();
  QCOMPARE(robot.groundTruth(), Pose2D{});
  QString error;
  QVERIFY(robot.open(&error));
  QVERIFY(robot.status().connected);
  QCOMPARE(robot.status().protocol, QStringLiteral("sim"));
  robot.command(0.5, 0.0);
  clock.set(3.0);
  robot.advance();
  QCOMPARE_GT(robot.groundTruth().z_m, 0.1);
  robot.close();
  QVERIFY(!robot.status().connected);
  QCOMPARE(robot.actualTwist(), Twist{});
}

void TestSimRobot::sameSeedGivesBitIdenticalTrajectory() {
  RobotSpec spec = testSpec();
  spec.odometry_noise = 0.05;
  World world = emptyWorld(spec);
  world.boxes.push_back(Box{{1.5, 2.5}, 0.6, 0.6, 1.0, 20.0, {}});
  auto run = [&](std::uint64_t seed) {
    SimRobotSettings settings;
    settings.odometry_seed = seed;
    Rig rig(world, settings);
    QList<Pose2D> trace;
    QObject::connect(
        rig.robot.get(), &hw::Robot::odometryChanged,
        [&](const hw::OdometrySample& s) { trace << s.pose << rig.robot->groundTruth(); });
    rig.drive(0.7, 25.0, 0.0, 3.0, 0.033);
    rig.drive(-0.2, -60.0, 3.0, 4.0, 0.033);
    rig.drive(0.9, 5.0, 4.0, 8.0, 0.033);
    rig.runTo(9.0);
    return trace;
  };
  const QList<Pose2D> a = run(7);
  const QList<Pose2D> b = run(7);
  const QList<Pose2D> c = run(8);
  QCOMPARE_GT(a.size(), 100);
  QCOMPARE(a, b);
  QVERIFY(a != c);
}

QTEST_GUILESS_MAIN(TestSimRobot)
#include "tst_sim_robot.moc"
