// The rendered camera is an exact pinhole camera: markers at known 3D points appear where
// CameraModel puts them, for a level camera and for a tilted one (the mount's rotation).
#include <QTest>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>

#include "MarkerCentroids.h"
#include "core/vision/CameraGeometry.h"
#include "hardware/sim/Renderer.h"
#include "tst_render_worlds.h"

using namespace retrace;
using namespace retrace::sim;

namespace {

/// The pinhole model of core/Pose.h and core/CameraModel.h, written out independently.
test::MarkerView project(const CameraModel& m, const Pose2D& pose, double height_m,
                         const Marker& p) {
  const double h = pose.heading_deg * std::numbers::pi / 180.0;
  const double dx = p.x_m - pose.x_m, dz = p.z_m - pose.z_m;
  const double xc = dx * std::cos(h) - dz * std::sin(h);  // along the camera's right
  const double zc = dx * std::sin(h) + dz * std::cos(h);  // forward
  const double yc = -(p.y_m - height_m);                  // down
  test::MarkerView r;
  r.z = zc;
  r.u = m.cx_px + m.fx_px * xc / zc;
  r.v = m.cy_px + m.fy_px * yc / zc;
  r.radius_px = m.fx_px * p.radius_m / zc;
  return r;
}

/// A large room in one plain paint, markers at three heights on a grid: the markers are the only
/// contrast.
World markerRoom() {
  World world = test::room(8.0, test::texture(TextureKind::Paint, 1));
  // One plain surface everywhere, so that the markers are the only contrast.
  world.floor.texture = test::texture(TextureKind::Paint, 1);
  world.ceiling.texture = test::texture(TextureKind::Paint, 1);
  for (double mx = -3.0; mx <= 3.0; mx += 1.5) {
    for (double mz = -3.0; mz <= 3.0; mz += 1.5) {
      if (std::abs(mx) < 2.0 && std::abs(mz) < 2.0) continue;  // too close to the cameras
      for (double my : {0.2, 0.45, 0.9}) {
        // Offsets keep the markers off the rows and columns of pixel centres.
        world.markers.push_back({mx + 0.013 * my, my + 0.02 * mx, mz + 0.11, 0.03});
      }
    }
  }
  return world;
}

}  // namespace

class RenderGeometryTest : public QObject {
  Q_OBJECT

 private slots:
  void markersProjectLikeThePinholeModel_data() {
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("z");
    QTest::addColumn<double>("heading");
    const int sizes[][2] = {{320, 240}, {640, 480}};
    const double poses[][3] = {
        {0, 0, 0}, {0.3, -0.4, 37}, {-0.5, 0.2, 90}, {0.1, 0.6, -135}, {0.7, 0.1, 200.5}};
    for (const auto& s : sizes) {
      for (const auto& p : poses) {
        QTest::addRow("%dx%d at (%g, %g, %g)", s[0], s[1], p[0], p[1], p[2])
            << s[0] << s[1] << p[0] << p[1] << p[2];
      }
    }
  }

  void markersProjectLikeThePinholeModel() {
    QFETCH(int, width);
    QFETCH(int, height);
    QFETCH(double, x);
    QFETCH(double, z);
    QFETCH(double, heading);
    const World world = markerRoom();
    RenderOptions options;
    options.width = width;
    options.height = height;
    options.noise = false;
    Renderer renderer(world, options);
    const Pose2D pose{x, z, heading};
    const CameraModel& m = renderer.model();
    QCOMPARE(m, world.camera.model().scaledTo(width, height));
    const cv::Mat image = renderer.render(pose, 0.0);
    QCOMPARE(image.type(), CV_8UC1);
    QCOMPARE(image.cols, width);

    std::vector<test::MarkerView> all;
    for (const Marker& marker : world.markers) all.push_back(project(m, pose, 0.45, marker));
    const test::MarkerCheck check = test::checkMarkerCentroids(image, all, m.fy_px / m.fx_px, 0.5);
    QVERIFY2(check.failure.isEmpty(), qPrintable(check.failure));
    qInfo("%d markers checked, worst error %.3f px", check.checked, check.worst_px);
    QVERIFY2(check.checked >= 4, "too few markers in view to test the geometry");
  }

  void tiltedCameraProjectsLikeTheMountedPinhole_data() {
    QTest::addColumn<double>("pitch");
    QTest::addColumn<double>("roll");
    QTest::addColumn<double>("k1");
    QTest::addColumn<double>("heading");
    const double mounts[][3] = {{10, 3, 0}, {10, 3, -0.15}, {-12, -6, 0.1}, {20, -12, 0}};
    for (const auto& m : mounts) {
      for (const double heading : {0.0, 37.0, 200.5}) {
        QTest::addRow("pitch %g roll %g k1 %g heading %g", m[0], m[1], m[2], heading)
            << m[0] << m[1] << m[2] << heading;
      }
    }
  }

