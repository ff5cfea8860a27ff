// The planar-motion fit (yaw about the vertical axis, travel in the floor plane) on projected 3D
// points: it recovers φ and yaw exactly, tolerates outliers, and stays steady in front of a single
// wall, where the general five-point essential matrix is ill-conditioned.
#include <QTest>
#include <cmath>

#include "core/vision/MotionEstimator.h"
#include "core/vision/PaperCamera.h"
#include "core/vision/PlanarMotion.h"
#include "tests/core/vision/VisionScene.h"

using namespace retrace;
using namespace retrace::vision;
using retrace::test::ScenePose;

namespace {
double wrap(double deg) { return std::remainder(deg, 360.0); }

/// Landmarks on a wall facing the reference camera, `distance_m` ahead of it.
std::vector<cv::Point3d> wall(double distance_m, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-1.6, 1.6), y(-0.4, 0.9);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < count; ++i) points.emplace_back(x(rng), y(rng), distance_m);
  return points;
}
}  // namespace

class TestPlanarMotion : public QObject {
  Q_OBJECT

 private slots:
  void essentialMatrixOfAPlanarMotionHoldsForExactPoints() {
    const PlanarMotion m{0.2, -0.7};
    const cv::Matx33d E = planarEssential(m);
    const cv::Matx33d R = planarRotation(m.theta_rad);
    const cv::Vec3d t = planarTranslation(m.alpha_rad);
    for (const cv::Vec3d& X : {cv::Vec3d(0.3, -0.2, 4.0), cv::Vec3d(-1.0, 0.5, 2.5)}) {
      const cv::Vec3d x1 = X * (1.0 / X[2]);
      const cv::Vec3d Y = R * X + t;
      const cv::Vec3d x2 = Y * (1.0 / Y[2]);
      QVERIFY(std::abs(x2.dot(E * x1)) < 1e-12);
    }
  }

  void recoversPhiAndYawWithOutliers() {
    const CameraModel camera = paperCamera();
    const ScenePose current{-0.3, -1.2, 8.0}, reference{0.0, 0.0, 0.0};
    const auto landmarks = test::landmarksInView(camera, current, 300, 2.0, 8.0, 5);
    test::Correspondences c = test::correspond(camera, landmarks, current, reference, 0.5, 6);
    // A third of the correspondences are wrong matches.
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(0, 319), v(0, 239);
    for (size_t i = 0; i < c.reference.size(); i += 3) c.reference[i] = {u(rng), v(rng)};
    const MotionResult r = estimateMotion(c.current, c.reference, &camera);
    QVERIFY2(r.estimate.geometryValid, qPrintable(describeProblem(r.problem)));
    const double phi = test::expectedPhiDeg(current, reference);
    const double yaw = reference.yaw_deg - current.yaw_deg;
    QVERIFY2(std::abs(wrap(r.estimate.phi_deg - phi)) < 1.5,
             qPrintable(QString("phi %1, true %2").arg(r.estimate.phi_deg).arg(phi)));
    QVERIFY2(std::abs(wrap(r.estimate.yaw_deg - yaw)) < 0.3,
             qPrintable(QString("yaw %1, true %2").arg(r.estimate.yaw_deg).arg(yaw)));
    QVERIFY(r.estimate.inliers < int(c.current.size()) * 3 / 4);  // the outliers were found
    QVERIFY(r.estimate.inliers > int(c.current.size()) / 2);
  }

