// Reading OpenCV calibration files: OpenCV's own sample result, and each kind of broken file
// refused with a message naming the file and the key.
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "core/vision/CameraFile.h"

using namespace retrace;
using namespace retrace::vision;

namespace {
const QString kSample =
    QStringLiteral("/usr/share/doc/opencv-doc/examples/data/left_intrinsics.yml");

QString writeText(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly)) return {};
  f.write(text);
  return path;
}

const QByteArray kGood =
    "%YAML:1.0\n---\nimage_width: 320\nimage_height: 240\n"
    "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
    "   data: [ 265.2, 0., 159.5, 0., 265.2, 119.5, 0., 0., 1. ]\n"
    "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
    "   data: [ -0.1, 0.02, 0., 0., 0. ]\n";
}  // namespace

class TestCameraFile : public QObject {
  Q_OBJECT

 private slots:
  void readsOpenCvsCalibrationSample() {
    QString error;
    const auto c = readCameraFile(kSample, &error);
    QVERIFY2(c, qPrintable(error));
    QCOMPARE(c->camera.width, 640);
    QCOMPARE(c->camera.height, 480);
    QVERIFY(std::abs(c->camera.fx_px - 535.9157) < 1e-3);
    QVERIFY(std::abs(c->camera.fy_px - 535.9157) < 1e-3);
    QVERIFY(std::abs(c->camera.cx_px - 342.2832) < 1e-3);
    QVERIFY(std::abs(c->camera.cy_px - 235.5708) < 1e-3);
    QCOMPARE(int(c->distortion.size()), 5);
    QVERIFY(std::abs(c->camera.k1 - -0.26637) < 1e-4);
    // k3 = 0.238 and the tangential terms reach the camera model: no separate undistortion.
    QVERIFY(std::abs(c->camera.k3 - 0.23839) < 1e-4);
    QVERIFY(std::abs(c->camera.p1 - 0.0017832) < 1e-6);
    QVERIFY(std::abs(c->camera.p2 - -0.00028122) < 1e-7);
    QVERIFY(!c->needsFullDistortion());
    QCOMPARE(c->camera.mount.source, retrace::CameraMount::Source::Assumed);
  }

  void readsTheMount() {
    QTemporaryDir dir;
    QByteArray text = kGood;
    text += "camera_pitch_deg: 8.5\ncamera_roll_deg: -2.\n";
    const QString path = writeText(dir, QStringLiteral("mount.yml"), text);
    QString error;
    const auto c = readCameraFile(path, &error);
    QVERIFY2(c, qPrintable(error));
    QCOMPARE(c->camera.mount.pitch_deg, 8.5);
    QCOMPARE(c->camera.mount.roll_deg, -2.0);
    QCOMPARE(c->camera.mount.source, retrace::CameraMount::Source::Calibration);
    const QString copy = dir.filePath(QStringLiteral("copy.yml"));
    QVERIFY2(writeCameraFile(copy, *c, &error), qPrintable(error));
    const auto again = readCameraFile(copy, &error);
    QVERIFY2(again, qPrintable(error));
    QCOMPARE(again->camera, c->camera);

    QByteArray bad = kGood;
    bad += "camera_pitch_deg: 60.\n";
    const QString badPath = writeText(dir, QStringLiteral("steep.yml"), bad);
    QVERIFY(!readCameraFile(badPath, &error));
    QVERIFY2(error.contains(QStringLiteral("steep.yml")) &&
                 error.contains(QStringLiteral("camera_pitch_deg")),
             qPrintable(error));
  }

  void roundTripsThroughWrite() {
    QTemporaryDir dir;
    const QString path = writeText(dir, QStringLiteral("good.yml"), kGood);
    QString error;
    const auto c = readCameraFile(path, &error);
    QVERIFY2(c, qPrintable(error));
    QVERIFY(!c->needsFullDistortion());
    QCOMPARE(c->camera.k1, -0.1);
    const QString copy = dir.filePath(QStringLiteral("copy.yml"));
    QVERIFY2(writeCameraFile(copy, *c, &error), qPrintable(error));
    const auto again = readCameraFile(copy, &error);
    QVERIFY2(again, qPrintable(error));
    QCOMPARE(again->camera, c->camera);
    QCOMPARE(again->distortion, c->distortion);
  }

