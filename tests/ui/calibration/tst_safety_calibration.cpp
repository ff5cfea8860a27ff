// Calibration from an image folder, on the real wizard: the folder is stepped through one image
// at a time (the live timer does not run for it), every Capture takes a new image, no frame
// counts twice (a frozen live camera neither), the result equals `retrace calibrate` and the
// core calibration of the same files, and too few or too alike views are called so on the
// result page instead of good. The images are opencv-doc's webcam views of a 9×6 board.
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "core/calibration/ChessboardCalibration.h"
#include "hardware/camera/ImageSequenceCamera.h"
#include "tests/support/FaultyCamera.h"
#include "ui/calibration/CalibrationCapturePage.h"
#include "ui/calibration/CalibrationWizard.h"

using namespace retrace;

namespace {
const QString kData = QStringLiteral("/usr/share/doc/opencv-doc/examples/data/");

/// Copies `names` from opencv-doc's data into `folder` (as `as`, when given); false when missing.
bool copyViews(const QStringList& names, const QString& folder, const QStringList& as = {}) {
  if (!QDir().mkpath(folder)) return false;
  for (int i = 0; i < names.size(); ++i) {
    const QString target = folder + "/" + (as.isEmpty() ? names[i] : as[i]);
    if (!QFile::copy(kData + names[i], target)) return false;
  }
  return true;
}

QStringList sampleViews() { return QDir(kData).entryList({"left??.jpg"}, QDir::Files); }

/// The verdict the result page shows.
QString verdictOf(ui::CalibrationWizard& wizard) {
  auto* label = wizard.findChild<QLabel*>("verdict");
  return label ? label->text() : QString();
}

/// A folder and the wizard on it (the live interval the Tools menu uses).
struct FolderRun {
  hw::ImageSequenceCamera camera;
  ui::CalibrationWizard wizard;
  explicit FolderRun(const QString& folder)
      : camera(folder), wizard(&camera, calibration::ChessboardSettings{}, nullptr, 100) {}
};
}  // namespace

class TestSafetyCalibration : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void stepsThroughAFolderOneImageAtATime();
  void capturesAllImagesOfAFolderAtOnce();
  void neverCapturesAFrozenLiveFrameTwice();
  void warnsAboutTooFewViews();
  void warnsAboutViewsTooAlike();

 private:
  /// fx and RMS of `retrace calibrate` on the folder's left*.jpg.
  void commandLineCalibration(const QString& folder, double* fx, double* rms);
  bool runToResultPage(ui::CalibrationWizard& wizard);

  QTemporaryDir dir_;
  QString views_;
  calibration::CalibrationResult core_;
};

void TestSafetyCalibration::initTestCase() {
  QVERIFY(dir_.isValid());
  const QStringList names = sampleViews();
  QCOMPARE(names.size(), 13);  // left01…left14 (opencv-doc has no left10)
  views_ = dir_.filePath("views");
  QVERIFY(copyViews(names, views_));
  // The core calibration of the same files, as `retrace calibrate` runs it.
  calibration::ChessboardCalibrator calibrator{calibration::ChessboardSettings{}};
  QString error;
  for (const QString& file : calibration::expandImagePattern(views_ + "/left*.jpg")) {
    QVERIFY2(calibrator.addImageFile(file, &error) || error.isEmpty(), qPrintable(error));
  }
  const auto result = calibrator.calibrate(&error);
  QVERIFY2(result, qPrintable(error));
  core_ = *result;
  qInfo("core: fx %.2f px, RMS %.3f px over %d views", core_.calibration.camera.fx_px, core_.rms_px,
        core_.usedViews);
}

void TestSafetyCalibration::commandLineCalibration(const QString& folder, double* fx, double* rms) {
  QProcess cli;
  cli.start(qEnvironmentVariable("RETRACE_EXE"),
            {"calibrate", "--images", folder + "/left*.jpg", "--out", dir_.filePath("cli.yml")});
  QVERIFY(cli.waitForFinished(120000));
  const QString out = QString::fromUtf8(cli.readAllStandardOutput());
  QCOMPARE(cli.exitCode(), 0);
  const auto fxMatch = QRegularExpression(R"(fx ([0-9.]+) px)").match(out);
  const auto rmsMatch = QRegularExpression(R"(RMS reprojection error ([0-9.]+) px)").match(out);
  QVERIFY2(fxMatch.hasMatch() && rmsMatch.hasMatch(), qPrintable(out));
  *fx = fxMatch.captured(1).toDouble();
  *rms = rmsMatch.captured(1).toDouble();
  QVERIFY2(!out.contains("warning:"), qPrintable(out));  // a good set of views
}

