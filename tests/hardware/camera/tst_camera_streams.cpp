// images:, file: and device: cameras built from URIs: every frame in order with timestamps, and
// bad files reported instead of crashing.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "hardware/camera/CameraFactory.h"
#include "hardware/camera/ImageSequenceCamera.h"
#include "hardware/camera/VideoFileCamera.h"

using namespace retrace;

namespace {
/// Frame i shows its number as a bright bar at column 8 + 12 i, so order survives compression.
cv::Mat numberedFrame(int i) {
  cv::Mat image(96, 128, CV_8UC3, cv::Scalar(20, 20, 20));
  cv::rectangle(image, cv::Rect(8 + 12 * i, 10, 8, 76), cv::Scalar(255, 255, 255), cv::FILLED);
  return image;
}

/// The frame number an image shows (the brightest bar's position).
int frameNumber(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image;
  int best = -1;
  double bestValue = -1;
  for (int i = 0; i < 9; ++i) {
    const double v = cv::mean(grey(cv::Rect(8 + 12 * i, 10, 8, 76)))[0];
    if (v > bestValue) {
      bestValue = v;
      best = i;
    }
  }
  return best;
}

QString writeVideo(const QString& path, int frames, double fps) {
  cv::VideoWriter writer(path.toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps,
                         cv::Size(128, 96));
  if (!writer.isOpened()) return {};
  for (int i = 0; i < frames; ++i) writer.write(numberedFrame(i));
  writer.release();
  return path;
}

std::unique_ptr<hw::Camera> camera(const QString& uri) {
  QString error;
  hw::CameraContext context;
  auto c = hw::makeCamera(uri, context, &error);
  if (!c) qWarning("%s", qPrintable(error));
  return c;
}
}  // namespace

class TestCameraStreams : public QObject {
  Q_OBJECT

 private slots:
  void imageFolderInOrder_data() {
    QTest::addColumn<bool>("withTimes");
    QTest::newRow("frame rate") << false;
    QTest::newRow("times.txt") << true;
  }
  void imageFolderInOrder() {
    QFETCH(bool, withTimes);
    QTemporaryDir dir;
    // img2 must come before img10: natural order, not byte order.
    QFile times(dir.filePath("times.txt"));
    if (withTimes) QVERIFY(times.open(QIODevice::WriteOnly));
    for (int i = 0; i < 9; ++i) {
      const QString name = QStringLiteral("img%1.png").arg(i * 2);
      QVERIFY(cv::imwrite(dir.filePath(name).toStdString(), numberedFrame(i)));
      if (withTimes)
        times.write(QStringLiteral("%1 %2\n").arg(name).arg(100.0 + 0.25 * i).toUtf8());
    }
    if (withTimes) times.close();
    auto cam = camera(QStringLiteral("images:%1?fps=4").arg(dir.path()));
    QVERIFY(cam);
    QString error;
    QVERIFY2(cam->open(&error), qPrintable(error));
    for (int i = 0; i < 9; ++i) {
      const auto frame = cam->grab();
      QVERIFY(frame);
      QCOMPARE(frame->seq, std::uint64_t(i));
      QCOMPARE(frameNumber(frame->image), i);
      QCOMPARE(frame->t_s, withTimes ? 100.0 + 0.25 * i : 0.25 * i);
    }
    QVERIFY(!cam->grab());
    auto* stream = static_cast<hw::ImageSequenceCamera*>(cam.get());
    QVERIFY(stream->atEnd());
    QCOMPARE(stream->stats().delivered, std::uint64_t(9));
    QCOMPARE(cam->model().width, 128);
  }

