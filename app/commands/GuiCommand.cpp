#include <QApplication>
#include <QSessionManager>
#include <QTimer>

#include "app/Arguments.h"
#include "app/Command.h"
#include "app/TerminationSignals.h"
#include "core/run/ReplayMethods.h"
#include "ui/EventLoopStallMeter.h"
#include "ui/MainWindow.h"
#include "ui/SafetySupervisor.h"
#include "ui/ScreenshotTour.h"
#include "ui/widgets/ReplayModeWidget.h"

namespace retrace::app {
namespace {

// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(GuiCommand)
};

class GuiCommand final : public Command {
 public:
  QString name() const override { return QStringLiteral("gui"); }
  QString summary() const override {
    return Tr::tr("Open the operator's application (the default without a subcommand).");
  }
  bool needsGui() const override { return true; }
  void addOptions(QCommandLineParser& parser) const override {
    parser.addOption(
        {"world", Tr::tr("Simulated world: builtin:NAME or a world file."), Tr::tr("world")});
    parser.addOption({"route", Tr::tr("Route folder to open (NAME.retrace)."), Tr::tr("folder")});
    parser.addOption({"robot", Tr::tr("Robot URI (default sim:)."), Tr::tr("uri")});
    parser.addOption({"camera", Tr::tr("Camera URI (default sim:)."), Tr::tr("uri")});
    parser.addOption({"screenshot",
                      Tr::tr("Save each mode as PNG into this folder (teach, route, replay, map), "
                             "then exit."),
                      Tr::tr("folder")});
    parser.addOption({"replay-and-quit",
                      Tr::tr("Start the replay at once, print its summary and the GUI's worst "
                             "event-loop stall when it ends, then exit (1 if it failed).")});
    parser.addOption(
        {"stop-after",
         Tr::tr("With --replay-and-quit: press Stop after this many wall-clock seconds "
                "(0: never)."),
         Tr::tr("seconds")});
    parser.addOption(
        {"rate", Tr::tr("Simulated seconds per wall second (default 1; 0: as fast as possible)."),
         Tr::tr("rate")});
    parser.addOption({"method",
                      Tr::tr("With --replay-and-quit: the replay method (mvh, mvh-disp, evh or "
                             "qvn; default: the Replay mode's choice)."),
                      Tr::tr("method")});
    parser.addOption({"out",
                      Tr::tr("With --replay-and-quit: the folder for report.json and "
                             "telemetry.csv (default: a new folder beside the route)."),
                      Tr::tr("dir")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    if (!noPositionalArguments(parser, console)) return kExitUsage;
    const auto rate = numberOption(parser, "rate", 1.0, 0.0, 100.0, console);
    const auto stopAfter = numberOption(parser, "stop-after", 0.0, 0.0, 86400.0, console);
    if (!rate || !stopAfter) return kExitUsage;
    ui::MainWindowOptions options;
    options.world = parser.value("world");
    options.route = parser.value("route");
    options.robotUri = parser.value("robot");
    options.cameraUri = parser.value("camera");
    const bool scripted = parser.isSet("screenshot") || parser.isSet("replay-and-quit");
    for (const char* option : {"method", "out", "stop-after"}) {
      if (parser.isSet(QLatin1String(option)) && !parser.isSet("replay-and-quit")) {
        return console.fail(kExitUsage,
                            Tr::tr("--%1 goes with --replay-and-quit").arg(QLatin1String(option)));
      }
    }
    const QString method = parser.value("method");
    if (parser.isSet("method") && !run::replayMethodNames().contains(method)) {
      return console.fail(kExitUsage, Tr::tr("--method: expected one of %1, got '%2'")
                                          .arg(run::replayMethodNames().join(", "), method));
    }
    options.offerRecovery = !scripted;

    // A termination signal must not kill the window while a robot drives: it stops the robot
    // first, then quits. So does the end of the desktop session.
    TerminationSignals termination;
    ui::MainWindow window(options);
    if (*rate != 1.0) window.setSimulationRate(*rate);
    window.show();
    int exitCode = kExitSuccess;
    bool terminated = false;
    QObject::connect(&termination, &TerminationSignals::requested, &window,
                     [&console, &window, &terminated](int signalNumber) {
                       if (terminated) return;  // already stopping
                       terminated = true;
                       console.err() << Tr::tr("retrace gui: %1: stopping the robot and quitting")
                                            .arg(TerminationSignals::name(signalNumber))
                                     << Qt::endl;
                       window.releaseRobot(TerminationSignals::name(signalNumber));
                       QCoreApplication::exit(kExitTaskFailed);
                     });
    // Logging out: the robot stops at once (the session may still be cancelled; the operator
    // then releases the stop), and lets go of it when the application quits.
    QObject::connect(qApp, &QGuiApplication::commitDataRequest, &window,
                     [&window](QSessionManager&) {
                       window.safety()->engage(QStringLiteral("the end of the desktop session"));
                     });
    QObject::connect(qApp, &QCoreApplication::aboutToQuit, &window, [&window] {
      window.releaseRobot(QStringLiteral("the application quitting"));
    });

    if (parser.isSet("screenshot")) {
      auto* tour = new ui::ScreenshotTour(&window, parser.value("screenshot"), &window);
      QObject::connect(tour, &ui::ScreenshotTour::done, &window,
                       [&console, &exitCode](bool ok, const QString& message) {
                         if (ok) {
                           console.out() << message << Qt::endl;
                         } else {
                           console.err() << "retrace gui: " << message << Qt::endl;
                           exitCode = kExitTaskFailed;
                         }
                         QCoreApplication::exit(exitCode);
                       });
      QTimer::singleShot(0, tour, &ui::ScreenshotTour::start);
    } else if (parser.isSet("replay-and-quit")) {
      ui::ReplayModeWidget* mode = window.replayMode();
      if (!method.isEmpty()) mode->setMethod(method);
      if (parser.isSet("out")) mode->setOutputFolder(parser.value("out"));
      const double stopAfter_s = *stopAfter;
      const auto begin = [&window, mode, stopAfter_s] {
        window.setMode(ui::MainWindow::Mode::Replay);
        mode->startReplay();
        if (stopAfter_s > 0) {
          QTimer::singleShot(int(stopAfter_s * 1000), &window, [mode] { mode->stopReplay(); });
        }
      };
      if (window.hasRoute()) {
        QTimer::singleShot(0, &window, begin);
      } else {
        QObject::connect(&window, &ui::MainWindow::routeOpened, &window, begin);
      }
      QObject::connect(
          mode, &ui::ReplayModeWidget::replayFinished, &window,
          [&console, &window, &exitCode](const homing::ReplayReport& report,
                                         const QString& folder) {
            console.out() << (report.success ? Tr::tr("success")
                                             : Tr::tr("failed: %1").arg(report.failure))
                          << '\n'
                          << Tr::tr("duration %1 s, distance %2 m")
                                 .arg(report.duration_s, 0, 'f', 1)
                                 .arg(report.distance_m, 0, 'f', 2)
                          << '\n'
                          << Tr::tr("worst GUI event-loop stall: %1 ms (%2 over 50 ms in %3 ticks)")
                                 .arg(window.stallMeter()->worstStall_ms(), 0, 'f', 1)
                                 .arg(window.stallMeter()->longStalls())
                                 .arg(window.stallMeter()->ticks())
                          << '\n'
                          << Tr::tr("wrote %1").arg(folder) << Qt::endl;
            exitCode = report.success ? kExitSuccess : kExitTaskFailed;
            QCoreApplication::exit(exitCode);
          });
    }
    const int code = QApplication::exec();
    if (terminated) return kExitTaskFailed;
    return scripted ? exitCode : code;
  }
};

}  // namespace
}  // namespace retrace::app

using retrace::app::GuiCommand;
RETRACE_REGISTER_COMMAND(GuiCommand)
