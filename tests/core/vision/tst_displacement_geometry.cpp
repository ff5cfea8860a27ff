// The paper's claims about the displacement of correspondences (Eqs. 8–14), stated precisely and
// checked on projected random landmarks: where mean |Δv| is zero, where it grows, and why |Δu|
// dominates |Δv| for a pure rotation.
#include <QTest>

#include "core/vision/MotionEstimator.h"
#include "core/vision/PaperCamera.h"
#include "tests/core/vision/VisionScene.h"

using namespace retrace;
using namespace retrace::vision;
using retrace::test::ScenePose;

namespace {

const CameraModel kCamera = paperCamera();
const ScenePose kWaypoint;  // the reference camera: origin, heading 0

/// Landmarks inside the waypoint's view, 1.5 m and more beyond it (the paper's Table II set-up).
std::vector<cv::Point3d> scene(unsigned seed = 1) {
  return test::landmarksInView(kCamera, kWaypoint, 300, 1.5, 5.5, seed);
}

Displacement displacementAt(const std::vector<cv::Point3d>& landmarks, const ScenePose& pose) {
  const auto c = test::correspond(kCamera, landmarks, pose, kWaypoint);
  return meanDisplacement(c.current, c.reference);
}

ScenePose facing(double x, double z, double targetX, double targetZ) {
  return {x, z, test::toDeg(std::atan2(targetX - x, targetZ - z))};
}

}  // namespace

class TestDisplacementGeometry : public QObject {
  Q_OBJECT

 private slots:
  // (a) At the waypoint with the waypoint's heading both displacements vanish, through the whole
  // estimator too (which then reports a baseline too short for φ).
  void atTheWaypointWithItsHeadingBothAreZero() {
    const auto landmarks = scene();
    const auto c = test::correspond(kCamera, landmarks, kWaypoint, kWaypoint);
    QVERIFY(c.current.size() > 250);
    const MotionResult r = estimateMotion(c.current, c.reference, &kCamera);
    QVERIFY(r.estimate.mean_du_px <= 1e-9);
    QVERIFY(r.estimate.mean_dv_px <= 1e-9);
    QCOMPARE(r.estimate.matches, int(c.current.size()));
    QVERIFY(r.shortBaseline() || !r.estimate.geometryValid);
    QCOMPARE(r.estimate.phi_deg, 0.0);
  }

  // (b) Eqs. 10–11: at the waypoint but turned by θ, every landmark seen in both views has
  // |Δv| / |Δu| = |tan ε| · |tan α + cot θ − csc θ| / (tan² α + 1) < 1, so |Δu| > |Δv|, for every
  // θ up to the full field of view. Δv is not zero there: the heading changes each depth.
  void pureRotationMovesUMoreThanV_data() {
    QTest::addColumn<double>("theta_deg");
    for (double t : {-60.0, -45.0, -30.0, -15.0, -5.0, -1.0, 1.0, 5.0, 15.0, 30.0, 45.0, 60.0}) {
      QTest::newRow(qPrintable(QStringLiteral("%1°").arg(t))) << t;
    }
  }

  void pureRotationMovesUMoreThanV() {
    QFETCH(double, theta_deg);
    const double theta = test::toRad(theta_deg);
    const auto landmarks = test::landmarksInView(kCamera, kWaypoint, 2000, 0.5, 20.0, 3, 1.0);
    const auto c = test::correspond(kCamera, landmarks, {0.0, 0.0, theta_deg}, kWaypoint);
    QVERIFY(c.current.size() >= 20);
    for (size_t i = 0; i < c.current.size(); ++i) {
      // Here "current" is the turned camera; the paper's (u, v) are the waypoint's.
      const double du = std::abs(c.referenceExact[i].x - c.currentExact[i].x);
      const double dv = std::abs(c.referenceExact[i].y - c.currentExact[i].y);
      QVERIFY2(du > dv, qPrintable(QStringLiteral("|Δu| %1 |Δv| %2").arg(du).arg(dv)));
      const double tanA = (c.referenceExact[i].x - kCamera.cx_px) / kCamera.fx_px;
      const double tanE = (c.referenceExact[i].y - kCamera.cy_px) / kCamera.fy_px;
      const double ratio = std::abs(tanE) *
                           std::abs(tanA + 1.0 / std::tan(theta) - 1.0 / std::sin(theta)) /
                           (tanA * tanA + 1.0);
      // Eq. 10–11 are in focal-length units; our pixels are not square (fx ≠ fy).
      const double predicted = ratio * kCamera.fy_px / kCamera.fx_px;
      QVERIFY2(std::abs(dv / du - predicted) < 1e-6,
               qPrintable(QStringLiteral("%1 vs %2").arg(dv / du).arg(predicted)));
      QVERIFY(ratio < 0.75);  // the paper's bound for its camera
    }
    const Displacement d = meanDisplacement(c.current, c.reference);
    QVERIFY(d.mean_du_px > d.mean_dv_px);
    QVERIFY(d.mean_dv_px > 0.0);
  }

  // (c) Along the forward axis, behind the waypoint (facing it) and past it, mean |Δv| is zero
  // at the waypoint and grows strictly with the distance.
  void growsAlongTheForwardAxis_data() {
    QTest::addColumn<double>("direction");
    QTest::newRow("behind, approaching") << -1.0;
    QTest::newRow("past the waypoint") << 1.0;
  }

