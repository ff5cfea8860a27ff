// The geometry of a real camera on a robot: a lens that distorts and a mount that pitches and
// rolls. Exact correspondences of random landmarks through such a camera: the levelling round
// trip, the planar fit in the robot's frame (as good as a level camera's), and the model
// selection's verdicts: a motion off the floor plane and a planar scene are not answered with a
// confident wrong φ.
#include <QTest>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "core/vision/CameraGeometry.h"
#include "core/vision/MotionEstimator.h"
#include "core/vision/PaperCamera.h"
#include "tests/core/vision/VisionScene.h"

using namespace retrace;
using namespace retrace::vision;
using retrace::test::ScenePose;

Q_DECLARE_METATYPE(retrace::test::ScenePose)

namespace {

CameraModel mountedCamera(double pitch_deg, double roll_deg, double k1) {
  CameraModel c = paperCamera();
  c.k1 = k1;
  c.k2 = 0.02;
  c.p1 = 0.001;
  c.k3 = -0.01;
  c.mount.pitch_deg = pitch_deg;
  c.mount.roll_deg = roll_deg;
  return c;
}

/// The pixel a (tilted, distorting) camera at `pose` sees landmark `p` at; nothing outside.
std::optional<cv::Point2f> view(const CameraModel& c, const cv::Point3d& p, const ScenePose& pose,
                                const cv::Matx33d& extra = cv::Matx33d::eye()) {
  const cv::Point3d level = test::toCamera(p, pose);
  const cv::Vec3d inCamera =
      extra * (robotFromCamera(c.mount).t() * cv::Vec3d(level.x, level.y, level.z));
  if (inCamera[2] <= 0.1) return std::nullopt;
  // Far outside the field of view the lens polynomial folds back into the image; a real lens
  // never images those points.
  if (std::hypot(inCamera[0], inCamera[1]) > inCamera[2]) return std::nullopt;
  std::vector<cv::Point2d> image;
  const cv::Matx33d K(c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
  cv::projectPoints(std::vector<cv::Point3d>{cv::Point3d(inCamera[0], inCamera[1], inCamera[2])},
                    cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, distortionOf(c), image);
  const cv::Point2d uv = image.front();
  if (uv.x < 0 || uv.y < 0 || uv.x > c.width - 1 || uv.y > c.height - 1) return std::nullopt;
  return cv::Point2f(float(uv.x), float(uv.y));
}

struct Views {
  std::vector<cv::Point2f> current, reference;
};

Views mountedViews(const CameraModel& c, const std::vector<cv::Point3d>& landmarks,
                   const ScenePose& current, const ScenePose& reference,
                   const cv::Matx33d& currentExtra = cv::Matx33d::eye()) {
  Views v;
  for (const auto& p : landmarks) {
    const auto a = view(c, p, current, currentExtra);
    const auto b = view(c, p, reference);
    if (!a || !b) continue;
    v.current.push_back(*a);
    v.reference.push_back(*b);
  }
  return v;
}

cv::Matx33d rotationX(double deg) {
  const double a = test::toRad(deg);
  return {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)};
}

}  // namespace

class TestCameraMountGeometry : public QObject {
  Q_OBJECT

 private slots:
  void levellingIsInvertible() {
    const CameraModel c = mountedCamera(10.0, 3.0, -0.2);
    std::vector<cv::Point2f> pixels;
    for (int v = 10; v < c.height; v += 40) {
      for (int u = 10; u < c.width; u += 50) pixels.emplace_back(float(u), float(v));
    }
    const auto level = levelledPixels(pixels, c);
    for (size_t i = 0; i < pixels.size(); ++i) {
      const cv::Point2d back = cameraPixelOfLevelled(level[i], c);
      QVERIFY2(std::hypot(back.x - pixels[i].x, back.y - pixels[i].y) < 0.01,
               qPrintable(QString::number(i)));
    }
    // Looking down moves the levelled view up: the image centre sees below the horizon.
    const auto centre = levelledPixels({cv::Point2f(float(c.cx_px), float(c.cy_px))}, c);
    QVERIFY(centre[0].y > c.cy_px + 0.9 * c.fy_px * std::tan(test::toRad(10.0)));
    // A plain level camera's pixels come back unchanged.
    QCOMPARE(levelledPixels(pixels, paperCamera()), pixels);
  }

  void mountFromTheDownDirection() {
    for (const auto& [pitch, roll] :
         {std::pair{10.0, 3.0}, {-5.0, 0.0}, {0.0, -8.0}, {25.0, 12.0}}) {
      CameraMount m;
      m.pitch_deg = pitch;
      m.roll_deg = roll;
      const cv::Vec3d down = robotFromCamera(m).t() * cv::Vec3d(0, 1, 0);
      const CameraMount back = mountFromDown(3.0 * down);
      QVERIFY(std::abs(back.pitch_deg - pitch) < 1e-9 && std::abs(back.roll_deg - roll) < 1e-9);
    }
  }

