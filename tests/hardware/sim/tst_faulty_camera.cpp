// Failure injection on any camera: dropped frames, a frozen camera and a black-out.
#include <QTest>
#include <memory>
#include <opencv2/core.hpp>

#include "tests/support/FaultyCamera.h"

using namespace retrace;
using namespace retrace::sim;

namespace {

/// Frame k (k = 1, 2, ...) is a 4x3 grey image filled with k, taken at k / 10 s.
class CountingCamera final : public hw::Camera {
 public:
  QString uri() const override { return QStringLiteral("counting:"); }
  bool open(QString*) override {
    opened = true;
    return true;
  }
  void close() override { opened = false; }
  std::optional<hw::Frame> grab() override {
    ++grabs;
    if (dry) return std::nullopt;
    ++seq;
    return hw::Frame{cv::Mat(3, 4, CV_8UC1, cv::Scalar(double(seq % 256))), seq / 10.0, seq};
  }
  CameraModel model() const override { return CameraModel::fromFov(4, 3, 60.0, 45.0); }

  bool opened = false;
  bool dry = false;
  int grabs = 0;
  std::uint64_t seq = 0;
};

struct Rig {
  CountingCamera* inner = new CountingCamera;
  FaultyCamera camera{std::unique_ptr<hw::Camera>(inner), 42};
};

}  // namespace

class TestFaultyCamera : public QObject {
  Q_OBJECT

 private slots:
  void passesFramesThroughByDefault();
  void dropsEveryNthFrame_data();
  void dropsEveryNthFrame();
  void dropsWithSeededProbability();
  void frozenCameraRepeatsLastFrame();
  void frozenBeforeAnyFrameFreezesOnTheNext();
  void blackoutGivesBlackFramesWithFreshTimes();
  void faultsSwitchAtRunTime();
};

void TestFaultyCamera::passesFramesThroughByDefault() {
  Rig rig;
  QString error;
  QVERIFY(rig.camera.open(&error));
  QVERIFY(rig.inner->opened);
  QCOMPARE(rig.camera.uri(), QStringLiteral("counting:"));
  QCOMPARE(rig.camera.model(), CameraModel::fromFov(4, 3, 60.0, 45.0));
  for (std::uint64_t k = 1; k <= 5; ++k) {
    const auto f = rig.camera.grab();
    QVERIFY(f);
    QCOMPARE(f->seq, k);
    QCOMPARE(f->t_s, k / 10.0);
    QCOMPARE(int(f->image.at<uchar>(1, 2)), int(k));
  }
  rig.inner->dry = true;
  QVERIFY(!rig.camera.grab());
  rig.camera.close();
  QVERIFY(!rig.inner->opened);
  QCOMPARE(rig.camera.droppedCount(), 0);
}

void TestFaultyCamera::dropsEveryNthFrame_data() {
  QTest::addColumn<int>("n");
  QTest::addColumn<QList<int>>("delivered");
  QTest::newRow("every 3rd") << 3 << QList<int>{1, 2, 4, 5, 7, 8};
  QTest::newRow("every 2nd") << 2 << QList<int>{1, 3, 5, 7, 9};
  QTest::newRow("off") << 0 << QList<int>{1, 2, 3, 4, 5, 6, 7, 8, 9};
}

void TestFaultyCamera::dropsEveryNthFrame() {
  QFETCH(int, n);
  QFETCH(QList<int>, delivered);
  Rig rig;
  rig.camera.setDropEveryNth(n);
  QList<int> got;
  for (int k = 0; k < 9; ++k)
    if (const auto f = rig.camera.grab()) got << int(f->seq);
  QCOMPARE(got, delivered);
  QCOMPARE(rig.inner->grabs, 9);
  QCOMPARE(rig.camera.droppedCount(), n > 0 ? 9 / n : 0);
}