  void corruptImageIsSkippedAndReported() {
    QTemporaryDir dir;
    QVERIFY(cv::imwrite(dir.filePath("a1.png").toStdString(), numberedFrame(0)));
    QFile bad(dir.filePath("a2.png"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("\x89PNG not really");
    bad.close();
    QVERIFY(cv::imwrite(dir.filePath("a3.png").toStdString(), numberedFrame(2)));
    hw::ImageSequenceCamera cam(dir.path());
    QString error;
    QVERIFY(cam.open(&error));
    QStringList problems;
    connect(&cam, &hw::StreamCamera::problem, this, [&](const QString& m) { problems << m; });
    QCOMPARE(frameNumber(cam.grab()->image), 0);
    const auto third = cam.grab();
    QVERIFY(third);
    QCOMPARE(frameNumber(third->image), 2);
    QCOMPARE(third->seq, std::uint64_t(1));
    QCOMPARE(problems.size(), 1);
    QVERIFY(problems[0].contains("a2.png"));
    QCOMPARE(cam.stats().dropped, std::uint64_t(1));
  }

  void badTimesFile_data() {
    QTest::addColumn<QString>("times");
    QTest::addColumn<QString>("message");
    QTest::newRow("decreasing") << "0.5\n0.4\n"
                                << "does not increase";
    QTest::newRow("too few") << "0.5\n"
                             << "1 times for 2 images";
    QTest::newRow("not a number") << "x\n0.4\n"
                                  << "times.txt:1";
    QTest::newRow("wrong name") << "b.png 0\nb.png 1\n"
                                << "names 'b.png'";
  }
  void badTimesFile() {
    QFETCH(QString, times);
    QFETCH(QString, message);
    QTemporaryDir dir;
    QVERIFY(cv::imwrite(dir.filePath("a.png").toStdString(), numberedFrame(0)));
    QVERIFY(cv::imwrite(dir.filePath("b.png").toStdString(), numberedFrame(1)));
    QFile file(dir.filePath("times.txt"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(times.toUtf8());
    file.close();
    hw::ImageSequenceCamera cam(dir.path());
    QString error;
    QVERIFY(!cam.open(&error));
    QVERIFY2(error.contains(message), qPrintable(error));
  }

  void videoFileInOrder() {
    QTemporaryDir dir;
    const QString path = writeVideo(dir.filePath("clip.avi"), 9, 5.0);
    QVERIFY(!path.isEmpty());
    auto cam = camera("file:" + path);
    QVERIFY(cam);
    QString error;
    QVERIFY2(cam->open(&error), qPrintable(error));
    auto* video = static_cast<hw::VideoFileCamera*>(cam.get());
    QCOMPARE(video->declaredFrameCount(), 9);
    for (int i = 0; i < 9; ++i) {
      const auto frame = cam->grab();
      QVERIFY2(frame, qPrintable(QString::number(i)));
      QCOMPARE(frame->seq, std::uint64_t(i));
      QCOMPARE(frameNumber(frame->image), i);
      QCOMPARE(frame->t_s, 0.2 * i);
    }
    QVERIFY(!cam->grab());
    QVERIFY(video->atEnd());
    QVERIFY2(video->lastError().isEmpty(), qPrintable(video->lastError()));
    QCOMPARE(cam->model().width, 128);
    QCOMPARE(cam->model().height, 96);
  }

  void truncatedVideoIsReported() {
    QTemporaryDir dir;
    const QString path = writeVideo(dir.filePath("clip.avi"), 9, 5.0);
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadWrite));
    const qint64 size = file.size();
    // Keep the header and about half of the frames.
    QVERIFY(file.resize(size / 2));
    file.close();
    hw::VideoFileCamera cam(path);
    QString error;
    if (!cam.open(&error)) {
      QVERIFY2(error.contains("clip.avi"), qPrintable(error));  // refused at open: also fine
      return;
    }
    int frames = 0;
    while (cam.grab()) ++frames;
    QVERIFY(frames < 9);
    QVERIFY(cam.atEnd());
    QVERIFY2(cam.lastError().contains("truncated"), qPrintable(cam.lastError()));
  }

  void garbageVideoIsRefused() {
    QTemporaryDir dir;
    QFile file(dir.filePath("clip.avi"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(QByteArray(4096, 'x'));
    file.close();
    hw::VideoFileCamera cam(file.fileName());
    QString error;
    QVERIFY(!cam.open(&error));
    QVERIFY2(error.contains("clip.avi"), qPrintable(error));
    QVERIFY(!cam.grab());
  }

  void badUris_data() {
    QTest::addColumn<QString>("uri");
    QTest::addColumn<QString>("message");
    QTest::newRow("no scheme") << "clip.avi"
                               << "not a camera URI";
    QTest::newRow("unknown") << "usb:3"
                             << "unknown camera scheme 'usb'";
    QTest::newRow("option") << "images:/tmp?speed=3"
                            << "unknown option 'speed'";
    QTest::newRow("fps") << "images:/tmp?fps=-1"
                         << "'fps' must be a positive number";
    QTest::newRow("empty") << "file:"
                           << "names no file";
    QTest::newRow("sim alone") << "sim:"
                               << "needs a simulation";
    QTest::newRow("device alone") << "device:0"
                                  << "needs a clock";
    QTest::newRow("calibration") << "images:/tmp?calibration=/nonexistent.yml"
                                 << "no such file";
  }
  void badUris() {
    QFETCH(QString, uri);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!hw::makeCamera(uri, {}, &error));
    QVERIFY2(error.contains(message), qPrintable(error));
  }

  void missingDeviceIsReported() {
    SimulatedClock clock;
    hw::CameraContext context;
    context.clock = &clock;
    QString error;
    auto cam = hw::makeCamera("device:/dev/retrace-no-such-camera?width=640&height=480&fps=30",
                              context, &error);
    QVERIFY2(cam, qPrintable(error));
    QVERIFY(!cam->open(&error));
    QVERIFY2(error.contains("retrace-no-such-camera"), qPrintable(error));
  }
};

QTEST_GUILESS_MAIN(TestCameraStreams)
#include "tst_camera_streams.moc"
