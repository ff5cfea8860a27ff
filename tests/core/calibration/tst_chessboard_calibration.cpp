// Chessboard calibration on the real webcam images of Debian's opencv-doc package, against
// OpenCV's own result stored beside them (left_intrinsics.yml).
#include <QDir>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/calibration/ChessboardCalibration.h"
#include "core/vision/CameraFile.h"
#include "tests/support/RetraceProcess.h"

using namespace retrace;

namespace {
const QString kData = QStringLiteral("/usr/share/doc/opencv-doc/examples/data");
}

class TestChessboardCalibration : public QObject {
  Q_OBJECT

 private slots:
  void matchesOpenCvReference() {
    const QStringList files = calibration::expandImagePattern(kData + "/left*.jpg");
    // left01 … left14 without left10, plus left.jpg? No: "left*.jpg" also matches left.jpg only
    // when present; keep only the numbered views, as OpenCV's reference did.
    QStringList numbered;
    for (const QString& f : files) {
      if (QFileInfo(f).baseName().size() == 6) numbered << f;
    }
    QCOMPARE(numbered.size(), 13);
    QVERIFY(numbered.first().endsWith("left01.jpg"));
    QVERIFY(numbered.last().endsWith("left14.jpg"));

    calibration::ChessboardSettings settings;
    settings.fix_aspect = true;
    calibration::ChessboardCalibrator calibrator(settings);
    for (const QString& f : numbered) {
      QString error;
      QVERIFY2(calibrator.addImageFile(f, &error), qPrintable(f + ": " + error));
    }
    QString error;
    const auto result = calibrator.calibrate(&error);
    QVERIFY2(result, qPrintable(error));

    cv::FileStorage reference(QString(kData + "/left_intrinsics.yml").toStdString(),
                              cv::FileStorage::READ);
    QVERIFY(reference.isOpened());
    cv::Mat K;
    reference["camera_matrix"] >> K;
    const double refFx = K.at<double>(0, 0), refCx = K.at<double>(0, 2), refCy = K.at<double>(1, 2);
    const CameraModel& c = result->calibration.camera;
    qInfo("fx %.3f fy %.3f cx %.3f cy %.3f rms %.4f (reference fx %.3f cx %.3f cy %.3f)", c.fx_px,
          c.fy_px, c.cx_px, c.cy_px, result->rms_px, refFx, refCx, refCy);
    QCOMPARE(c.width, 640);
    QCOMPARE(c.height, 480);
    QVERIFY(std::abs(c.fx_px - refFx) < 0.01 * refFx);
    QVERIFY(std::abs(c.fy_px - refFx) < 0.01 * refFx);
    QCOMPARE(c.fx_px, c.fy_px);  // fixed aspect ratio 1
    QVERIFY(std::abs(c.cx_px - refCx) < 5.0);
    QVERIFY(std::abs(c.cy_px - refCy) < 5.0);
    QVERIFY(result->rms_px < 0.5);
    QVERIFY(result->rms_px > 0.05);  // real corners are never exact
    QCOMPARE(result->usedViews, 13);
    QCOMPARE(result->calibration.distortion.size(), size_t(5));

    // The reference's per-view errors single out left02 (1.18 px against about 0.2 px).
    int bad = 0;
    for (const auto& v : result->views) {
      QVERIFY(v.boardFound);
      QVERIFY(v.error_px > 0.0);
      if (v.bad) {
        ++bad;
        QCOMPARE(v.name, QStringLiteral("left02.jpg"));
      }
    }
    QCOMPARE(bad, 1);

    // The file has OpenCV's keys and reads back through the route's camera reader.
    QTemporaryDir dir;
    const QString path = dir.filePath("camera.yml");
    QVERIFY2(calibration::writeCalibrationFile(path, *result, &error), qPrintable(error));
    const auto back = vision::readCameraFile(path, &error);
    QVERIFY2(back, qPrintable(error));
    QCOMPARE(back->camera, result->calibration.camera);
    QCOMPARE(back->distortion, result->calibration.distortion);
    cv::FileStorage written(path.toStdString(), cv::FileStorage::READ);
    for (const char* key :
         {"nframes", "image_width", "image_height", "board_width", "board_height", "square_size",
          "aspectRatio", "flags", "camera_matrix", "distortion_coefficients",
          "avg_reprojection_error", "per_view_reprojection_errors"}) {
      QVERIFY2(!written[key].empty(), key);
    }
    QCOMPARE(int(written["flags"].real()), int(reference["flags"].real()));
    QCOMPARE(int(written["nframes"].real()), 13);
  }

  void tooFewViewsIsAnError() {
    calibration::ChessboardCalibrator calibrator({});
    QString error;
    QVERIFY(calibrator.addImageFile(kData + "/left01.jpg", &error));
    QVERIFY(!calibrator.addImageFile(kData + "/aloeL.jpg", &error));  // no board, other size
    QVERIFY(error.contains("aloeL.jpg"));
    QVERIFY(!calibrator.calibrate(&error));
    QVERIFY(error.contains("at least 3"));
  }

  void noBoardIsNotAnError() {
    calibration::ChessboardCalibrator calibrator({});
    const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(128));
    QString error = "x";
    QVERIFY(!calibrator.addView(blank, "blank", &error));
    QVERIFY(error.isEmpty());
    QCOMPARE(calibrator.views().size(), size_t(1));
    QVERIFY(!calibrator.views()[0].boardFound);
  }

  void commandLine() {
    QTemporaryDir dir;
    const QString out = dir.filePath("camera.yml");
    const auto r = test::runRetrace({"calibrate", "--images", kData + "/left[01]*.jpg", "--board",
                                     "9x6", "--square-m", "0.025", "--fix-aspect", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.out.contains("RMS reprojection error"));
    QVERIFY(r.out.contains("left02.jpg"));
    QVERIFY(r.out.contains("bad view"));
    QVERIFY(QFileInfo::exists(out));

    const auto bad = test::runRetrace(
        {"calibrate", "--images", kData + "/left*.jpg", "--board", "9by6", "--out", out});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY(bad.err.contains("--board"));
    const auto none =
        test::runRetrace({"calibrate", "--images", dir.filePath("nothing*.jpg"), "--out", out});
    QCOMPARE(none.exitCode, 2);
    QVERIFY(none.err.contains("no image matches"));
  }
};

QTEST_GUILESS_MAIN(TestChessboardCalibration)
#include "tst_chessboard_calibration.moc"
