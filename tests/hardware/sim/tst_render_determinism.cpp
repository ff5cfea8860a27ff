// The same world, seed, pose and time give bit-identical images; time changes the noise, the
// lighting schedule changes the exposure, and SimCamera numbers and stamps its frames.
#include <QTest>
#include <opencv2/core.hpp>

#include "core/Clock.h"
#include "hardware/sim/Renderer.h"
#include "hardware/sim/SimCamera.h"
#include "tst_render_worlds.h"

using namespace retrace;
using namespace retrace::sim;

namespace {
bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}
}  // namespace

class RenderDeterminismTest : public QObject {
  Q_OBJECT

 private slots:
  void sameInputsGiveIdenticalImages_data() {
    QTest::addColumn<bool>("color");
    QTest::addColumn<int>("width");
    QTest::newRow("grey 320x240") << false << 320;
    QTest::newRow("colour 320x240") << true << 320;
    QTest::newRow("grey 640x480") << false << 640;
  }

  void sameInputsGiveIdenticalImages() {
    QFETCH(bool, color);
    QFETCH(int, width);
    World world = test::hallway();
    world.actors.push_back(Actor{});
    world.actors.back().path = {{1.2, 3.0}, {1.2, 12.0}};
    world.actors.back().start_s = 10.0;
    RenderOptions options;
    options.color = color;
    options.width = width;
    options.height = width * 3 / 4;
    Renderer first(world, options);
    Renderer second(world, options);  // textures generated again from the seeds
    const Pose2D pose{1.1, 1.0, 5.0};
    const cv::Mat a = first.render(pose, 3.25);
    const cv::Mat b = second.render(pose, 3.25);
    QCOMPARE(a.type(), color ? CV_8UC3 : CV_8UC1);
    QCOMPARE(a.cols, width);
    QVERIFY(identical(a, b));
    QVERIFY(identical(first.render(pose, 3.25), a));  // and again with the same renderer
    // Another time: other noise, same scene (the person has not started walking).
    const cv::Mat later = first.render(pose, 3.5);
    QVERIFY(!identical(later, a));
    QVERIFY(identical(first.renderIdeal(pose, 3.25), first.renderIdeal(pose, 3.5)));
    cv::Mat diff;
    cv::absdiff(later, a, diff);
    const double sigma =
        cv::norm(diff, cv::NORM_L2) / std::sqrt(double(diff.total() * diff.channels()));
    // Two independent N(0, 2) noises differ with a standard deviation of 2 sqrt(2) (less where
    // they are clipped and rounded).
    QVERIFY2(sigma > 2.0 && sigma < 3.5, qPrintable(QString::number(sigma)));
  }

  void anotherWorldSeedGivesOtherTextures() {
    World a = test::hallway();
    World b = a;
    b.seed = a.seed + 1;
    RenderOptions options;
    options.noise = false;
    const Pose2D pose{1.2, 2.0, 0.0};
    QVERIFY(!identical(Renderer(a, options).render(pose, 0), Renderer(b, options).render(pose, 0)));
  }

  void lightingScheduleSetsTheGain() {
    World world = test::hallway();
    world.lighting = {{0.0, 1.0}, {10.0, 0.5}};
    RenderOptions options;
    options.noise = false;
    Renderer renderer(world, options);
    const Pose2D pose{1.2, 2.0, 0.0};
    const double bright = cv::mean(renderer.render(pose, 0.0))[0];
    const double dim = cv::mean(renderer.render(pose, 10.0))[0];
    const double half = cv::mean(renderer.render(pose, 5.0))[0];
    QVERIFY2(std::abs(dim / bright - 0.5) < 0.01,
             qPrintable(QStringLiteral("%1 %2").arg(bright).arg(dim)));
    QVERIFY2(std::abs(half / bright - 0.75) < 0.01, qPrintable(QString::number(half)));
  }

  void simCameraStampsAndNumbersFrames() {
    World world = test::hallway();
    SimulatedClock clock;
    Pose2D pose{1.2, 1.0, 0.0};
    SimCamera camera(world, clock, [&pose] { return pose; });
    QCOMPARE(camera.model(), world.camera.model());
    QVERIFY(!camera.grab());  // not open
    QString error;
    QVERIFY(camera.open(&error));
    clock.set(0.5);
    const auto f1 = camera.grab();
    QVERIFY(f1);
    QCOMPARE(f1->seq, std::uint64_t(1));
    QCOMPARE(f1->t_s, 0.5);
    QVERIFY(!camera.grab());  // the clock has not moved: no new frame
    clock.advance(0.1);
    pose.z_m += 0.1;
    const auto f2 = camera.grab();
    QVERIFY(f2);
    QCOMPARE(f2->seq, std::uint64_t(2));
    QCOMPARE(f2->t_s, 0.6);
    Renderer reference(world);
    QVERIFY(identical(f2->image, reference.render(pose, 0.6)));
  }

  void motionBlurSmearsHorizontallyOnly() {
    World world = test::hallway();
    world.camera.motion_blur = 1.0;
    RenderOptions options;
    options.noise = false;
    Renderer renderer(world, options);
    const Pose2D pose{1.2, 2.0, 10.0};
    const cv::Mat still = renderer.render(pose, 0.0);
    CameraMotion turning;
    turning.turn_dps = 60.0;
    turning.period_s = 0.1;
    const cv::Mat blurred = renderer.render(pose, 0.0, turning);
    auto gradient = [](const cv::Mat& img, int dx, int dy) {
      cv::Mat f, g;
      img.convertTo(f, CV_32F);
      cv::Mat shifted = f(cv::Rect(dx, dy, f.cols - dx, f.rows - dy));
      cv::absdiff(shifted, f(cv::Rect(0, 0, f.cols - dx, f.rows - dy)), g);
      return cv::mean(g)[0];
    };
    // 60°/s for 0.1 s is about 28 px of motion at 320x240: horizontal detail goes, and much more
    // of it than vertical detail.
    const double horizontal = gradient(blurred, 1, 0) / gradient(still, 1, 0);
    const double vertical = gradient(blurred, 0, 1) / gradient(still, 0, 1);
    qInfo("gradients kept by the blur: horizontal %.3f, vertical %.3f", horizontal, vertical);
    QVERIFY(horizontal < 0.3);
    QVERIFY(horizontal < 0.5 * vertical);
  }

  void radialDistortionMovesOffCentrePoints() {
    World world = test::hallway();
    world.camera.radial_k1 = -0.2;
    RenderOptions options;
    options.noise = false;
    Renderer distorted(world, options);
    options.distortion = false;
    Renderer pinhole(world, options);
    QCOMPARE(distorted.model().k1, -0.2);
    QCOMPARE(pinhole.model().k1, 0.0);
    const Pose2D pose{1.2, 2.0, 0.0};
    const cv::Mat a = distorted.render(pose, 0.0), b = pinhole.render(pose, 0.0);
    // The centre is fixed, the corners move.
    const cv::Rect centre(150, 110, 20, 20), corner(0, 0, 40, 30);
    QVERIFY(cv::norm(a(centre), b(centre), cv::NORM_L1) / 400.0 < 3.0);
    QVERIFY(cv::norm(a(corner), b(corner), cv::NORM_L1) / 1200.0 > 5.0);
  }
};

QTEST_GUILESS_MAIN(RenderDeterminismTest)
#include "tst_render_determinism.moc"
