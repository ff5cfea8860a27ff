// Nearer surfaces hide farther ones: a box hides the wall behind it, an open door shows what is
// behind it, a low wall shows the taller wall above it.
#include <QTest>
#include <opencv2/core.hpp>

#include "hardware/sim/Renderer.h"
#include "tst_render_worlds.h"

using namespace retrace;
using namespace retrace::sim;

namespace {

const Pose2D kPose{0.0, 0.0, 0.0};

/// The pixels showing the rectangle x in [x0, x1], height in [y0, y1] at depth z (camera at the
/// origin looking along +z), shrunk by a margin for the antialiased edges.
cv::Rect regionOf(const CameraModel& m, double x0, double x1, double y0, double y1, double z,
                  double height_m = 0.45) {
  const int margin = 2;
  const int u0 = int(std::ceil(m.cx_px + m.fx_px * x0 / z)) + margin;
  const int u1 = int(std::floor(m.cx_px + m.fx_px * x1 / z)) - margin;
  const int v0 = int(std::ceil(m.cy_px + m.fy_px * (height_m - y1) / z)) + margin;
  const int v1 = int(std::floor(m.cy_px + m.fy_px * (height_m - y0) / z)) - margin;
  return cv::Rect(cv::Point(u0, v0), cv::Point(u1 + 1, v1 + 1)) & cv::Rect(0, 0, m.width, m.height);
}

cv::Mat ideal(const World& world, double t_s = 0.0) {
  Renderer renderer(world);
  return renderer.renderIdeal(kPose, t_s);
}

double maxDifference(const cv::Mat& a, const cv::Mat& b, const cv::Rect& r) {
  return cv::norm(a(r), b(r), cv::NORM_INF);
}

}  // namespace

class RenderOcclusionTest : public QObject {
  Q_OBJECT

 private slots:
  void boxHidesTheWallBehindIt() {
    World walls = test::room(4.0, test::texture(TextureKind::Noise, 3));
    Box box;
    box.center = {0.0, 2.5};
    box.size_x_m = 0.8;
    box.size_z_m = 0.8;
    box.height_m = 1.2;
    box.texture = test::texture(TextureKind::Wood, 4);
    World both = walls;
    both.boxes.push_back(box);
    World boxOnly = both;
    boxOnly.walls.clear();
    const CameraModel m = walls.camera.model();
    const cv::Rect face = regionOf(m, -0.4, 0.4, 0.0, 1.2, 2.1);
    QVERIFY(face.area() > 1000);
    const cv::Mat withBox = ideal(both);
    QCOMPARE(maxDifference(withBox, ideal(boxOnly), face), 0.0);  // only the box in there
    QVERIFY(maxDifference(withBox, ideal(walls), face) > 50.0);   // and the wall is gone
    // Beside the box the wall is still seen.
    const cv::Rect beside = regionOf(m, 0.9, 1.8, 0.3, 1.8, 4.0);
    QVERIFY(beside.area() > 1000);
    QCOMPARE(maxDifference(withBox, ideal(walls), beside), 0.0);
  }

  void rotatedLowBoxShowsItsTop() {
    World world = test::room(4.0, test::texture(TextureKind::Paint, 3));
    Box box;
    box.center = {0.0, 2.0};
    box.size_x_m = 0.6;
    box.size_z_m = 0.6;
    box.height_m = 0.3;  // below the camera: its top is seen
    box.yaw_deg = 30.0;
    box.texture = test::texture(TextureKind::Noise, 4);
    World empty = world;
    world.boxes.push_back(box);
    const CameraModel m = world.camera.model();
    const cv::Mat a = ideal(world), b = ideal(empty);
    // The middle of the top, at height 0.3 and z = 2.0.
    const int u = int(std::lround(m.cx_px));
    const int v = int(std::lround(m.cy_px + m.fy_px * (0.45 - 0.3) / 2.0));
    QVERIFY(std::abs(a.at<float>(v, u) - b.at<float>(v, u)) > 1.0 ||
            std::abs(a.at<float>(v - 2, u) - b.at<float>(v - 2, u)) > 1.0);
    // Just above the far edge of the top the floor is seen again.
    const int vFar = int(std::floor(m.cy_px + m.fy_px * (0.45 - 0.3) / 2.5)) - 3;
    QCOMPARE(a.at<float>(vFar, u), b.at<float>(vFar, u));
  }

  void openDoorShowsWhatIsBehind() {
    World room = test::room(8.0, test::texture(TextureKind::Brick, 3));
    World world = room;
    world.walls.push_back(test::wall(-3, 5, 3, 5, test::texture(TextureKind::Posters, 5)));
    Door door;
    door.wall = int(world.walls.size()) - 1;
    door.at_m = 2.55;  // x from -0.45 to 0.45
    door.width_m = 0.9;
    door.height_m = 2.1;
    door.opens_at_s = 10.0;
    world.doors.push_back(door);
    const CameraModel m = world.camera.model();
    const cv::Rect opening = regionOf(m, -0.45, 0.45, 0.0, 2.1, 5.0);
    QVERIFY(opening.area() > 2000);
    Renderer renderer(world);
    const cv::Mat closed = renderer.renderIdeal(kPose, 5.0);
    const cv::Mat open = renderer.renderIdeal(kPose, 20.0);
    const cv::Mat behind = ideal(room, 20.0);
    QCOMPARE(maxDifference(open, behind, opening), 0.0);     // through the opening: the room
    QVERIFY(maxDifference(closed, behind, opening) > 50.0);  // the door panel hides it
    // Beside the door and above it (the lintel) the wall stays.
    const cv::Rect beside = regionOf(m, 0.6, 1.2, 0.2, 2.0, 5.0);
    const cv::Rect lintel = regionOf(m, -0.3, 0.3, 2.15, 2.6, 5.0);
    QVERIFY(lintel.area() > 50);
    QCOMPARE(maxDifference(open, closed, beside), 0.0);
    QCOMPARE(maxDifference(open, closed, lintel), 0.0);
    QVERIFY(maxDifference(open, behind, beside) > 50.0);
  }

  void lowWallShowsTheTallWallAboveIt() {
    World room = test::room(6.0, test::texture(TextureKind::Noise, 3));
    World world = room;
    world.walls.push_back(test::wall(-2, 3, 2, 3, test::texture(TextureKind::Brick, 6), 1.0));
    const CameraModel m = world.camera.model();
    const cv::Mat a = ideal(world), b = ideal(room);
    const cv::Rect above =
        regionOf(m, -1.0, 1.0, 1.05, 2.5, 3.0) & regionOf(m, -1.0, 1.0, 0.0, 2.5, 6.0);
    const cv::Rect front = regionOf(m, -1.0, 1.0, 0.0, 1.0, 3.0);
    QVERIFY(above.area() > 500);
    QCOMPARE(maxDifference(a, b, above), 0.0);
    QVERIFY(maxDifference(a, b, front) > 50.0);
  }
};

QTEST_GUILESS_MAIN(RenderOcclusionTest)
#include "tst_render_occlusion.moc"
