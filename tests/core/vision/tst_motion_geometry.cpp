// The motion estimate on exact (and noisy) correspondences of projected random 3D points: the
// sign and value of φ, the relative yaw, the uncalibrated path, outliers and degenerate views.
#include <QTest>
#include <opencv2/calib3d.hpp>

#include "core/vision/MotionEstimator.h"
#include "core/vision/PaperCamera.h"
#include "tests/core/vision/VisionScene.h"

using namespace retrace;
using namespace retrace::vision;
using retrace::test::ScenePose;

Q_DECLARE_METATYPE(retrace::test::ScenePose)

namespace {

struct Pair {
  test::Correspondences points;
  ScenePose current, reference;
};

/// Landmarks 2–8 m ahead of the current camera, seen by both cameras.
Pair makePair(const CameraModel& camera, ScenePose current, ScenePose reference,
              double noise_px = 0.0, unsigned seed = 11) {
  const auto landmarks = test::landmarksInView(camera, current, 400, 2.0, 8.0, seed);
  return {test::correspond(camera, landmarks, current, reference, noise_px, seed + 1), current,
          reference};
}

double wrap(double deg) { return std::remainder(deg, 360.0); }

}  // namespace

class TestMotionGeometry : public QObject {
  Q_OBJECT

 private slots:
  void pixelScaleFollowsTheFocalLength() {
    QVERIFY(std::abs(pixelScale(paperCamera()) - 1.0) < 1e-3);
    const CameraModel vga = CameraModel::fromFov(640, 480, kPaperHfov_deg, kPaperVfov_deg);
    QVERIFY(std::abs(pixelScale(vga) - 2.0) < 2e-3);
    const CameraModel nominal = nominalCamera(1282, 1110);
    QCOMPARE(nominal.fx_px, nominal.fy_px);
    QVERIFY(std::abs(2.0 * std::atan(0.5 * 1282 / nominal.fx_px) * 180.0 / M_PI - 62.2) < 1e-9);
    QCOMPARE(nominal.cx_px, 640.5);
  }

  void recoversPhiAndYaw_data() {
    QTest::addColumn<ScenePose>("current");
    QTest::addColumn<ScenePose>("reference");
    QTest::addColumn<int>("phiSign");
    const ScenePose origin;
    QTest::newRow("ahead-left") << origin << ScenePose{-0.6, 1.0, 0.0} << -1;
    QTest::newRow("ahead-left, ref turned right") << origin << ScenePose{-0.6, 1.0, 15.0} << -1;
    QTest::newRow("ahead-left, ref turned left") << origin << ScenePose{-0.5, 1.2, -20.0} << -1;
    QTest::newRow("ahead-right") << origin << ScenePose{0.6, 1.0, 0.0} << 1;
    QTest::newRow("ahead-right, ref turned right") << origin << ScenePose{0.6, 1.0, 20.0} << 1;
    QTest::newRow("ahead-right, ref turned left") << origin << ScenePose{0.4, 1.2, -15.0} << 1;
    QTest::newRow("far ahead-right, small angle") << origin << ScenePose{0.15, 1.5, 5.0} << 1;
    QTest::newRow("right sideways") << origin << ScenePose{0.8, 0.0, 0.0} << 1;
    QTest::newRow("left sideways") << origin << ScenePose{-0.8, 0.0, 0.0} << -1;
    QTest::newRow("current turned right, waypoint left of it")
        << ScenePose{0.3, -0.5, 25.0} << ScenePose{0.0, 0.6, 0.0} << -1;
    QTest::newRow("current turned left, waypoint right of it")
        << ScenePose{-0.3, -0.5, -25.0} << ScenePose{0.0, 0.6, 0.0} << 1;
  }

