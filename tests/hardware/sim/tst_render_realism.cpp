// Rendered hallways look enough like real ones to SIFT: a hundred to a few hundred keypoints per
// 320x240 frame, many RANSAC inliers between frames 0.5 m apart, few keypoints on bare paint.
#include <QTest>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>

#include "hardware/sim/Renderer.h"
#include "hardware/sim/WorldLoader.h"
#include "tst_render_worlds.h"

using namespace retrace;
using namespace retrace::sim;

namespace {

struct RoutePose {
  Pose2D pose;
  double remaining_m;  ///< left on the straight segment ahead
};

/// Poses every `step_m` along the route, looking along the segment they are on.
std::vector<RoutePose> routePoses(const World& world, double step_m) {
  std::vector<RoutePose> poses;
  std::vector<Vec2> pts{{world.route->start.x_m, world.route->start.z_m}};
  pts.insert(pts.end(), world.route->waypoints.begin(), world.route->waypoints.end());
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double dx = pts[k].x - pts[k - 1].x, dz = pts[k].z - pts[k - 1].z;
    const double len = std::hypot(dx, dz);
    const double heading = std::atan2(dx, dz) * 180.0 / std::numbers::pi;
    for (double s = 0.3; s < len - 0.3; s += step_m) {
      poses.push_back(
          {{pts[k - 1].x + dx * s / len, pts[k - 1].z + dz * s / len, heading}, len - s});
    }
  }
  return poses;
}

Pose2D ahead(const Pose2D& p, double d) {
  const double h = p.heading_deg * std::numbers::pi / 180.0;
  return {p.x_m + d * std::sin(h), p.z_m + d * std::cos(h), p.heading_deg};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

int inliersBetween(const cv::Mat& a, const cv::Mat& b, const CameraModel& m) {
  auto sift = cv::SIFT::create();
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db;
  sift->detectAndCompute(a, cv::noArray(), ka, da);
  sift->detectAndCompute(b, cv::noArray(), kb, db);
  if (ka.size() < 8 || kb.size() < 8) return 0;
  cv::BFMatcher matcher(cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(da, db, knn, 2);
  std::vector<cv::Point2f> pa, pb;
  for (const auto& m2 : knn) {
    if (m2.size() == 2 && m2[0].distance < 0.8f * m2[1].distance) {
      pa.push_back(ka[std::size_t(m2[0].queryIdx)].pt);
      pb.push_back(kb[std::size_t(m2[0].trainIdx)].pt);
    }
  }
  if (pa.size() < 5) return 0;
  const cv::Matx33d K(m.fx_px, 0, m.cx_px, 0, m.fy_px, m.cy_px, 0, 0, 1);
  cv::Mat mask;
  cv::findEssentialMat(pa, pb, K, cv::RANSAC, 0.999, 1.0, mask);
  return mask.empty() ? 0 : cv::countNonZero(mask);
}

}  // namespace

class RenderRealismTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { cv::setRNGSeed(1); }

  void builtinHallways_data() {
    QTest::addColumn<QString>("world");
    QTest::newRow("hallway-l28") << QStringLiteral("builtin:hallway-l28");
    QTest::newRow("hallway-l35-similar") << QStringLiteral("builtin:hallway-l35-similar");
  }

  void builtinHallways() {
    QFETCH(QString, world);
    WorldError error;
    const std::optional<World> w = loadWorld(world, &error);
    QVERIFY2(w, qPrintable(error.message()));
    QVERIFY(w->route);
    Renderer renderer(*w);
    auto sift = cv::SIFT::create();
    std::vector<double> keypoints, inliers;
    const auto poses = routePoses(*w, 1.5);
    QVERIFY(poses.size() >= 8);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const double t = 2.0 * double(i);
      const cv::Mat frame = renderer.render(poses[i].pose, t);
      std::vector<cv::KeyPoint> kp;
      sift->detect(frame, kp);
      keypoints.push_back(double(kp.size()));
      if (poses[i].remaining_m > 0.8) {
        const cv::Mat next = renderer.render(ahead(poses[i].pose, 0.5), t + 0.5);
        inliers.push_back(inliersBetween(frame, next, renderer.model()));
      }
    }
    const auto [kMin, kMax] = std::minmax_element(keypoints.begin(), keypoints.end());
    const auto [iMin, iMax] = std::minmax_element(inliers.begin(), inliers.end());
    qInfo(
        "%s: %zu frames, SIFT keypoints median %.0f (min %.0f, max %.0f); %zu pairs 0.5 m "
        "apart, RANSAC inliers median %.0f (min %.0f, max %.0f)",
        qPrintable(world), keypoints.size(), median(keypoints), *kMin, *kMax, inliers.size(),
        median(inliers), *iMin, *iMax);
    QVERIFY(median(keypoints) >= 100 && median(keypoints) <= 400);
    // Typical frames, not every one: a frame facing a bare wall at a corner may have fewer.
    const auto typical = std::count_if(keypoints.begin(), keypoints.end(),
                                       [](double k) { return k >= 100 && k <= 400; });
    QVERIFY2(double(typical) >= 0.75 * double(keypoints.size()),
             qPrintable(QString::number(typical)));
    // Pairs facing a bare wall (a paint or wood stretch) have fewer; most have at least 60.
    QVERIFY(median(inliers) >= 60);
    const auto good =
        std::count_if(inliers.begin(), inliers.end(), [](double n) { return n >= 60; });
    qInfo("%lld of %zu pairs with at least 60 inliers", qlonglong(good), inliers.size());
    QVERIFY2(double(good) >= 0.5 * double(inliers.size()), qPrintable(QString::number(good)));
  }

  void paintWallGivesFewKeypoints() {
    World world = test::room(5.0, test::texture(TextureKind::Paint, 7));
    Renderer renderer(world);
    auto sift = cv::SIFT::create();
    std::vector<double> counts;
    for (double heading : {0.0, 90.0, 180.0, 270.0}) {
      // 0.8 m from the wall, which fills the view.
      const double h = heading * std::numbers::pi / 180.0;
      const Pose2D pose{4.2 * std::sin(h), 4.2 * std::cos(h), heading};
      std::vector<cv::KeyPoint> kp;
      sift->detect(renderer.render(pose, 1.0), kp);
      counts.push_back(double(kp.size()));
    }
    qInfo("paint wall at 0.8 m: SIFT keypoints %.0f, %.0f, %.0f, %.0f", counts[0], counts[1],
          counts[2], counts[3]);
    for (double c : counts) QVERIFY(c < 30);
  }
};

QTEST_GUILESS_MAIN(RenderRealismTest)
#include "tst_render_realism.moc"
