// The rendered camera is an exact pinhole camera: markers at known 3D points appear where
// CameraModel puts them.
#include <QTest>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>

#include "hardware/sim/Renderer.h"
#include "tst_render_worlds.h"

using namespace retrace;
using namespace retrace::sim;

namespace {

struct Projection {
  double u = 0, v = 0, z = 0, radius_px = 0;
};

/// The pinhole model of core/Pose.h and core/CameraModel.h, written out independently.
Projection project(const CameraModel& m, const Pose2D& pose, double height_m, const Marker& p) {
  const double h = pose.heading_deg * std::numbers::pi / 180.0;
  const double dx = p.x_m - pose.x_m, dz = p.z_m - pose.z_m;
  const double xc = dx * std::cos(h) - dz * std::sin(h);  // along the camera's right
  const double zc = dx * std::sin(h) + dz * std::cos(h);  // forward
  const double yc = -(p.y_m - height_m);                  // down
  Projection r;
  r.z = zc;
  r.u = m.cx_px + m.fx_px * xc / zc;
  r.v = m.cy_px + m.fy_px * yc / zc;
  r.radius_px = m.fx_px * p.radius_m / zc;
  return r;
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

    std::vector<Projection> all;
    for (const Marker& marker : world.markers) all.push_back(project(m, pose, 0.45, marker));
    int checked = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Projection& p = all[i];
      if (p.z < 1.0 || p.z > 5.5) continue;
      const double window = 2.0 * p.radius_px + 4.0;
      if (p.u < window || p.v < window || p.u > width - 1 - window || p.v > height - 1 - window) {
        continue;
      }
      bool crowded = false;
      for (std::size_t j = 0; j < all.size(); ++j) {
        if (j != i && all[j].z > 0.02 &&
            std::hypot(all[j].u - p.u, all[j].v - p.v) < 1.5 * window + 2.0 * all[j].radius_px) {
          crowded = true;
        }
      }
      if (crowded) continue;
      // Centroid of the darkness in the window, against the background on the window's border.
      const int u0 = int(std::floor(p.u - window)), u1 = int(std::ceil(p.u + window));
      const int v0 = int(std::floor(p.v - window)), v1 = int(std::ceil(p.v + window));
      std::vector<uchar> border;
      for (int u = u0; u <= u1; ++u) {
        border.push_back(image.at<uchar>(v0, u));
        border.push_back(image.at<uchar>(v1, u));
      }
      std::nth_element(border.begin(), border.begin() + long(border.size() / 2), border.end());
      const double background = border[border.size() / 2];
      double mass = 0, su = 0, sv = 0;
      for (int v = v0; v <= v1; ++v) {
        for (int u = u0; u <= u1; ++u) {
          const double w = std::max(0.0, background - image.at<uchar>(v, u) - 2.0);
          mass += w;
          su += w * u;
          sv += w * v;
        }
      }
      const double expectedMass =
          background * std::numbers::pi * p.radius_px * p.radius_px * m.fy_px / m.fx_px;
      QVERIFY2(mass > 0.6 * expectedMass,
               qPrintable(QStringLiteral("marker %1 at (%2, %3) is missing: mass %4 of %5")
                              .arg(i)
                              .arg(p.u)
                              .arg(p.v)
                              .arg(mass)
                              .arg(expectedMass)));
      const double error = std::hypot(su / mass - p.u, sv / mass - p.v);

      worst = std::max(worst, error);
      QVERIFY2(error < 0.5,
               qPrintable(QStringLiteral("marker %1: expected (%2, %3), found (%4, %5)")
                              .arg(i)
                              .arg(p.u)
                              .arg(p.v)
                              .arg(su / mass)
                              .arg(sv / mass)));
      ++checked;
    }
    qInfo("%d markers checked, worst error %.3f px", checked, worst);
    QVERIFY2(checked >= 4, "too few markers in view to test the geometry");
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