  void recoversPhiAndYaw() {
    QFETCH(ScenePose, current);
    QFETCH(ScenePose, reference);
    QFETCH(int, phiSign);
    const CameraModel camera = paperCamera();
    const Pair pair = makePair(camera, current, reference);
    QVERIFY(pair.points.current.size() > 100);
    const MotionResult r = estimateMotion(pair.points.current, pair.points.reference, &camera);
    const MotionEstimate& e = r.estimate;
    QVERIFY2(e.geometryValid, qPrintable(describeProblem(r.problem)));
    QVERIFY(e.calibrated);
    QCOMPARE(r.problem, MotionProblem::None);
    QCOMPARE(e.matches, int(pair.points.current.size()));
    QCOMPARE(e.inliers, e.matches);
    const double phi = test::expectedPhiDeg(current, reference);
    const double yaw = reference.yaw_deg - current.yaw_deg;
    QVERIFY2((e.phi_deg > 0) == (phiSign > 0), qPrintable(QString::number(e.phi_deg)));
    QVERIFY2(std::abs(wrap(e.phi_deg - phi)) < 1.0,
             qPrintable(QStringLiteral("phi %1 expected %2").arg(e.phi_deg).arg(phi)));
    QVERIFY2(std::abs(wrap(e.yaw_deg - yaw)) < 1.0,
             qPrintable(QStringLiteral("yaw %1 expected %2").arg(e.yaw_deg).arg(yaw)));

    // The same with 0.5 px of noise on every coordinate: within a few degrees.
    const Pair noisy = makePair(camera, current, reference, 0.5);
    const MotionResult n = estimateMotion(noisy.points.current, noisy.points.reference, &camera);
    qInfo("noisy: phi %.2f° (true %.2f°), yaw %.2f° (true %.2f°), %d/%d inliers",
          n.estimate.phi_deg, phi, n.estimate.yaw_deg, yaw, n.estimate.inliers, n.estimate.matches);
    QVERIFY(n.estimate.geometryValid);
    QCOMPARE(n.problem, MotionProblem::None);
    QVERIFY(n.estimate.inliers > 0.8 * n.estimate.matches);
    QVERIFY2(
        std::abs(wrap(n.estimate.phi_deg - phi)) < 2.0,
        qPrintable(QStringLiteral("noisy phi %1 expected %2").arg(n.estimate.phi_deg).arg(phi)));
    QVERIFY2(
        std::abs(wrap(n.estimate.yaw_deg - yaw)) < 1.0,
        qPrintable(QStringLiteral("noisy yaw %1 expected %2").arg(n.estimate.yaw_deg).arg(yaw)));

    // Uncalibrated: F for the inliers, E = Kᵀ F K with a nominal camera, the same sign of φ even
    // when the nominal focal length is 15 % off.
    MotionParams params;
    params.nominalCamera = camera;
    const MotionResult u =
        estimateMotion(noisy.points.current, noisy.points.reference, nullptr, params);
    QVERIFY(u.estimate.geometryValid);
    QVERIFY(!u.estimate.calibrated);
    QVERIFY2(
        std::abs(wrap(u.estimate.phi_deg - phi)) < 5.0,
        qPrintable(
            QStringLiteral("uncalibrated phi %1 expected %2").arg(u.estimate.phi_deg).arg(phi)));
    params.nominalCamera.fx_px *= 1.15;
    params.nominalCamera.fy_px *= 1.15;
    const MotionResult off =
        estimateMotion(noisy.points.current, noisy.points.reference, nullptr, params);
    QVERIFY(off.estimate.geometryValid);
    QVERIFY2((off.estimate.phi_deg > 0) == (phiSign > 0),
             qPrintable(QString::number(off.estimate.phi_deg)));

    // MAGSAC is a drop-in alternative.
    MotionParams magsac;
    magsac.method = RobustMethod::Magsac;
    const MotionResult m =
        estimateMotion(noisy.points.current, noisy.points.reference, &camera, magsac);
    QVERIFY(m.estimate.geometryValid);
    QVERIFY2(
        std::abs(wrap(m.estimate.phi_deg - phi)) < 3.0,
        qPrintable(QStringLiteral("magsac phi %1 expected %2").arg(m.estimate.phi_deg).arg(phi)));
  }