void TestFaultyCamera::dropsWithSeededProbability() {
  auto pattern = [](std::uint64_t seed) {
    auto* inner = new CountingCamera;
    FaultyCamera camera(std::unique_ptr<hw::Camera>(inner), seed);
    camera.setDropProbability(0.3);
    QList<std::uint64_t> seqs;
    for (int k = 0; k < 2000; ++k)
      if (const auto f = camera.grab()) seqs << f->seq;
    return seqs;
  };
  const QList<std::uint64_t> a = pattern(5);
  QCOMPARE(pattern(5), a);  // deterministic
  QVERIFY(pattern(6) != a);
  // 2000 frames at p = 0.3: 600 dropped, sd 20.5.
  QCOMPARE_GT(a.size(), 2000 - 600 - 80);
  QCOMPARE_LT(a.size(), 2000 - 600 + 80);
}

void TestFaultyCamera::frozenCameraRepeatsLastFrame() {
  Rig rig;
  rig.camera.grab();
  const auto last = rig.camera.grab();
  QCOMPARE(last->seq, std::uint64_t(2));
  rig.camera.setFrozen(true);
  QVERIFY(rig.camera.frozen());
  for (int k = 0; k < 4; ++k) {
    auto f = rig.camera.grab();
    QVERIFY(f);
    QCOMPARE(f->seq, std::uint64_t(2));
    QCOMPARE(f->t_s, 0.2);
    QCOMPARE(int(f->image.at<uchar>(0, 0)), 2);
    f->image.setTo(cv::Scalar(99));  // a consumer scribbling on its frame changes nothing
  }
  QCOMPARE(rig.inner->grabs, 6);  // the camera underneath keeps running
  rig.camera.setFrozen(false);
  QCOMPARE(rig.camera.grab()->seq, std::uint64_t(7));
}

void TestFaultyCamera::frozenBeforeAnyFrameFreezesOnTheNext() {
  Rig rig;
  rig.camera.setFrozen(true);
  rig.camera.setDropEveryNth(1);  // frozen wins: nothing is dropped
  QCOMPARE(rig.camera.grab()->seq, std::uint64_t(1));
  QCOMPARE(rig.camera.grab()->seq, std::uint64_t(1));
  rig.inner->dry = true;
  QCOMPARE(rig.camera.grab()->seq, std::uint64_t(1));  // even when the camera has nothing new
  QCOMPARE(rig.camera.droppedCount(), 0);
}

void TestFaultyCamera::blackoutGivesBlackFramesWithFreshTimes() {
  Rig rig;
  rig.camera.setBlackout(true);
  for (std::uint64_t k = 1; k <= 3; ++k) {
    const auto f = rig.camera.grab();
    QVERIFY(f);
    QCOMPARE(f->seq, k);
    QCOMPARE(f->t_s, k / 10.0);
    QCOMPARE(f->image.size(), cv::Size(4, 3));
    QCOMPARE(f->image.type(), CV_8UC1);
    QCOMPARE(cv::countNonZero(f->image), 0);
  }
  rig.camera.setBlackout(false);
  QCOMPARE(cv::countNonZero(rig.camera.grab()->image), 12);
}

void TestFaultyCamera::faultsSwitchAtRunTime() {
  Rig rig;
  QCOMPARE(rig.camera.grab()->seq, std::uint64_t(1));
  rig.camera.setDropEveryNth(1);
  QVERIFY(!rig.camera.grab());
  QVERIFY(!rig.camera.grab());
  rig.camera.setDropEveryNth(0);
  rig.camera.setBlackout(true);
  QCOMPARE(cv::countNonZero(rig.camera.grab()->image), 0);
  rig.camera.setFrozen(true);  // freezes on the black frame it delivered last
  QCOMPARE(rig.camera.grab()->seq, std::uint64_t(4));
  rig.camera.setFrozen(false);
  rig.camera.setBlackout(false);
  const auto f = rig.camera.grab();
  QCOMPARE(f->seq, std::uint64_t(6));
  QCOMPARE(int(f->image.at<uchar>(0, 0)), 6);
  QCOMPARE(rig.camera.droppedCount(), 2);
}

QTEST_GUILESS_MAIN(TestFaultyCamera)
#include "tst_faulty_camera.moc"