bool TestSafetyCalibration::runToResultPage(ui::CalibrationWizard& wizard) {
  QAbstractButton* next = wizard.button(QWizard::NextButton);
  if (!next->isEnabled()) return false;
  QTest::mouseClick(next, Qt::LeftButton);
  return wizard.result().has_value();
}

void TestSafetyCalibration::stepsThroughAFolderOneImageAtATime() {
  hw::ImageSequenceCamera camera(views_);
  QString error;
  QVERIFY2(camera.open(&error), qPrintable(error));
  // The live view's timer as the Tools menu opens it (100 ms): a folder must not run on it.
  ui::CalibrationWizard wizard(&camera, calibration::ChessboardSettings{}, nullptr, 100);
  wizard.show();
  QVERIFY(QTest::qWaitForWindowExposed(&wizard));
  QVERIFY(wizard.stepsThroughRecording());
  auto* page = wizard.findChild<ui::CalibrationCapturePage*>();
  QVERIFY(page);
  for (QTimer* timer : page->findChildren<QTimer*>()) QVERIFY(!timer->isActive());
  QCOMPARE(wizard.liveFrameSeq().value_or(99), std::uint64_t(0));  // the first image, not the last
  QVERIFY2(wizard.status().contains("Image 1 of 13"), qPrintable(wizard.status()));

  auto* capture = wizard.findChild<QPushButton*>("capture");
  auto* next = wizard.findChild<QPushButton*>("nextImage");
  QVERIFY(capture && next && next->isVisible());
  QSet<std::uint64_t> shown;
  QSet<std::uint64_t> captured;
  while (!wizard.recordingEnded()) {
    const std::uint64_t seq = wizard.liveFrameSeq().value();
    if (!capture->isEnabled()) {
      QVERIFY(shown.contains(seq) || !wizard.boardVisible());
      QTest::mouseClick(next, Qt::LeftButton);
      continue;
    }
    QVERIFY2(!shown.contains(seq), "an image came twice");
    shown.insert(seq);
    const int before = wizard.capturedViews();
    QTest::mouseClick(capture, Qt::LeftButton);
    QCOMPARE(wizard.capturedViews(), before + 1);
    captured.insert(seq);
    if (!wizard.recordingEnded()) {
      QVERIFY2(wizard.liveFrameSeq().value() == seq + 1, "Capture did not move to the next image");
    }
  }
  QCOMPARE(wizard.capturedViews(), 13);
  QCOMPARE(captured.size(), 13);
  // The last image stays shown, and it cannot be captured again.
  QVERIFY(!capture->isEnabled());
  QVERIFY(!wizard.captureView());
  QVERIFY2(wizard.status().contains("view 13 already"), qPrintable(wizard.status()));
  QCOMPARE(wizard.capturedViews(), 13);

  QVERIFY(runToResultPage(wizard));
  const auto& result = *wizard.result();
  const double fx = result.calibration.camera.fx_px;
  const double coreFx = core_.calibration.camera.fx_px;
  qInfo("wizard: fx %.2f px, RMS %.3f px over %d views", fx, result.rms_px, result.usedViews);
  QVERIFY2(std::abs(fx - coreFx) < 0.01 * coreFx, qPrintable(QString::number(fx)));
  QVERIFY(std::abs(result.rms_px - core_.rms_px) < 1e-3);
  double cliFx = 0.0, cliRms = 0.0;
  commandLineCalibration(views_, &cliFx, &cliRms);
  qInfo("retrace calibrate: fx %.2f px, RMS %.3f px", cliFx, cliRms);
  QVERIFY2(std::abs(fx - cliFx) < 0.01 * cliFx, qPrintable(QString("%1 vs %2").arg(fx).arg(cliFx)));
  QVERIFY(std::abs(result.rms_px - cliRms) < 1e-3 + 1e-9);
  QVERIFY2(verdictOf(wizard).contains("Good"), qPrintable(verdictOf(wizard)));
}

void TestSafetyCalibration::capturesAllImagesOfAFolderAtOnce() {
  FolderRun run(views_);
  QString error;
  QVERIFY2(run.camera.open(&error), qPrintable(error));
  run.wizard.show();
  QVERIFY(QTest::qWaitForWindowExposed(&run.wizard));
  QTest::mouseClick(run.wizard.findChild<QPushButton*>("captureAll"), Qt::LeftButton);
  QCOMPARE(run.wizard.capturedViews(), 13);
  QVERIFY(run.wizard.recordingEnded());
  QVERIFY(!run.wizard.findChild<QPushButton*>("capture")->isEnabled());
  QVERIFY(runToResultPage(run.wizard));
  const double fx = run.wizard.result()->calibration.camera.fx_px;
  QVERIFY(std::abs(fx - core_.calibration.camera.fx_px) < 0.01 * core_.calibration.camera.fx_px);
}