  void meansAreOverTheInliers() {
    const CameraModel camera = paperCamera();
    const Pair pair = makePair(camera, {}, {0.4, 1.0, 10.0}, 0.3);
    const int good = int(pair.points.current.size());
    std::vector<cv::Point2f> cur = pair.points.current, ref = pair.points.reference;
    // 30 % gross outliers: random pairs of pixels.
    cv::RNG rng(5);
    for (int i = 0; i < good * 3 / 7; ++i) {
      cur.emplace_back(rng.uniform(0.f, 319.f), rng.uniform(0.f, 239.f));
      ref.emplace_back(rng.uniform(0.f, 319.f), rng.uniform(0.f, 239.f));
    }
    const MotionResult r = estimateMotion(cur, ref, &camera);
    QVERIFY(r.estimate.geometryValid);
    QCOMPARE(r.estimate.matches, int(cur.size()));
    int goodKept = 0, badKept = 0;
    for (size_t i = 0; i < cur.size(); ++i)
      (i < size_t(good) ? goodKept : badKept) += r.inlierMask[i];
    QVERIFY2(goodKept > 0.9 * good, qPrintable(QString::number(goodKept)));
    QVERIFY2(badKept < 0.05 * (cur.size() - good), qPrintable(QString::number(badKept)));
    QCOMPARE(r.estimate.inliers, goodKept + badKept);
    const Displacement d = meanDisplacement(cur, ref, r.inlierMask);
    QCOMPARE(r.estimate.mean_du_px, d.mean_du_px);
    QCOMPARE(r.estimate.mean_dv_px, d.mean_dv_px);
    QCOMPARE(r.estimate.mean_duv_px, d.mean_duv_px);
    QCOMPARE(r.estimate.median_du_px, d.median_du_px);
    const double phi = test::expectedPhiDeg({}, {0.4, 1.0, 10.0});
    QVERIFY2(std::abs(r.estimate.phi_deg - phi) < 2.0,
             qPrintable(QString::number(r.estimate.phi_deg)));
  }

  void tooFewCorrespondencesGiveNoGeometry() {
    const CameraModel camera = paperCamera();
    const Pair pair = makePair(camera, {}, {0.3, 1.0, 0.0});
    std::vector<cv::Point2f> cur(pair.points.current.begin(), pair.points.current.begin() + 7);
    std::vector<cv::Point2f> ref(pair.points.reference.begin(), pair.points.reference.begin() + 7);
    const MotionResult r = estimateMotion(cur, ref, &camera);
    QVERIFY(!r.estimate.geometryValid);
    QCOMPARE(r.problem, MotionProblem::TooFewMatches);
    QCOMPARE(r.estimate.matches, 7);
    QCOMPARE(r.estimate.inliers, 0);
    // The means still describe the matches, all of them.
    QCOMPARE(r.estimate.mean_dv_px, meanDisplacement(cur, ref).mean_dv_px);
    QVERIFY(r.estimate.mean_dv_px > 0.0);

    MotionParams eight;
    eight.minCorrespondences = 7;  // the parameter is honoured
    QVERIFY(estimateMotion(cur, ref, &camera, eight).estimate.geometryValid);
    QVERIFY(!estimateMotion(std::vector<cv::Point2f>{}, {}, &camera).estimate.geometryValid);
    QCOMPARE(estimateMotion(cur, std::vector<cv::Point2f>{}, &camera).problem,
             MotionProblem::SizeMismatch);
  }

  void pureRotationIsAShortBaseline_data() {
    QTest::addColumn<double>("yaw_deg");
    QTest::addColumn<double>("noise_px");
    QTest::newRow("10° right, exact") << 10.0 << 0.0;
    QTest::newRow("25° left, exact") << -25.0 << 0.0;
    QTest::newRow("15° right, 0.5 px noise") << 15.0 << 0.5;
  }

