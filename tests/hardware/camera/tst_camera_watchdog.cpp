// A camera that stops delivering is detected within a second of simulated time, reported once,
// and reopened; the threaded grabber hands out only the newest frame.
#include <QSemaphore>
#include <QSignalSpy>
#include <QTest>
#include <mutex>

#include "hardware/camera/CameraWatchdog.h"
#include "hardware/camera/LatestFrameGrabber.h"

using namespace retrace;

namespace {
/// A camera that delivers while `alive`, and comes back only when reopened after `heal`.
class FakeCamera final : public hw::Camera {
 public:
  explicit FakeCamera(const Clock& clock) : clock_(clock) {}
  QString uri() const override { return QStringLiteral("fake:"); }
  bool open(QString* error) override {
    ++opens;
    if (!healed) {
      if (error) *error = QStringLiteral("still broken");
      return false;
    }
    alive = true;
    return true;
  }
  void close() override { ++closes; }
  std::optional<hw::Frame> grab() override {
    if (!alive) return std::nullopt;
    hw::Frame f;
    f.image = cv::Mat(4, 4, CV_8UC1, cv::Scalar(int(seq % 256)));
    f.t_s = clock_.now_s();
    f.seq = seq++;
    return f;
  }
  CameraModel model() const override { return {}; }

  const Clock& clock_;
  bool alive = true;
  bool healed = false;
  int opens = 0;
  int closes = 0;
  std::uint64_t seq = 0;
};

/// A camera whose grab() waits for the test to release a frame (as a device blocks on the
/// driver).
class GatedCamera final : public hw::Camera {
 public:
  QString uri() const override { return QStringLiteral("gated:"); }
  bool open(QString*) override { return true; }
  void close() override {}
  std::optional<hw::Frame> grab() override {
    if (!gate.tryAcquire(1, 20)) return std::nullopt;
    hw::Frame f;
    f.seq = seq++;
    f.image = cv::Mat(2, 2, CV_8UC1, cv::Scalar(0));
    delivered.release();
    return f;
  }
  CameraModel model() const override { return {}; }
  QSemaphore gate;
  QSemaphore delivered;
  std::uint64_t seq = 0;
};
}  // namespace

class TestCameraWatchdog : public QObject {
  Q_OBJECT

 private slots:
  void stallIsDetectedWithinASecondAndReopened() {
    SimulatedClock clock;
    FakeCamera camera(clock);
    hw::CameraWatchdog watchdog(camera, clock);
    QSignalSpy stalls(&watchdog, &hw::CameraWatchdog::stallDetected);
    QSignalSpy recoveries(&watchdog, &hw::CameraWatchdog::recovered);
    const double dt = 1.0 / 30.0;
    for (int i = 0; i < 30; ++i) {
      QVERIFY(watchdog.poll());
      clock.advance(dt);
    }
    QVERIFY(!watchdog.stalled());
    camera.alive = false;
    const double lastFrame = clock.now_s() - dt;
    double detectedAt = -1;
    for (int i = 0; i < 90 && detectedAt < 0; ++i) {
      QVERIFY(!watchdog.poll());
      if (watchdog.stalled()) detectedAt = clock.now_s();
      clock.advance(dt);
    }
    QVERIFY(detectedAt > 0);
    QVERIFY2(detectedAt - lastFrame <= 1.0, qPrintable(QString::number(detectedAt - lastFrame)));
    QVERIFY(detectedAt - lastFrame >= 0.5);  // not on a single missed frame
    QCOMPARE(stalls.size(), 1);
    QVERIFY(stalls[0][0].toString().contains("fake:"));

    // Reopening is tried every half second while it fails; the stall is reported only once.
    for (int i = 0; i < 60; ++i) {
      QVERIFY(!watchdog.poll());
      clock.advance(dt);
    }
    QCOMPARE(stalls.size(), 1);
    QVERIFY(watchdog.reopenAttempts() >= 3);
    QCOMPARE(camera.opens, watchdog.reopenAttempts());

    camera.healed = true;
    std::optional<hw::Frame> frame;
    for (int i = 0; i < 30 && !frame; ++i) {
      frame = watchdog.poll();
      clock.advance(dt);
    }
    QVERIFY(frame);
    QVERIFY(!watchdog.stalled());
    QCOMPARE(recoveries.size(), 1);
    QCOMPARE(watchdog.stallCount(), 1);
  }

  void grabberKeepsOnlyTheLatest() {
    GatedCamera camera;
    WallClock clock;
    hw::LatestFrameGrabber grabber(camera, clock);
    grabber.start();
    camera.gate.release(5);
    QVERIFY(camera.delivered.tryAcquire(5, 5000));
    // All five were grabbed before anyone looked: the consumer gets the newest only.
    std::optional<hw::Frame> frame;
    for (int i = 0; i < 100 && (!frame || frame->seq != 4); ++i) {
      auto f = grabber.waitLatest(50);
      if (f) frame = f;
    }
    QVERIFY(frame);
    QCOMPARE(frame->seq, std::uint64_t(4));
    QVERIFY(!grabber.takeLatest());
    QCOMPARE(grabber.grabbed(), std::uint64_t(5));
    QVERIFY(grabber.overwritten() >= 1);
    camera.gate.release(1);
    const auto next = grabber.waitLatest(5000);
    QVERIFY(next);
    QCOMPARE(next->seq, std::uint64_t(5));
    grabber.stop();
  }
};

QTEST_GUILESS_MAIN(TestCameraWatchdog)
#include "tst_camera_watchdog.moc"
