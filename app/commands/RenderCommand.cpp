// `retrace render`: one frame of the simulated camera, written as an image file.
#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "app/Arguments.h"
#include "app/Command.h"
#include "core/AtomicFile.h"
#include "hardware/sim/Renderer.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::app {

class RenderCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(RenderCommand)

 public:
  QString name() const override { return QStringLiteral("render"); }
  QString summary() const override {
    return QCoreApplication::translate("RenderCommand",
                                       "Render what the simulated camera sees at a pose.");
  }

  void addOptions(QCommandLineParser& parser) const override {
    parser.addOption(
        {QStringLiteral("world"),
         QCoreApplication::translate("RenderCommand", "The world file or builtin:NAME (required)."),
         QStringLiteral("world")});
    parser.addOption(
        {QStringLiteral("pose"),
         QCoreApplication::translate("RenderCommand",
                                     "The camera pose X,Z,HEADING in metres and degrees "
                                     "(heading 0 looks along +z, 90 along +x; required)."),
         QStringLiteral("x,z,heading")});
    parser.addOption({QStringLiteral("time"),
                      QCoreApplication::translate(
                          "RenderCommand",
                          "Simulated time in seconds: moves people, opens doors, sets the "
                          "exposure gain and the noise (default 0)."),
                      QStringLiteral("seconds")});
    parser.addOption({QStringLiteral("width"),
                      QCoreApplication::translate(
                          "RenderCommand",
                          "Image width in pixels (default: the world camera's; give --height "
                          "too)."),
                      QStringLiteral("pixels")});
    parser.addOption(
        {QStringLiteral("height"),
         QCoreApplication::translate("RenderCommand", "Image height in pixels (with --width)."),
         QStringLiteral("pixels")});
    parser.addOption(
        {QStringLiteral("no-noise"),
         QCoreApplication::translate("RenderCommand", "Render without sensor noise.")});
    parser.addOption({QStringLiteral("color"),
                      QCoreApplication::translate("RenderCommand",
                                                  "Write a colour image (default: the world "
                                                  "camera's setting).")});
    parser.addOption({QStringLiteral("out"),
                      QCoreApplication::translate(
                          "RenderCommand", "The image file to write (.png, .jpg, .pgm; required)."),
                      QStringLiteral("file")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    if (!noPositionalArguments(parser, console)) return kExitUsage;
    const auto worldName = requiredOption(parser, QStringLiteral("world"), console);
    if (!worldName) return kExitUsage;
    const auto poseText = requiredOption(parser, QStringLiteral("pose"), console);
    if (!poseText) return kExitUsage;
    const std::optional<Pose2D> pose = parsePose(*poseText);
    if (!pose) {
      return console.fail(
          kExitUsage, tr("--pose: expected X,Z,HEADING (three numbers), got '%1'").arg(*poseText));
    }
    const auto t_s = numberOption(parser, QStringLiteral("time"), 0.0, 0.0, 1e7, console);
    if (!t_s) return kExitUsage;
    const auto width = integerOption(parser, QStringLiteral("width"), 0, 16, 8192, console);
    if (!width) return kExitUsage;
    const auto height = integerOption(parser, QStringLiteral("height"), 0, 16, 8192, console);
    if (!height) return kExitUsage;
    if (parser.isSet(QStringLiteral("width")) != parser.isSet(QStringLiteral("height"))) {
      return console.fail(kExitUsage, tr("--width and --height go together"));
    }
    const auto out = requiredOption(parser, QStringLiteral("out"), console);
    if (!out) return kExitUsage;
    const std::string extension = QFileInfo(*out).suffix().toLower().toStdString();
    if (extension.empty() || !cv::haveImageWriter("x." + extension)) {
      return console.fail(kExitUsage,
                          tr("--out: cannot write images of type '%1' (use .png, .jpg or .pgm)")
                              .arg(QFileInfo(*out).suffix()));
    }
    if (const QString problem = outputFolderProblem(*out); !problem.isEmpty()) {
      return console.fail(kExitUsage, tr("--out: %1").arg(problem));
    }

    sim::WorldError error;
    std::optional<sim::World> world = sim::loadWorld(*worldName, &error);
    if (!world) return console.fail(kExitUsage, tr("--world: %1").arg(error.message()));

    sim::RenderOptions options;
    options.width = int(*width);
    options.height = int(*height);
    options.noise = !parser.isSet(QStringLiteral("no-noise"));
    if (parser.isSet(QStringLiteral("color"))) options.color = true;
    // OpenCV's PGM and PBM writers take grey images only (a colour one aborts in cv::imencode).
    if (options.color.value_or(world->camera.color) && (extension == "pgm" || extension == "pbm")) {
      return console.fail(kExitUsage, tr("--out: a .%1 file holds grey images; the frame is in "
                                         "colour (--color or the world's camera): use .png or .jpg")
                                          .arg(QString::fromStdString(extension)));
    }
    sim::Renderer renderer(std::move(*world), options);
    if (!renderer.textureErrors().isEmpty()) {
      return console.fail(kExitUsage, tr("--world: %1").arg(renderer.textureErrors().first()));
    }
    const cv::Mat image = renderer.render(*pose, *t_s);

    std::vector<uchar> bytes;
    if (!cv::imencode("." + extension, image, bytes)) {
      return console.fail(
          kExitTaskFailed,
          tr("cannot encode the image as %1").arg(QString::fromStdString(extension)));
    }
    QString writeError;
    bool diskFull = false;
    if (!writeFileAtomically(
            *out, QByteArray(reinterpret_cast<const char*>(bytes.data()), qsizetype(bytes.size())),
            &writeError, &diskFull)) {
      // A full disk is the run failing; a path that cannot be written is the user's input.
      return console.fail(diskFull ? kExitTaskFailed : kExitUsage, writeError);
    }
    const CameraModel& m = renderer.model();
    console.out() << tr("%1: %2x%3 at (%4 m, %5 m, %6°), t = %7 s")
                         .arg(*out)
                         .arg(m.width)
                         .arg(m.height)
                         .arg(pose->x_m)
                         .arg(pose->z_m)
                         .arg(pose->heading_deg)
                         .arg(*t_s)
                  << Qt::endl;
    return kExitSuccess;
  }
};

RETRACE_REGISTER_COMMAND(RenderCommand)

}  // namespace retrace::app
