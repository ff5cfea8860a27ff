// The camera's mount from the motion between views: synthetic matches seen by a tilted, distorted
// camera on a robot that turns and drives with known motions (core/vision/MountEstimation).
#include <QTest>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <random>

#include "VisionScene.h"
#include "core/vision/CameraGeometry.h"
#include "core/vision/MountEstimation.h"

using namespace retrace;
using namespace retrace::vision;
using test::ScenePose;

namespace {

/// Landmarks all around the origin: `count` 2 … 8 m away, from the floor (0.45 m below the
/// camera) to 1.5 m above the camera, and half as many on the floor 0.8 … 3 m away; y down.
std::vector<cv::Point3d> landmarksAround(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < count; ++i) {
    const double azimuth = 2.0 * std::numbers::pi * unit(rng), r = 2.0 + 6.0 * unit(rng);
    points.emplace_back(r * std::sin(azimuth), -1.5 + 1.95 * unit(rng), r * std::cos(azimuth));
  }
  for (int i = 0; i < count / 2; ++i) {
    const double azimuth = 2.0 * std::numbers::pi * unit(rng), r = 0.8 + 2.2 * unit(rng);
    points.emplace_back(r * std::sin(azimuth), 0.45, r * std::cos(azimuth));
  }
  return points;
}

/// The pixels of the landmarks a tilted, distorted camera at `pose` sees (-1, -1 where it does
/// not), with Gaussian noise.
std::vector<cv::Point2f> view(const CameraModel& camera, const std::vector<cv::Point3d>& landmarks,
                              const ScenePose& pose, double noise_px, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, noise_px);
  const cv::Matx33d cameraFromRobot = robotFromCamera(camera.mount).t();
  const cv::Matx33d K(camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1);
  std::vector<cv::Point2f> out;
  for (const cv::Point3d& p : landmarks) {
    const cv::Point3d robot = test::toCamera(p, pose);
    const cv::Vec3d c = cameraFromRobot * cv::Vec3d(robot.x, robot.y, robot.z);
    const double lateral = std::hypot(c[0], c[1]);
    if (c[2] < 0.3 || lateral / c[2] > 1.0) {
      out.emplace_back(-1.f, -1.f);
      continue;
    }
    std::vector<cv::Point2d> pixel;
    cv::projectPoints(std::vector<cv::Point3d>{{c[0], c[1], c[2]}}, cv::Vec3d(), cv::Vec3d(), K,
                      distortionOf(camera), pixel);
    const cv::Point2d q = pixel.front() + cv::Point2d(noise(rng), noise(rng));
    const bool inside = q.x >= 0 && q.y >= 0 && q.x <= camera.width - 1 && q.y <= camera.height - 1;
    out.push_back(inside ? cv::Point2f(q) : cv::Point2f(-1.f, -1.f));
  }
  return out;
}

/// The motions of consecutive poses, from the landmarks both views see.
std::vector<ViewPairMotion> motionsAlong(const CameraModel& camera,
                                         const std::vector<ScenePose>& poses, double noise_px) {
  const std::vector<cv::Point3d> landmarks = landmarksAround(3000, 11);
  std::mt19937 rng(5);
  std::vector<ViewPairMotion> motions;
  for (size_t k = 1; k < poses.size(); ++k) {
    const auto a = view(camera, landmarks, poses[k - 1], noise_px, rng);
    const auto b = view(camera, landmarks, poses[k], noise_px, rng);
    std::vector<cv::Point2f> first, second;
    for (size_t i = 0; i < landmarks.size(); ++i) {
      if (a[i].x >= 0 && b[i].x >= 0) {
        first.push_back(a[i]);
        second.push_back(b[i]);
      }
    }
    if (const auto motion = viewPairMotion(first, second, camera)) motions.push_back(*motion);
  }
  return motions;
}

/// A teaching run: a turn on the spot in 10° steps, a straight leg in 0.25 m steps, a turn back.
std::vector<ScenePose> turnDriveTurn() {
  std::vector<ScenePose> poses;
  for (double yaw = 0; yaw <= 60; yaw += 10) poses.push_back({0, 0, yaw});
  const double h = test::toRad(60);
  for (int i = 1; i <= 6; ++i)
    poses.push_back({0.25 * i * std::sin(h), 0.25 * i * std::cos(h), 60});
  const ScenePose end = poses.back();
  for (double yaw = 50; yaw >= 0; yaw -= 10) poses.push_back({end.x_m, end.z_m, yaw});
  return poses;
}

CameraModel tiltedCamera(double pitch, double roll, double k1) {
  CameraModel camera = CameraModel::fromFov(320, 240, 62.2, 46.4);
  camera.k1 = k1;
  camera.mount.pitch_deg = pitch;
  camera.mount.roll_deg = roll;
  return camera;
}

}  // namespace

class MountEstimationTest : public QObject {
  Q_OBJECT

 private slots:
  void mountFromTurnsAndTravel_data() {
    QTest::addColumn<double>("pitch");
    QTest::addColumn<double>("roll");
    QTest::addColumn<double>("k1");
    QTest::newRow("pitch 10, roll 3") << 10.0 << 3.0 << 0.0;
    QTest::newRow("pitch 10, roll 3, k1 -0.15") << 10.0 << 3.0 << -0.15;
    QTest::newRow("pitch -5, roll -8, k1 0.05") << -5.0 << -8.0 << 0.05;
    QTest::newRow("level") << 0.0 << 0.0 << 0.0;
    QTest::newRow("pitch 30, roll 15") << 30.0 << 15.0 << 0.0;
  }

