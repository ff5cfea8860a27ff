// The Simulation: its world, simulated clock, robot and camera slot.
#include <QPointer>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <memory>

#include "hardware/Camera.h"
#include "hardware/sim/Simulation.h"

using namespace retrace;
using namespace retrace::sim;

namespace {

World hall() {
  World world;
  world.name = QStringLiteral("hall");
  world.robot.latency_s = 0.05;
  world.robot.odometry_noise = 0.0;
  world.walls.push_back(Wall{{-5.0, 6.0}, {5.0, 6.0}, 2.6, {}});
  world.route = RouteSpec{Pose2D{1.0, 2.0, 90.0}, {{4.0, 2.0}}};
  return world;
}

/// A camera that reports its destruction and whether the robot still existed then.
class ProbeCamera final : public hw::Camera {
 public:
  ProbeCamera(Simulation& sim, bool* destroyed, bool* robotAlive)
      : sim_(sim), robot_(&sim.robot()), destroyed_(destroyed), robotAlive_(robotAlive) {}
  ~ProbeCamera() override {
    *destroyed_ = true;
    *robotAlive_ = !robot_.isNull();
  }
  QString uri() const override { return QStringLiteral("probe:"); }
  bool open(QString*) override { return true; }
  void close() override {}
  std::optional<hw::Frame> grab() override {
    hw::Frame f;
    f.t_s = sim_.clock().now_s();
    f.seq = ++seq_;
    return f;
  }
  CameraModel model() const override { return {}; }

 private:
  Simulation& sim_;
  QPointer<SimRobot> robot_;
  bool* destroyed_;
  bool* robotAlive_;
  std::uint64_t seq_ = 0;
};

}  // namespace

class TestSimulation : public QObject {
  Q_OBJECT

 private slots:
  void robotStartsAtRouteStart();
  void stepAdvancesClockAndRobot();
  void badStepsAreIgnored();
  void runUntilReachesTime();
  void holdsAnyCamera();
};

void TestSimulation::robotStartsAtRouteStart() {
  Simulation sim(hall());
  QCOMPARE(sim.robot().groundTruth(), (Pose2D{1.0, 2.0, 90.0}));
  QCOMPARE(sim.robot().odometry().pose, (Pose2D{1.0, 2.0, 90.0}));
  QCOMPARE(sim.world().name, QStringLiteral("hall"));
  QVERIFY(sim.robot().status().connected);  // ready to take commands
  QCOMPARE(sim.time_s(), 0.0);
}

void TestSimulation::stepAdvancesClockAndRobot() {
  Simulation sim(hall());
  QSignalSpy odometry(&sim.robot(), &hw::Robot::odometryChanged);
  for (int k = 0; k < 30; ++k) {  // 3 s of 0.5 m/s along +x, commanded at 10 Hz
    sim.robot().command(0.5, 0.0);
    sim.step(0.1);
  }
  QCOMPARE_LT(std::abs(sim.time_s() - 3.0), 1e-12);
  QCOMPARE(sim.robot().time_s(), sim.time_s());
  QCOMPARE(odometry.size(), 30);
  // 0.5 m/s from 0.05 s with a 0.5 s ramp: 0.125 + 0.5 * (3 - 0.55) m along +x.
  const double expected = 0.125 + 0.5 * (3.0 - 0.55);
  QCOMPARE_LT(std::abs(sim.robot().groundTruth().x_m - 1.0 - expected), 1e-9);
  QCOMPARE_LT(std::abs(sim.robot().groundTruth().z_m - 2.0), 1e-12);
}

void TestSimulation::badStepsAreIgnored() {
  Simulation sim(hall());
  QTest::ignoreMessage(QtWarningMsg, QRegularExpression("simulation step of -1 s ignored"));
  sim.step(-1.0);
  QTest::ignoreMessage(QtWarningMsg, QRegularExpression("simulation step of nan s ignored"));
  sim.step(std::nan(""));
  QCOMPARE(sim.time_s(), 0.0);
}

void TestSimulation::runUntilReachesTime() {
  Simulation sim(hall());
  QSignalSpy odometry(&sim.robot(), &hw::Robot::odometryChanged);
  sim.runUntil(1.0, 0.3);
  QCOMPARE(sim.time_s(), 1.0);
  QCOMPARE(odometry.size(), 4);  // 0.3, 0.6, 0.9, 1.0
}

void TestSimulation::holdsAnyCamera() {
  bool destroyed = false;
  bool robotAlive = false;
  {
    Simulation sim(hall());
    QVERIFY(!sim.camera());
    sim.setCamera(std::make_unique<ProbeCamera>(sim, &destroyed, &robotAlive));
    QVERIFY(sim.camera());
    QCOMPARE(sim.camera()->uri(), QStringLiteral("probe:"));
    sim.step(0.25);
    const auto frame = sim.camera()->grab();
    QVERIFY(frame);
    QCOMPARE(frame->t_s, 0.25);
  }
  QVERIFY(destroyed);
  QVERIFY(robotAlive);  // the camera goes first, so it may use the robot to the end
}

QTEST_GUILESS_MAIN(TestSimulation)
#include "tst_simulation.moc"