  /// A tilted camera (camera.pitch_deg, roll_deg) sees each marker where the level pinhole model
  /// rotated by the mount (and distorted by k1) puts it: the warp of the level view is exact.
  void tiltedCameraProjectsLikeTheMountedPinhole() {
    QFETCH(double, pitch);
    QFETCH(double, roll);
    QFETCH(double, k1);
    QFETCH(double, heading);
    World world = markerRoom();
    const Pose2D pose{0.2, -0.3, heading};
    // A ring of low markers around the camera: a camera that looks down sees them.
    for (double a_deg = 1.0; a_deg < 360.0; a_deg += 24.0) {
      const double a = a_deg * std::numbers::pi / 180.0;
      world.markers.push_back(
          {pose.x_m + 2.4 * std::sin(a), 0.1, pose.z_m + 2.4 * std::cos(a), 0.03});
    }
    world.camera.pitch_deg = pitch;
    world.camera.roll_deg = roll;
    world.camera.radial_k1 = k1;
    RenderOptions options;
    options.noise = false;
    Renderer renderer(world, options);
    const CameraModel& reported = renderer.model();
    QCOMPARE(reported.mount, CameraMount{});  // the simulated camera does not report its mount
    QCOMPARE(reported.k1, k1);
    CameraModel truth = reported;
    truth.mount = world.camera.mount();
    const cv::Mat image = renderer.render(pose, 0.0);
    QCOMPARE(image.cols, reported.width);
    QCOMPARE(image.rows, reported.height);

    CameraModel pinhole = truth;  // the ideal image, before the sensor's distortion
    pinhole.k1 = 0.0;
    std::vector<test::MarkerView> all;
    double moved_px = 0.0;
    for (const Marker& marker : world.markers) {
      test::MarkerView view = project(reported, pose, world.camera.height_m, marker);
      const cv::Point2d p = vision::cameraPixelOfLevelled({view.u, view.v}, truth);
      moved_px = std::max(moved_px, std::hypot(p.x - view.u, p.y - view.v));
      // The sensor distorts the ideal image of the output's size: a marker whose ideal position
      // lies beyond it (barrel distortion near the corners) meets the replicated border there.
      const cv::Point2d ideal = vision::cameraPixelOfLevelled({view.u, view.v}, pinhole);
      const double margin = 2.0 * view.radius_px + 4.0;
      view.measurable = ideal.x > margin && ideal.y > margin &&
                        ideal.x < reported.width - 1 - margin &&
                        ideal.y < reported.height - 1 - margin;
      view.u = p.x;
      view.v = p.y;
      all.push_back(view);
    }
    QVERIFY2(moved_px > 20.0, "the mount hardly moves the markers: the test would prove nothing");
    const test::MarkerCheck check =
        test::checkMarkerCentroids(image, all, reported.fy_px / reported.fx_px, 0.5);
    QVERIFY2(check.failure.isEmpty(), qPrintable(check.failure));
    qInfo("%d markers checked, worst error %.3f px", check.checked, check.worst_px);
    QVERIFY2(check.checked >= 4, "too few markers in view to test the geometry");
  }

  /// A level mount renders exactly what a world without the keys renders, bit for bit.
  void levelMountChangesNothing() {
    World world = test::hallway();
    world.camera.radial_k1 = -0.1;
    const cv::Mat before = Renderer(world).render({1.1, 1.0, 5.0}, 0.5);
    world.camera.pitch_deg = 0.0;
    world.camera.roll_deg = -0.0;
    const cv::Mat after = Renderer(world).render({1.1, 1.0, 5.0}, 0.5);
    QCOMPARE(cv::norm(before, after, cv::NORM_INF), 0.0);
    world.camera.pitch_deg = 1.0;
    const cv::Mat tilted = Renderer(world).render({1.1, 1.0, 5.0}, 0.5);
    QVERIFY(cv::norm(before, tilted, cv::NORM_INF) > 0.0);
  }

  void markerBehindAWallIsHidden() {
    World world = test::room(6.0, test::texture(TextureKind::Paint, 1));
    world.walls.push_back(test::wall(-2, 2, 2, 2, test::texture(TextureKind::Paint, 4)));
    world.markers.push_back({0.0, 0.45, 3.0, 0.05});  // behind the wall at z = 2
    world.markers.push_back({0.5, 0.45, 1.5, 0.05});  // in front of it
    RenderOptions options;
    options.noise = false;
    Renderer renderer(world, options);
    const cv::Mat image = renderer.render({0, 0, 0}, 0.0);
    const CameraModel& m = renderer.model();
    const double hiddenU = m.cx_px, shownU = m.cx_px + m.fx_px * 0.5 / 1.5;
    const int row = int(std::lround(m.cy_px));
    const int hidden = image.at<uchar>(row, int(std::lround(hiddenU)));
    const int shown = image.at<uchar>(row, int(std::lround(shownU)));
    const int wall = image.at<uchar>(row, int(std::lround(hiddenU)) + 20);
    QVERIFY2(std::abs(hidden - wall) < 6,
             qPrintable(QStringLiteral("%1 vs %2").arg(hidden).arg(wall)));
    QVERIFY2(shown < 20, qPrintable(QString::number(shown)));
  }
};

QTEST_GUILESS_MAIN(RenderGeometryTest)
#include "tst_render_geometry.moc"