  void staysSteadierInFrontOfOneWall() {
    // Twenty noisy views of a wall 3 m ahead, from 0.8 m behind the waypoint and 10 cm to the
    // left, turned 4°. A wall facing the camera nearly confounds a sideways step with a turn, so
    // φ is hard for any estimator; the planar fit, with two unknowns instead of five, is the
    // steadier one, and its derotated mean |Δv| (the arrival signal) scatters far less, because
    // no pitch or roll noise is carried into v.
    const CameraModel camera = paperCamera();
    const ScenePose current{-0.1, -0.8, 4.0}, reference{0.0, 0.0, 0.0};
    const double phi = test::expectedPhiDeg(current, reference);
    MotionParams general;
    general.planar = false;
    std::vector<double> planarPhi, generalPhi, planarDv, generalDv;
    for (unsigned seed = 1; seed <= 20; ++seed) {
      const test::Correspondences c =
          test::correspond(camera, wall(3.0, 150, seed), current, reference, 0.7, seed + 100);
      QVERIFY(c.current.size() > 60);
      const MotionResult p = estimateMotion(c.current, c.reference, &camera);
      const MotionResult g = estimateMotion(c.current, c.reference, &camera, general);
      QVERIFY(p.estimate.geometryValid);
      QVERIFY(g.estimate.geometryValid);
      planarPhi.push_back(std::abs(wrap(p.estimate.phi_deg - phi)));
      generalPhi.push_back(std::abs(wrap(g.estimate.phi_deg - phi)));
      planarDv.push_back(p.estimate.mean_dv_derotated_px);
      generalDv.push_back(g.estimate.mean_dv_derotated_px);
    }
    const auto mean = [](const std::vector<double>& v) {
      double s = 0.0;
      for (double x : v) s += x;
      return s / double(v.size());
    };
    const auto spread = [&](const std::vector<double>& v) {
      const double m = mean(v);
      double s = 0.0;
      for (double x : v) s += (x - m) * (x - m);
      return std::sqrt(s / double(v.size()));
    };
    qInfo(
        "in front of a wall: |phi error| mean %.2f° planar, %.2f° general; derotated mean |dv| "
        "%.2f ± %.2f px planar, %.2f ± %.2f px general",
        mean(planarPhi), mean(generalPhi), mean(planarDv), spread(planarDv), mean(generalDv),
        spread(generalDv));
    QVERIFY(mean(planarPhi) < mean(generalPhi));
    QVERIFY(spread(planarDv) < 0.5 * spread(generalDv));
  }

  void aKnownYawSteadiesPhiInFrontOfOneWall() {
    // Few matches on one wall, close to the waypoint (0.3 m behind it, 8 cm to the side): the
    // free fit trades yaw for sideways translation. With the yaw known (MVH's track_yaw), φ
    // alone is fitted, and its error drops.
    const CameraModel camera = paperCamera();
    const ScenePose current{-0.08, -0.3, 3.0}, reference{0.0, 0.0, 0.0};
    const double phi = test::expectedPhiDeg(current, reference);
    const double yaw = reference.yaw_deg - current.yaw_deg;
    double freeError = 0.0, knownError = 0.0;
    int trials = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
      const test::Correspondences c =
          test::correspond(camera, wall(2.5, 30, seed), current, reference, 0.7, seed + 300);
      const MotionResult free = estimateMotion(c.current, c.reference, &camera);
      if (free.problem != MotionProblem::None) continue;  // too short a baseline for φ
      MotionParams known;
      known.knownYaw_deg = yaw;
      const MotionResult fixed = estimateMotion(c.current, c.reference, &camera, known);
      QVERIFY(fixed.yawFixed);
      QCOMPARE(fixed.estimate.yaw_deg, yaw);
      QCOMPARE(fixed.freeYaw_deg, free.estimate.yaw_deg);
      freeError += std::abs(wrap(free.estimate.phi_deg - phi));
      knownError += std::abs(wrap(fixed.estimate.phi_deg - phi));
      ++trials;
    }
    QVERIFY2(trials >= 10, qPrintable(QString("%1 frames with a valid φ").arg(trials)));
    qInfo("one wall, 0.3 m behind: mean |phi error| %.2f° free, %.2f° with the yaw known",
          freeError / trials, knownError / trials);
    QVERIFY(knownError < 0.5 * freeError);
  }

  void aWrongKnownYawIsNotForcedWhereDepthsTellIt() {
    // Landmarks at 2–8 m: the matches fix the yaw themselves, and a prediction 4° off explains
    // too few of them; the free fit stands. (On one wall they cannot tell it: there the
    // prediction is only as good as the tracking that made it.)
    const CameraModel camera = paperCamera();
    const ScenePose current{-0.3, -1.2, 8.0}, reference{0.0, 0.0, 0.0};
    const double yaw = reference.yaw_deg - current.yaw_deg;
    const auto landmarks = test::landmarksInView(camera, current, 150, 2.0, 8.0, 5);
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const test::Correspondences c =
          test::correspond(camera, landmarks, current, reference, 0.5, seed);
      const MotionResult free = estimateMotion(c.current, c.reference, &camera);
      QCOMPARE(free.problem, MotionProblem::None);
      MotionParams right, wrong;
      right.knownYaw_deg = yaw;
      wrong.knownYaw_deg = yaw + 4.0;
      QVERIFY(estimateMotion(c.current, c.reference, &camera, right).yawFixed);
      const MotionResult refused = estimateMotion(c.current, c.reference, &camera, wrong);
      QVERIFY(!refused.yawFixed);
      QCOMPARE(refused.estimate.phi_deg, free.estimate.phi_deg);
      QCOMPARE(refused.estimate.yaw_deg, free.estimate.yaw_deg);
    }
  }
};

QTEST_GUILESS_MAIN(TestPlanarMotion)
#include "tst_planar_motion.moc"