  /// Known turns and straight travel of a tilted camera give its mount within 0.2°.
  void mountFromTurnsAndTravel() {
    QFETCH(double, pitch);
    QFETCH(double, roll);
    QFETCH(double, k1);
    const CameraModel camera = tiltedCamera(pitch, roll, k1);
    CameraModel calibrated = camera;  // what the estimate knows: the lens, not the mount
    calibrated.mount = {};
    const std::vector<ViewPairMotion> motions =
        motionsAlong(camera, turnDriveTurn(), /*noise_px=*/0.5);
    QCOMPARE(int(motions.size()), int(turnDriveTurn().size()) - 1);
    const MountEstimate estimate = estimateMount(motions);
    QVERIFY2(estimate.mount, qPrintable(estimate.reason));
    qInfo(
        "pitch %.3f (true %g), roll %.3f (true %g), ±%.3f°, %d rotations, %d travels, %d "
        "rejected",
        estimate.mount->pitch_deg, pitch, estimate.mount->roll_deg, roll,
        estimate.mount->uncertainty_deg, estimate.rotations, estimate.travels, estimate.rejected);
    QCOMPARE(estimate.mount->source, CameraMount::Source::Estimated);
    QVERIFY(std::abs(estimate.mount->pitch_deg - pitch) < 0.2);
    QVERIFY(std::abs(estimate.mount->roll_deg - roll) < 0.2);
    QVERIFY(estimate.mount->uncertainty_deg > 0.0 && estimate.mount->uncertainty_deg < 0.5);
    // Nearly every 10° step of the turns and every 0.25 m step of the leg is used.
    QVERIFY(estimate.rotations >= 11 && estimate.rotations <= 13);
    QVERIFY(estimate.travels >= 5 && estimate.travels <= 7);
  }

  /// A turn on the spot is recognised as such (no direction of travel); a straight step's travel
  /// lies in the floor plane, along the heading.
  void turnsAndStepsAreTold() {
    const CameraModel camera = tiltedCamera(10, 3, -0.15);
    const std::vector<ViewPairMotion> turn = motionsAlong(camera, {{0, 0, 0}, {0, 0, 10}}, 0.5);
    QCOMPARE(int(turn.size()), 1);
    QVERIFY(!turn[0].travel);
    QVERIFY(std::abs(turn[0].angle_deg - 10.0) < 0.05);
    const cv::Vec3d down = robotFromCamera(camera.mount).t() * cv::Vec3d(0, 1, 0);
    QVERIFY(std::abs(std::abs(turn[0].axis.dot(down)) - 1.0) < 1e-4);
    const std::vector<ViewPairMotion> step = motionsAlong(camera, {{0, 0, 0}, {0, 0.25, 0}}, 0.5);
    QCOMPARE(int(step.size()), 1);
    QVERIFY(step[0].travel);
    const cv::Vec3d forward = robotFromCamera(camera.mount).t() * cv::Vec3d(0, 0, 1);
    QVERIFY2(std::abs(step[0].travel->dot(forward)) > std::cos(test::toRad(1.0)),
             qPrintable(QString::number(step[0].travel->dot(forward))));
    QVERIFY(step[0].angle_deg < 0.2);
  }

  /// Driving straight without turning leaves the roll open: no estimate, and the reason.
  void straightRouteLeavesTheRollOpen() {
    std::vector<ScenePose> poses;
    for (int i = 0; i <= 8; ++i) poses.push_back({0, 0.25 * i, 0});
    const MountEstimate estimate = estimateMount(motionsAlong(tiltedCamera(10, 3, 0), poses, 0.5));
    QVERIFY(!estimate.mount);
    QCOMPARE(estimate.rotations, 0);
    QVERIFY(estimate.travels >= 6);
    QVERIFY2(estimate.reason.contains("not its roll"), qPrintable(estimate.reason));
    QVERIFY(estimateMount({}).reason.contains("usable"));
  }

  /// A pair whose motion is wrong (a bad match set) is dropped, and the estimate stays true.
  void outlyingPairIsDropped() {
    const CameraModel camera = tiltedCamera(10, 3, 0);
    std::vector<ViewPairMotion> motions = motionsAlong(camera, turnDriveTurn(), 0.5);
    ViewPairMotion wrong;
    wrong.axis = cv::normalize(cv::Vec3d(0.5, 1.0, 0.3));
    wrong.angle_deg = 25.0;
    motions.push_back(wrong);
    const MountEstimate estimate = estimateMount(motions);
    QVERIFY2(estimate.mount, qPrintable(estimate.reason));
    QVERIFY(estimate.rejected >= 1);
    QVERIFY(std::abs(estimate.mount->pitch_deg - 10.0) < 0.2);
    QVERIFY(std::abs(estimate.mount->roll_deg - 3.0) < 0.2);
  }
};

QTEST_GUILESS_MAIN(MountEstimationTest)
#include "tst_mount_estimation.moc"