  void growsAlongTheForwardAxis() {
    QFETCH(double, direction);
    const auto landmarks = scene();
    double previous = displacementAt(landmarks, kWaypoint).mean_dv_px;
    QCOMPARE(previous, 0.0);
    for (double d = 0.1; d <= 1.0 + 1e-9; d += 0.1) {
      const double dv = displacementAt(landmarks, {0.0, direction * d, 0.0}).mean_dv_px;
      QVERIFY2(dv > previous,
               qPrintable(QStringLiteral("at %1 m: %2 ≤ %3").arg(d).arg(dv).arg(previous)));
      previous = dv;
    }
  }

  // (c) The paper's Fig. 6 protocol: the robot faces the waypoint. Along each ray from behind the
  // waypoint mean |Δv| grows strictly with the distance.
  void growsAlongRaysFacingTheWaypoint_data() {
    QTest::addColumn<double>("bearing_deg");
    for (double b : {-45.0, -30.0, -15.0, 0.0, 15.0, 30.0, 45.0}) {
      QTest::newRow(qPrintable(QStringLiteral("%1°").arg(b))) << b;
    }
  }

  void growsAlongRaysFacingTheWaypoint() {
    QFETCH(double, bearing_deg);
    const auto landmarks = scene(2);
    const double b = test::toRad(bearing_deg);
    double previous = -1.0;
    for (double r = 0.1; r <= 2.0 + 1e-9; r += 0.1) {
      const ScenePose pose = facing(r * std::sin(b), -r * std::cos(b), 0.0, 0.0);
      const Displacement d = displacementAt(landmarks, pose);
      QVERIFY(d.count >= 20);
      QVERIFY2(
          d.mean_dv_px > previous,
          qPrintable(QStringLiteral("at %1 m: %2 ≤ %3").arg(r).arg(d.mean_dv_px).arg(previous)));
      previous = d.mean_dv_px;
    }
  }

  // (c) Along the lateral axis the answer depends on the heading. Facing the scene (its centre),
  // mean |Δv| grows strictly with the lateral offset on either side.
  void growsAlongTheLateralAxisFacingTheScene_data() {
    QTest::addColumn<double>("side");
    QTest::newRow("left") << -1.0;
    QTest::newRow("right") << 1.0;
  }

  void growsAlongTheLateralAxisFacingTheScene() {
    QFETCH(double, side);
    const auto landmarks = scene(3);
    double previous = 0.0;
    for (double d = 0.1; d <= 1.0 + 1e-9; d += 0.1) {
      const double dv = displacementAt(landmarks, facing(side * d, 0.0, 0.0, 3.5)).mean_dv_px;
      QVERIFY2(dv > previous,
               qPrintable(QStringLiteral("at %1 m: %2 ≤ %3").arg(d).arg(dv).arg(previous)));
      previous = dv;
    }
  }

  // Eq. 12 with θ_C = 0 reduces to Z_C = 0: with the waypoint's heading, every position on the
  // lateral axis keeps every depth, so Δv is exactly zero there while Δu is not. Mean |Δv| alone
  // cannot see a lateral offset; φ has to remove it on the way in.
  void isBlindToALateralOffsetWithTheWaypointsHeading() {
    const auto landmarks = scene(4);
    for (double x : {-0.5, -0.2, 0.2, 0.5}) {
      const Displacement d = displacementAt(landmarks, {x, 0.0, 0.0});
      QVERIFY(d.count > 100);
      QVERIFY(d.mean_dv_px <= 1e-9);
      QVERIFY(d.mean_du_px > 5.0);
    }
  }

  // Eqs. 12–14: the positions where one landmark L_k keeps its row (Δv_k = 0) while the robot
  // sees it are those where its depth equals Z_k: distance R from L_k with L_k at bearing
  // β = arccos(Z_k / R), an annulus Z_k ≤ R ≤ Z_k / cos(FOV/2) around it; the waypoint lies in
  // every annulus, which is why all of them intersect there.
  void zeroDvOfOneLandmarkFormsAnAnnulus() {
    const auto landmarks = scene(5);
    const double halfFov = std::atan((kCamera.width - 1) / 2.0 / kCamera.fx_px);
    for (const cv::Point3d& L : landmarks) {
      const double rIn = L.z;
      const double rOut = L.z / std::cos(halfFov);
      const double toWaypoint = std::hypot(L.x, L.z);
      QVERIFY(toWaypoint >= rIn - 1e-12 && toWaypoint <= rOut + 1e-12);
      const auto v0 = test::project(kCamera, test::toCamera(L, kWaypoint));
      QVERIFY(v0);
      for (double f : {0.0, 0.3, 0.7, 0.99}) {
        const double R = rIn + f * (rOut - rIn);
        const double beta = std::acos(std::min(1.0, L.z / R));
        for (double side : {-1.0, 1.0}) {
          // Stand R away from L along direction psi, and turn so that L sits at bearing beta.
          const double psi = test::toRad(20.0) * side;  // any approach direction
          const cv::Point2d robot(L.x - R * std::sin(psi), L.z - R * std::cos(psi));
          const ScenePose pose{robot.x, robot.y, test::toDeg(psi - side * beta)};
          const cv::Point3d q = test::toCamera(L, pose);
          QVERIFY(std::abs(q.z - L.z) < 1e-9);
          QVERIFY(std::abs(std::atan2(q.x, q.z)) <= halfFov + 1e-9);
          const auto v = test::project(kCamera, q);
          if (!v) continue;  // vertically out of view at this distance
          QVERIFY(std::abs(v->y - v0->y) < 1e-9);
        }
      }
      // Beyond R_out the depth can equal Z_k only with L outside the field of view.
      QVERIFY(std::acos(L.z / (rOut * 1.01)) > halfFov);
    }
  }
};

QTEST_GUILESS_MAIN(TestDisplacementGeometry)
#include "tst_displacement_geometry.moc"