  void undistortsWithAllCoefficients() {
    const auto c = readCameraFile(kSample);
    QVERIFY(c);
    // A corner pixel moves outwards under barrel-distortion removal; the centre stays.
    const auto out = undistortPixels({cv::Point2f(5, 5), cv::Point2f(342.2832f, 235.5708f)}, *c);
    QCOMPARE(int(out.size()), 2);
    QVERIFY(out[0].x < 5.0f && out[0].y < 5.0f);
    QVERIFY(std::abs(out[1].x - 342.2832f) < 1e-3f && std::abs(out[1].y - 235.5708f) < 1e-3f);
  }

  void refusesBrokenFiles_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("mentions");
    QByteArray noMatrix = kGood;
    noMatrix.replace("camera_matrix", "camera_matrixx");
    QTest::newRow("no camera_matrix") << noMatrix << "'camera_matrix' is missing";
    QByteArray wrongShape = kGood;
    wrongShape.replace(
        "   rows: 3\n   cols: 3\n   dt: d\n   data: [ 265.2, 0., 159.5, 0., 265.2, 119.5, 0., 0., "
        "1. ]",
        "   rows: 2\n   cols: 3\n   dt: d\n   data: [ 265.2, 0., 159.5, 0., 265.2, 119.5 ]");
    QTest::newRow("2×3 matrix") << wrongShape << "3×3";
    QByteArray zeroFocal = kGood;
    zeroFocal.replace("[ 265.2, 0., 159.5", "[ 0., 0., 159.5");
    QTest::newRow("zero focal length") << zeroFocal << "positive focal";
    QByteArray noWidth = kGood;
    noWidth.replace("image_width: 320\n", "");
    QTest::newRow("no image_width") << noWidth << "'image_width'";
    QByteArray badHeight = kGood;
    badHeight.replace("image_height: 240", "image_height: -4");
    QTest::newRow("negative image_height") << badHeight << "'image_height'";
    QByteArray badDistortion = kGood;
    badDistortion.replace("cols: 5\n   dt: d\n   data: [ -0.1, 0.02, 0., 0., 0. ]",
                          "cols: 3\n   dt: d\n   data: [ -0.1, 0.02, 0. ]");
    QTest::newRow("3 distortion coefficients") << badDistortion << "'distortion_coefficients'";
    QTest::newRow("not YAML") << QByteArray("\x89PNG\r\n garbage {[")
                              << "not an OpenCV calibration file";
    QTest::newRow("truncated") << kGood.left(120) << "good";
    QTest::newRow("over 1 MiB") << kGood + QByteArray(1 << 20, '#')
                                << "is too large (" + QString::number(kGood.size() + (1 << 20)) +
                                       " bytes; at most 1048576)";
    QTest::newRow("nested 100000 deep")
        << kGood + "extra: " + QByteArray(100000, '[')
        << "not an OpenCV calibration file: nested too deeply: more than 32 levels";
  }

  void refusesBrokenFiles() {
    QFETCH(QByteArray, text);
    QFETCH(QString, mentions);
    QTemporaryDir dir;
    const QString path = writeText(dir, QStringLiteral("broken.yml"), text);
    QString error;
    QVERIFY(!readCameraFile(path, &error));
    QVERIFY2(error.startsWith(path), qPrintable(error));
    QVERIFY2(
        error.contains(mentions == QLatin1String("good") ? QStringLiteral("broken.yml") : mentions),
        qPrintable(error));
    QVERIFY(!error.contains(QLatin1Char('\n')));
  }

  void refusesAMissingFile() {
    QString error;
    QVERIFY(!readCameraFile(QStringLiteral("/nonexistent/K.yml"), &error));
    QVERIFY2(error.contains(QStringLiteral("/nonexistent/K.yml")), qPrintable(error));
  }
};

QTEST_GUILESS_MAIN(TestCameraFile)
#include "tst_camera_file.moc"
