// The calibration wizard, driven offscreen with an `images:` camera over OpenCV's real webcam
// views of a 9×6 board (opencv-doc's left01…left14.jpg): detection, the folder stepped through
// image by image, the coverage map, the captures, a result that matches OpenCV's reference, and the
// YAML saved and attached.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgcodecs.hpp>

#include "core/vision/CameraFile.h"
#include "hardware/camera/ImageSequenceCamera.h"
#include "ui/calibration/CalibrationWizard.h"

using namespace retrace;

namespace {
const QString kData = QStringLiteral("/usr/share/doc/opencv-doc/examples/data/");
}  // namespace

class TestCalibrationWizard : public QObject {
  Q_OBJECT

 private slots:
  void calibratesFromTheLiveView() {
    QTemporaryDir dir;
    const QString images = dir.filePath("views");
    QVERIFY(QDir().mkpath(images));
    int copied = 0;
    for (const QString& name : QDir(kData).entryList({"left??.jpg"}, QDir::Files)) {
      QVERIFY(QFile::copy(kData + name, images + "/" + name));
      ++copied;
    }
    QCOMPARE(copied, 13);
    // Last, a view without the board, of the same size.
    QVERIFY(cv::imwrite((images + "/left99.png").toStdString(), cv::Mat(480, 640, CV_8UC1, 128)));

    hw::ImageSequenceCamera camera(images);
    QString error;
    QVERIFY2(camera.open(&error), qPrintable(error));
    calibration::ChessboardSettings board;  // 9×6 inner corners, 25 mm
    board.fix_aspect = true;                // as OpenCV's reference was made
    ui::CalibrationWizard wizard(&camera, board, nullptr, 0);
    QSignalSpy attached(&wizard, &ui::CalibrationWizard::calibrationAttached);
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));

    auto* capture = wizard.findChild<QPushButton*>("capture");
    QVERIFY(capture);
    // The folder's first image is shown at once (it has the board), nothing captured yet.
    QCOMPARE(wizard.liveFrameSeq().value_or(99), std::uint64_t(0));
    QVERIFY(capture->isEnabled());
    QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
    // The folder is stepped through: its first image is shown, Capture takes the image shown and
    // moves on, Next image skips one.
    auto* next = wizard.findChild<QPushButton*>("nextImage");
    QVERIFY(next);
    QSet<std::uint64_t> frames;
    while (!wizard.recordingEnded()) {
      QVERIFY(wizard.liveFrameSeq().has_value());
      frames.insert(*wizard.liveFrameSeq());
      QVERIFY(!wizard.liveImage().isNull());
      QCOMPARE(capture->isEnabled(), wizard.boardVisible());
      QTest::mouseClick(capture->isEnabled() ? capture : next, Qt::LeftButton);
    }
    QCOMPARE(frames.size(), 14);
    QCOMPARE(wizard.capturedViews(), 13);
    QVERIFY(!wizard.boardVisible());  // the last frame has no board
    QVERIFY(!wizard.captureView());
    QVERIFY(wizard.status().contains("not in view"));
    QCOMPARE(wizard.capturedViews(), 13);
    QCOMPARE(wizard.coverage().views(), 13);
    const double covered = wizard.coverage().coveredFraction();
    qInfo("coverage %.0f%% of the image", 100.0 * covered);
    QVERIFY(covered > 0.5);
    QVERIFY(covered < 1.0);  // these views leave the image's corners out
    QVERIFY(wizard.button(QWizard::NextButton)->isEnabled());

    // The result page calibrates.
    wizard.next();
    QVERIFY(wizard.result().has_value());
    const auto& result = *wizard.result();
    const CameraModel& c = result.calibration.camera;
    qInfo("fx %.2f fy %.2f cx %.2f cy %.2f RMS %.3f px", c.fx_px, c.fy_px, c.cx_px, c.cy_px,
          result.rms_px);
    QVERIFY(std::abs(c.fx_px - 535.9) < 0.01 * 535.9);
    QVERIFY(result.rms_px < 0.5);
    auto* summary = wizard.findChild<QLabel*>("summary");
    QVERIFY(summary);
    QVERIFY2(summary->text().contains(QString::number(result.rms_px, 'f', 3)),
             qPrintable(summary->text()));
    QVERIFY(!wizard.button(QWizard::FinishButton)->isEnabled());

    // Save and attach.
    const QString yml = dir.filePath("webcam.yml");
    auto* path = wizard.findChild<QLineEdit*>("path");
    QVERIFY(path);
    path->clear();
    QTest::keyClicks(path, yml);
    QCOMPARE(wizard.calibrationPath(), yml);
    QTest::mouseClick(wizard.findChild<QPushButton*>("save"), Qt::LeftButton);
    QCOMPARE(attached.count(), 1);
    QVERIFY(wizard.button(QWizard::FinishButton)->isEnabled());
    const auto back = vision::readCameraFile(yml, &error);
    QVERIFY2(back, qPrintable(error));
    QCOMPARE(back->camera.width, 640);
    QVERIFY(std::abs(back->camera.fx_px - c.fx_px) < 1e-6 * c.fx_px);
    const QString uri = attached.first().at(0).toString();
    QCOMPARE(uri, wizard.attachedCameraUri());
    QVERIFY2(uri.startsWith("images:" + images), qPrintable(uri));
    QVERIFY2(uri.endsWith("?calibration=" + QFileInfo(yml).absoluteFilePath()), qPrintable(uri));
    QVERIFY(wizard.findChild<QLabel*>("saved")->text().contains(uri));

    // An unwritable place is reported on the page, and nothing is attached.
    path->setText(dir.filePath("missing/folder/camera.yml"));
    emit path->textEdited(path->text());
    QTest::mouseClick(wizard.findChild<QPushButton*>("save"), Qt::LeftButton);
    QCOMPARE(attached.count(), 1);
    QVERIFY(wizard.findChild<QLabel*>("saved")->text().contains("cannot be written"));
    QVERIFY(!wizard.button(QWizard::FinishButton)->isEnabled());
  }
};

QTEST_MAIN(TestCalibrationWizard)
#include "tst_calibration_wizard.moc"
