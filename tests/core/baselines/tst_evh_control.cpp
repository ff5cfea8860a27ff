// EVH's control law on synthetic data: the epipole kinematics of a unicycle behind a target
// camera, the cosine references, and the controller's steps.
#include <QTest>
#include <cmath>
#include <numbers>

#include "core/baselines/EvhController.h"

using namespace retrace::baselines;

namespace {
constexpr double kAlpha = 265.2;
constexpr double kRad = std::numbers::pi / 180.0;

/// The exact epipoles of a robot at (x, z) with heading th (rad, > 0 right), target camera at
/// the origin looking along +z.
void epipoles(double x, double z, double th, double* et, double* ec) {
  *et = kAlpha * x / z;
  const double n = -x * std::cos(th) + z * std::sin(th);
  const double d = -x * std::sin(th) - z * std::cos(th);
  *ec = kAlpha * n / d;
}
}  // namespace

class TestEvhControl : public QObject {
  Q_OBJECT

 private slots:
  void referenceFallsSmoothlyToZero() {
    double d0 = 1;
    QCOMPARE(evhReference(40.0, 0.0, 10.0, &d0), 40.0);
    QCOMPARE(d0, 0.0);
    double dHalf = 0;
    QVERIFY(std::abs(evhReference(40.0, 5.0, 10.0, &dHalf) - 20.0) < 1e-9);
    QVERIFY(std::abs(dHalf + 40.0 * std::numbers::pi / 20.0) < 1e-9);
    double dEnd = 1;
    QCOMPARE(evhReference(40.0, 12.0, 10.0, &dEnd), 0.0);
    QCOMPARE(dEnd, 0.0);
  }

  void lawTracksTheEpipoleKinematics() {
    // The commands make ė_t and ė_c what the law asked for, on the exact kinematics.
    const double x = -0.3, z = -1.5, th = 25 * kRad;
    double et, ec;
    epipoles(x, z, th, &et, &ec);
    EvhLawInput in;
    in.e_t = et, in.e_c = ec;
    in.e_t_ref = et * 0.9, in.de_t_ref = -3.0;
    in.e_c_ref = ec * 0.9, in.de_c_ref = -2.0;
    in.distance_m = std::hypot(x, z);
    double v, w;
    evhLinearizingControl(in, &v, &w);
    const double dt = 1e-4;
    double et2, ec2;
    epipoles(x + v * std::sin(th) * dt, z + v * std::cos(th) * dt, th + w * dt, &et2, &ec2);
    const double wantT = in.de_t_ref - (et - in.e_t_ref);
    const double wantC = in.de_c_ref - (ec - in.e_c_ref);
    // The law assumes z ≈ D ≈ the distance: within 15 % on this pose.
    QVERIFY2(std::abs((et2 - et) / dt - wantT) < 0.15 * std::abs(wantT) + 0.5,
             qPrintable(QString("de_t %1, wanted %2").arg((et2 - et) / dt).arg(wantT)));
    QVERIFY2(std::abs((ec2 - ec) / dt - wantC) < 0.15 * std::abs(wantC) + 0.5,
             qPrintable(QString("de_c %1, wanted %2").arg((ec2 - ec) / dt).arg(wantC)));
  }

  void controllerBringsTheRobotOntoTheAxis_data() {
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("z");
    QTest::addColumn<double>("heading_deg");
    QTest::newRow("left, straight") << -0.4 << -1.5 << 0.0;
    QTest::newRow("right, turned left") << 0.45 << -1.8 << -12.0;
    QTest::newRow("left, turned right") << -0.1 << -1.0 << 15.0;
    QTest::newRow("right, turned right") << 0.3 << -1.5 << 10.0;
  }

  void controllerBringsTheRobotOntoTheAxis() {
    QFETCH(double, x);
    QFETCH(double, z);
    QFETCH(double, heading_deg);
    EvhParameters p;
    p.distance_estimate_m = 1.5;
    EvhController c(p, kAlpha, 1);
    double th = heading_deg * kRad;
    const double dt = 0.05;
    bool translating = false;
    for (int i = 0; i < 2000 && c.state() != retrace::homing::HomingState::Finished; ++i) {
      EvhObservation o;
      o.matches = 100;
      o.geometryValid = std::hypot(x, z) > 0.05;
      epipoles(x, z, th, &o.e_target_px, &o.e_current_px);
      o.mean_duv_px = 400.0 * std::hypot(x, z);  // a displacement that is least at the target
      const auto d = c.step(i * dt, o);
      if (c.phase() == EvhController::Phase::Translate) translating = true;
      x += d.command.v_mps * std::sin(th) * dt;
      z += d.command.v_mps * std::cos(th) * dt;
      th += d.command.w_dps * kRad * dt;
    }
    QVERIFY(translating);
    QCOMPARE(c.state(), retrace::homing::HomingState::Finished);
    qInfo("ended at x %.3f m, z %.3f m, heading %.1f deg", x, z, th / kRad);
    QVERIFY2(std::abs(x) < 0.05, "not on the target's optical axis");
    QVERIFY2(std::abs(z) < 0.10, "not at the target");
    QVERIFY2(std::abs(th / kRad) < 6.0, "not facing along the axis");
  }

  void orientTurnsTheCurrentEpipoleOpposite() {
    // Robot left of the axis facing straight ahead: the target epipole is > 0, so EVH first
    // turns right (on the spot) to bring the current epipole below zero.
    EvhController c(EvhParameters{}, kAlpha, 1);
    EvhObservation o;
    o.matches = 100;
    o.geometryValid = true;
    epipoles(-0.4, -1.5, 0.0, &o.e_target_px, &o.e_current_px);
    const auto d = c.step(0.0, o);
    QCOMPARE(c.phase(), EvhController::Phase::Orient);
    QCOMPARE(d.command.v_mps, 0.0);
    QVERIFY(d.command.w_dps > 0);
  }

  void neverDrivesBlind() {
    EvhParameters p;
    EvhController c(p, kAlpha, 1);
    EvhObservation o;
    o.matches = 3;
    QCOMPARE(c.step(0.0, o).command.v_mps, 0.0);
    QCOMPARE(c.step(1.0, o).command.v_mps, 0.0);
    c.step(p.lost_after_s + 0.5, o);
    QCOMPARE(c.state(), retrace::homing::HomingState::Lost);
  }
};

QTEST_GUILESS_MAIN(TestEvhControl)
#include "tst_evh_control.moc"