void TestSafetyCalibration::neverCapturesAFrozenLiveFrameTwice() {
  // A live camera that hangs hands out its last frame again (same sequence number).
  auto inner = std::make_unique<hw::ImageSequenceCamera>(views_);
  sim::FaultyCamera camera(std::move(inner));
  QString error;
  QVERIFY2(camera.open(&error), qPrintable(error));
  ui::CalibrationWizard wizard(&camera, calibration::ChessboardSettings{}, nullptr, 0);
  wizard.show();
  QVERIFY(QTest::qWaitForWindowExposed(&wizard));
  QVERIFY(!wizard.stepsThroughRecording());
  auto* capture = wizard.findChild<QPushButton*>("capture");
  QVERIFY(!wizard.findChild<QPushButton*>("nextImage")->isVisible());
  camera.setFrozen(true);
  QVERIFY(wizard.pollCamera());
  QVERIFY(wizard.boardVisible());
  QTest::mouseClick(capture, Qt::LeftButton);
  QCOMPARE(wizard.capturedViews(), 1);
  for (int i = 0; i < 3; ++i) {
    QVERIFY(wizard.pollCamera());
    QVERIFY(!capture->isEnabled());
    QVERIFY(!wizard.captureView());
    QCOMPARE(wizard.capturedViews(), 1);
  }
  QVERIFY2(wizard.status().contains("view 1 already"), qPrintable(wizard.status()));
  camera.setFrozen(false);  // a new frame: it may be captured
  QVERIFY(wizard.pollCamera());
  QVERIFY(capture->isEnabled());
  QTest::mouseClick(capture, Qt::LeftButton);
  QCOMPARE(wizard.capturedViews(), 2);
}

void TestSafetyCalibration::warnsAboutTooFewViews() {
  const QString folder = dir_.filePath("few");
  QVERIFY(copyViews(sampleViews().mid(0, 4), folder));
  FolderRun run(folder);
  QString error;
  QVERIFY2(run.camera.open(&error), qPrintable(error));
  run.wizard.show();
  QVERIFY(QTest::qWaitForWindowExposed(&run.wizard));
  QTest::mouseClick(run.wizard.findChild<QPushButton*>("captureAll"), Qt::LeftButton);
  QCOMPARE(run.wizard.capturedViews(), 4);
  QVERIFY(runToResultPage(run.wizard));
  const QString verdict = verdictOf(run.wizard);
  QVERIFY2(verdict.contains("Do not trust") && verdict.contains("Too few views: 4"),
           qPrintable(verdict));
  QVERIFY(!verdict.contains("Good"));
  QVERIFY(run.wizard.result()->quality.tooFew);
}

void TestSafetyCalibration::warnsAboutViewsTooAlike() {
  // The same photo under eleven names: what the old wizard made of a folder (every Capture took
  // the same frame), and a low RMS with a wrong focal length.
  const QString folder = dir_.filePath("alike");
  QStringList names, as;
  for (int i = 0; i < 11; ++i) {
    names << "left01.jpg";
    as << QString("same%1.jpg").arg(i, 2, 10, QChar('0'));
  }
  QVERIFY(copyViews(names, folder, as));
  FolderRun run(folder);
  QString error;
  QVERIFY2(run.camera.open(&error), qPrintable(error));
  run.wizard.show();
  QVERIFY(QTest::qWaitForWindowExposed(&run.wizard));
  QTest::mouseClick(run.wizard.findChild<QPushButton*>("captureAll"), Qt::LeftButton);
  QCOMPARE(run.wizard.capturedViews(), 11);  // eleven images, each captured once
  QVERIFY(runToResultPage(run.wizard));
  const auto& result = *run.wizard.result();
  qInfo("eleven copies of one view: fx %.1f px, RMS %.3f px", result.calibration.camera.fx_px,
        result.rms_px);
  const QString verdict = verdictOf(run.wizard);
  QVERIFY2(verdict.contains("Do not trust") && verdict.contains("too alike") &&
               verdict.contains("10 view(s) repeat an earlier one"),
           qPrintable(verdict));
  QVERIFY(!verdict.contains("Too few"));
  QCOMPARE(result.quality.repeatedViews, 10);
}

QTEST_MAIN(TestSafetyCalibration)
#include "tst_safety_calibration.moc"