  void pureRotationIsAShortBaseline() {
    QFETCH(double, yaw_deg);
    QFETCH(double, noise_px);
    const CameraModel camera = paperCamera();
    const Pair pair = makePair(camera, {}, {0.0, 0.0, yaw_deg}, noise_px);
    const MotionResult r = estimateMotion(pair.points.current, pair.points.reference, &camera);
    QVERIFY(r.estimate.geometryValid);
    QCOMPARE(r.problem, MotionProblem::ShortBaseline);
    QVERIFY(r.shortBaseline());
    QCOMPARE(r.estimate.phi_deg, 0.0);  // not noise
    QVERIFY2(std::abs(r.estimate.yaw_deg - yaw_deg) < 0.5,
             qPrintable(QString::number(r.estimate.yaw_deg)));
    QVERIFY(r.estimate.inliers > 0.9 * r.estimate.matches);
    // Turning right moves the scene left in the image: the reference sees it further left.
    QVERIFY((r.estimate.median_du_px > 0) == (yaw_deg > 0));

    // A real baseline of 30 cm with the same noise is not short.
    const Pair moved = makePair(camera, {}, {0.3, 0.0, yaw_deg}, noise_px);
    const MotionResult m = estimateMotion(moved.points.current, moved.points.reference, &camera);
    QCOMPARE(m.problem, MotionProblem::None);
    QVERIFY(m.estimate.phi_deg > 60.0);
  }

  void undistortsWithTheCamerasRadialDistortion() {
    CameraModel camera = paperCamera();
    camera.k1 = -0.25;
    camera.k2 = 0.05;
    const ScenePose reference{0.5, 1.0, 10.0};
    const auto landmarks = test::landmarksInView(camera, {}, 300, 2.0, 8.0, 3, 0.8);
    const cv::Matx33d K(camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1);
    std::vector<cv::Point3d> a, b;
    for (const auto& p : landmarks) {
      const cv::Point3d qa = test::toCamera(p, {}), qb = test::toCamera(p, reference);
      if (qb.z < 0.5 || std::abs(qb.x / qb.z) > 0.5 || std::abs(qb.y / qb.z) > 0.35) continue;
      a.push_back(qa);
      b.push_back(qb);
    }
    std::vector<cv::Point2d> da, db;
    const cv::Vec4d dist(camera.k1, camera.k2, 0, 0);
    cv::projectPoints(a, cv::Vec3d(), cv::Vec3d(), K, dist, da);
    cv::projectPoints(b, cv::Vec3d(), cv::Vec3d(), K, dist, db);
    const std::vector<cv::Point2f> pa(da.begin(), da.end()), pb(db.begin(), db.end());
    const double phi = test::expectedPhiDeg({}, reference);
    const MotionResult r = estimateMotion(pa, pb, &camera);
    QVERIFY(r.estimate.geometryValid);
    QVERIFY2(std::abs(r.estimate.phi_deg - phi) < 1.0,
             qPrintable(QString::number(r.estimate.phi_deg)));
    QVERIFY(std::abs(r.estimate.yaw_deg - 10.0) < 1.0);
    // Ignoring the distortion gives a visibly worse direction.
    CameraModel pinhole = camera;
    pinhole.k1 = pinhole.k2 = 0.0;
    const MotionResult wrong = estimateMotion(pa, pb, &pinhole);
    QVERIFY(!wrong.estimate.geometryValid || wrong.estimate.inliers < r.estimate.inliers ||
            std::abs(wrong.estimate.phi_deg - phi) > std::abs(r.estimate.phi_deg - phi));
  }

  void scalesThresholdsWithTheFocalLength() {
    // The same scene at 640×480 with twice the pixel noise behaves like 320×240 with the noise.
    const CameraModel small = paperCamera();
    const CameraModel large = small.scaledTo(640, 480);
    const ScenePose reference{0.4, 1.0, 5.0};
    const Pair a = makePair(small, {}, reference, 0.4, 21);
    const Pair b = makePair(large, {}, reference, 0.8, 21);
    const MotionResult ra = estimateMotion(a.points.current, a.points.reference, &small);
    const MotionResult rb = estimateMotion(b.points.current, b.points.reference, &large);
    QVERIFY(ra.estimate.geometryValid && rb.estimate.geometryValid);
    const double fa = double(ra.estimate.inliers) / ra.estimate.matches;
    const double fb = double(rb.estimate.inliers) / rb.estimate.matches;
    QVERIFY2(std::abs(fa - fb) < 0.05, qPrintable(QStringLiteral("%1 vs %2").arg(fa).arg(fb)));
    QVERIFY(std::abs(rb.estimate.mean_dv_px / ra.estimate.mean_dv_px - 2.0) < 0.1);
  }
};

QTEST_GUILESS_MAIN(TestMotionGeometry)
#include "tst_motion_geometry.moc"
