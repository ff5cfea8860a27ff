// `retrace calibrate --images 'DIR/left*.jpg' --board 9x6 --square-m 0.025 --out camera.yml`:
// chessboard calibration of a camera, written as OpenCV's calibration sample writes it.
#include <QCoreApplication>
#include <QRegularExpression>

#include "app/Arguments.h"
#include "app/Command.h"
#include "core/Elide.h"
#include "core/calibration/ChessboardCalibration.h"

namespace retrace::app {

namespace {

class CalibrateCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(CalibrateCommand)

 public:
  QString name() const override { return QStringLiteral("calibrate"); }
  QString summary() const override {
    return tr("Calibrate a camera from chessboard images and write an OpenCV calibration file.");
  }
  void addOptions(QCommandLineParser& parser) const override {
    parser.addOption({"images",
                      tr("The chessboard images: a pattern such as 'DIR/left*.jpg' (quote it) or "
                         "a folder."),
                      tr("pattern")});
    parser.addOption(
        {"board", tr("Inner corners of the board, COLUMNSxROWS (default 9x6)."), tr("WxH")});
    parser.addOption(
        {"square-m", tr("Side of one square in metres (default 0.025)."), tr("metres")});
    parser.addOption({"fix-aspect", tr("Keep fx = fy (OpenCV's CALIB_FIX_ASPECT_RATIO).")});
    parser.addOption({"out", tr("The calibration file to write (YAML)."), tr("file")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    if (!noPositionalArguments(parser, console)) return kExitUsage;
    const auto images = requiredOption(parser, "images", console);
    if (!images) return kExitUsage;
    const auto out = requiredOption(parser, "out", console);
    if (!out) return kExitUsage;
    const auto square = numberOption(parser, "square-m", 0.025, 1e-4, 10.0, console);
    if (!square) return kExitUsage;

    calibration::ChessboardSettings settings;
    settings.square_m = *square;
    settings.fix_aspect = parser.isSet("fix-aspect");
    if (parser.isSet("board")) {
      static const QRegularExpression boardPattern(QStringLiteral("^(\\d+)[xX](\\d+)$"));
      const auto match = boardPattern.match(parser.value("board"));
      const int columns = match.hasMatch() ? match.captured(1).toInt() : 0;
      const int rows = match.hasMatch() ? match.captured(2).toInt() : 0;
      // OpenCV's chessboard detector needs at least 3 inner corners each way.
      if (columns < 3 || rows < 3 || columns > 100 || rows > 100) {
        return console.fail(kExitUsage,
                            tr("--board: expected inner corners as COLUMNSxROWS, each from 3 to "
                               "100 (e.g. 9x6), got '%1'")
                                .arg(elide(parser.value("board"))));
      }
      settings.inner_columns = columns;
      settings.inner_rows = rows;
    }

    const QStringList files = calibration::expandImagePattern(*images);
    if (files.isEmpty()) {
      return console.fail(kExitUsage, tr("--images: no image matches '%1'").arg(*images));
    }
    calibration::ChessboardCalibrator calibrator(settings);
    QTextStream& o = console.out();
    for (const QString& file : files) {
      QString error;
      if (!calibrator.addImageFile(file, &error) && !error.isEmpty()) {
        return console.fail(kExitUsage, error);
      }
    }
    QString error;
    const auto result = calibrator.calibrate(&error);
    if (!result) return console.fail(kExitTaskFailed, error);

    const CameraModel& c = result->calibration.camera;
    o << tr("board found in %1 of %2 images").arg(result->usedViews).arg(files.size()) << '\n';
    for (const calibration::CalibrationView& v : result->views) {
      if (!v.boardFound) {
        o << tr("  %1: no board").arg(v.name) << '\n';
      } else {
        o << tr("  %1: %2 px%3")
                 .arg(v.name)
                 .arg(v.error_px, 0, 'f', 3)
                 .arg(v.bad ? tr("  (bad view: much worse than the others)") : QString())
          << '\n';
      }
    }
    o << tr("image %1×%2, fx %3 px, fy %4 px, cx %5 px, cy %6 px")
             .arg(c.width)
             .arg(c.height)
             .arg(c.fx_px, 0, 'f', 2)
             .arg(c.fy_px, 0, 'f', 2)
             .arg(c.cx_px, 0, 'f', 2)
             .arg(c.cy_px, 0, 'f', 2)
      << '\n';
    QStringList distortion;
    for (double d : result->calibration.distortion) distortion << QString::number(d, 'g', 5);
    o << tr("distortion %1").arg(distortion.join(QLatin1Char(' '))) << '\n';
    o << tr("RMS reprojection error %1 px").arg(result->rms_px, 0, 'f', 3) << '\n';
    for (const QString& warning : calibration::calibrationWarnings(result->quality)) {
      o << tr("warning: %1").arg(warning) << '\n';
    }
    if (!calibration::writeCalibrationFile(*out, *result, &error)) {
      return console.fail(kExitTaskFailed, error);
    }
    o << tr("wrote %1").arg(*out) << Qt::endl;
    return kExitSuccess;
  }
};

}  // namespace
}  // namespace retrace::app

using retrace::app::CalibrateCommand;
RETRACE_REGISTER_COMMAND(CalibrateCommand)