  void tiltedCameraIsAsGoodAsALevelOne_data() {
    QTest::addColumn<ScenePose>("current");
    QTest::addColumn<ScenePose>("reference");
    QTest::newRow("ahead-left, turned") << ScenePose{} << ScenePose{-0.6, 1.0, 15.0};
    QTest::newRow("ahead-right") << ScenePose{} << ScenePose{0.4, 1.2, -10.0};
    QTest::newRow("sideways") << ScenePose{} << ScenePose{0.8, 0.0, 0.0};
    QTest::newRow("behind a turn") << ScenePose{0.3, -0.5, 25.0} << ScenePose{0.0, 0.6, 0.0};
  }

  void tiltedCameraIsAsGoodAsALevelOne() {
    QFETCH(ScenePose, current);
    QFETCH(ScenePose, reference);
    const CameraModel camera = mountedCamera(10.0, 3.0, -0.15);
    const auto landmarks = test::landmarksInView(paperCamera(), current, 600, 2.0, 8.0, 5, 1.3);
    const Views v = mountedViews(camera, landmarks, current, reference);
    QVERIFY(v.current.size() > 100);
    const MotionResult r = estimateMotion(v.current, v.reference, &camera);
    QVERIFY2(r.problem == MotionProblem::None, problemKey(r.problem));
    QCOMPARE(r.model, MotionModel::Planar);
    const double phi = test::expectedPhiDeg(current, reference);
    const double yaw = reference.yaw_deg - current.yaw_deg;
    QVERIFY2(std::abs(r.estimate.phi_deg - phi) < 0.2,
             qPrintable(QString::number(r.estimate.phi_deg)));
    QVERIFY2(std::abs(r.estimate.yaw_deg - yaw) < 0.2,
             qPrintable(QString::number(r.estimate.yaw_deg)));
    QCOMPARE(r.estimate.inliers, int(v.current.size()));

    // The same views with the mount unknown (a level camera assumed): no confident wrong answer.
    CameraModel unmounted = camera;
    unmounted.mount = CameraMount{};
    const MotionResult u = estimateMotion(v.current, v.reference, &unmounted);
    const bool right = std::abs(u.estimate.phi_deg - phi) < 5.0;
    QVERIFY2(u.phiUnknown() || right, problemKey(u.problem));
  }

  void aMotionOffTheFloorHasNoDirection() {
    // The current view pitched by 6° against the reference (a bump, a ramp): the planar model
    // cannot explain it, a general essential matrix can.
    const CameraModel camera = mountedCamera(0.0, 0.0, 0.0);
    const ScenePose current, reference{-0.5, 1.0, 10.0};
    const auto landmarks = test::landmarksInView(camera, current, 600, 2.0, 8.0, 9, 1.2);
    const Views v = mountedViews(camera, landmarks, current, reference, rotationX(6.0));
    QVERIFY(v.current.size() > 100);
    const MotionResult r = estimateMotion(v.current, v.reference, &camera);
    QCOMPARE(r.problem, MotionProblem::OffFloorMotion);
    QVERIFY(r.phiUnknown());
    QVERIFY(r.generalInliers > r.planarInliers);
    // Without the planar model the general fit answers, and rightly.
    MotionParams general;
    general.planar = false;
    const MotionResult g = estimateMotion(v.current, v.reference, &camera, general);
    QCOMPARE(g.problem, MotionProblem::None);
    QCOMPARE(g.model, MotionModel::Essential);
    QVERIFY2(std::abs(g.estimate.phi_deg - test::expectedPhiDeg(current, reference)) < 1.0,
             qPrintable(QString::number(g.estimate.phi_deg)));
  }

  void aFrontalWallIsAmbiguous() {
    // Every landmark on one wall 4 m ahead, facing the camera: a sideways step and a turn move
    // its points alike, and two motions on the floor explain the views exactly. Both models must
    // say so instead of picking one.
    const CameraModel camera = paperCamera();
    const ScenePose current, reference{0.5, 1.0, -8.0};
    const Views v = mountedViews(camera, wall(0.0), current, reference);
    QVERIFY(v.current.size() > 100);
    MotionParams general;
    general.planar = false;
    for (const MotionParams& params : {MotionParams{}, general}) {
      const MotionResult r = estimateMotion(v.current, v.reference, &camera, params);
      QVERIFY2(r.problem == MotionProblem::PlanarScene, problemKey(r.problem));
      QCOMPARE(r.model, MotionModel::Homography);
      QVERIFY(r.phiUnknown());
      QVERIFY(r.estimate.geometryValid);  // the views still agree: inliers and Δv stand
      QVERIFY(r.homographyInliers >= 0.8 * r.estimate.matches);
    }
  }

  void pointsOffTheWallResolveIt() {
    // The same wall plus landmarks off it (a fifth of the view, at other depths): they side with
    // one of the two readings.
    const CameraModel camera = paperCamera();
    const ScenePose current, reference{0.5, 1.0, -8.0};
    std::vector<cv::Point3d> scene = wall(0.0);
    const auto off = test::landmarksInView(camera, current, 60, 1.5, 3.0, 21);
    scene.insert(scene.end(), off.begin(), off.end());
    const Views v = mountedViews(camera, scene, current, reference);
    const MotionResult r = estimateMotion(v.current, v.reference, &camera);
    QVERIFY2(r.problem == MotionProblem::None, problemKey(r.problem));
    QVERIFY2(std::abs(r.estimate.phi_deg - test::expectedPhiDeg(current, reference)) < 0.5,
             qPrintable(QString::number(r.estimate.phi_deg)));
    QVERIFY(std::abs(r.estimate.yaw_deg - -8.0) < 0.2);
  }

  void theFloorIsNoAmbiguity() {
    // Landmarks on the floor only (0.45 m below the camera): the homography's second reading is
    // no motion on the floor, so the floor prior picks the right one.
    const CameraModel camera = paperCamera();
    const ScenePose current, reference{0.5, 1.0, -8.0};
    std::vector<cv::Point3d> floor;
    for (int i = 0; i < 30; ++i) {
      for (int j = 0; j < 20; ++j) floor.emplace_back(-2.0 + 0.14 * i, 0.45, 1.2 + 0.25 * j);
    }
    const Views v = mountedViews(camera, floor, current, reference);
    QVERIFY(v.current.size() > 100);
    const MotionResult r = estimateMotion(v.current, v.reference, &camera);
    QVERIFY2(r.problem == MotionProblem::None, problemKey(r.problem));
    QVERIFY2(std::abs(r.estimate.phi_deg - test::expectedPhiDeg(current, reference)) < 0.5,
             qPrintable(QString::number(r.estimate.phi_deg)));
  }

  void aRepeatingFloorDoesNotOutvoteTheScene() {
    // A floor whose texture repeats every 2 m along the route (tiles; the simulator's carpet),
    // seen by a camera pitched down, 2 m behind the waypoint and 0.4 m to the side: the floor
    // in view matches itself one period away, and those matches agree on a false motion, the
    // true one less the period (nearly sideways). They outnumber the walls' three to one. The
    // homing-arena start that got lost this way had φ 99° for a true 1.9°.
    const CameraModel camera = mountedCamera(10.0, 3.0, -0.15);
    const ScenePose current{0.4, -1.95, 10.0}, reference;
    Views v;
    for (const cv::Point3d& p :
         test::landmarksInView(paperCamera(), current, 1500, 3.0, 8.0, 11, 1.3)) {
      if (p.y > -0.1) continue;  // the walls above the camera
      const auto a = view(camera, p, current), b = view(camera, p, reference);
      if (!a || !b) continue;
      v.current.push_back(*a);
      v.reference.push_back(*b);
    }
    const int walls = int(v.current.size());
    for (int i = 0; i < 40; ++i) {
      for (int j = 0; j < 30; ++j) {
        const cv::Point3d p(-2.0 + 0.1 * i, 0.45, -1.0 + 0.12 * j);
        const auto a = view(camera, p, current);
        const auto b = view(camera, p + cv::Point3d(0.0, 0.0, 2.0), reference);
        if (!a || !b) continue;
        v.current.push_back(*a);
        v.reference.push_back(*b);
      }
    }
    const int floor = int(v.current.size()) - walls;
    QVERIFY2(walls >= 40 && floor >= 3 * walls,
             qPrintable(QString("%1 wall and %2 floor matches").arg(walls).arg(floor)));
    const double phi = test::expectedPhiDeg(current, reference);

    MotionParams off;
    off.floorAliasCheck = false;
    const MotionResult fooled = estimateMotion(v.current, v.reference, &camera, off);
    QVERIFY2(
        std::abs(fooled.estimate.phi_deg - phi) > 30.0,
        qPrintable(
            QString("without the check: phi %1, true %2").arg(fooled.estimate.phi_deg).arg(phi)));

    const MotionResult r = estimateMotion(v.current, v.reference, &camera);
    QVERIFY2(r.problem == MotionProblem::None, problemKey(r.problem));
    QVERIFY(r.floorAliasInliers > r.estimate.inliers);
    QVERIFY2(std::abs(r.estimate.phi_deg - phi) < 0.5,
             qPrintable(QString("phi %1, true %2").arg(r.estimate.phi_deg).arg(phi)));
    QVERIFY2(std::abs(r.estimate.yaw_deg - (reference.yaw_deg - current.yaw_deg)) < 0.2,
             qPrintable(QString::number(r.estimate.yaw_deg)));
    QVERIFY(r.estimate.inliers >= walls);
  }

 private:
  /// A wall of landmarks through (0, 0, 4 m), turned by `angle_deg` about the vertical.
  static std::vector<cv::Point3d> wall(double angle_deg) {
    const double a = test::toRad(angle_deg);
    std::vector<cv::Point3d> points;
    for (int i = 0; i < 30; ++i) {
      for (int j = 0; j < 20; ++j) {
        const double s = -3.0 + 0.2 * i;
        points.emplace_back(s * std::cos(a), -1.0 + 0.1 * j, 4.0 + s * std::sin(a));
      }
    }
    return points;
  }
};

QTEST_GUILESS_MAIN(TestCameraMountGeometry)
#include "tst_camera_mount_geometry.moc"
