// `retrace emulate create2|kobuki|arduino`: runs a robot's firmware emulator on a pseudo-terminal
// so that the serial path can be tried by hand with `--robot create2:/dev/pts/N`.
#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>
#include <csignal>

#include "app/Command.h"
#include "hardware/serial/emulators/FirmwareEmulator.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::app {

namespace {
volatile std::sig_atomic_t gEmulateInterrupted = 0;
extern "C" void onEmulateInterrupt(int) { gEmulateInterrupted = 1; }
}  // namespace

class EmulateCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(EmulateCommand)

 public:
  QString name() const override { return QStringLiteral("emulate"); }
  QString summary() const override {
    return tr("Run a robot's firmware emulator on a pseudo-terminal and print its path.");
  }
  void addOptions(QCommandLineParser& parser) const override {
    parser.addPositionalArgument(QStringLiteral("protocol"), tr("create2, kobuki or arduino."),
                                 QStringLiteral("create2|kobuki|arduino"));
    parser.addOption({QStringLiteral("world"),
                      tr("Start at this world's route start (FILE or builtin:NAME)."),
                      QStringLiteral("world")});
    parser.addOption({QStringLiteral("link"),
                      tr("Also make this symlink to the pty, a path that stays the same."),
                      QStringLiteral("path")});
    parser.addOption({QStringLiteral("fault"),
                      tr("Start with faults switched on: a comma-separated list of silence, "
                         "garbage, bad-checksum, bump, wheel-drop."),
                      QStringLiteral("list")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    const QStringList args = parser.positionalArguments();
    if (args.size() != 1)
      return console.fail(kExitUsage, tr("give one protocol: create2, kobuki or arduino"));
    Pose2D start;
    if (parser.isSet(QStringLiteral("world"))) {
      sim::WorldError worldError;
      const auto world = sim::loadWorld(parser.value(QStringLiteral("world")), &worldError);
      if (!world) return console.fail(kExitUsage, worldError.message());
      if (world->route) start = world->route->start;
    }
    auto emulator = hw::serial::makeFirmwareEmulator(args.first(), start);
    if (!emulator) {
      return console.fail(
          kExitUsage,
          tr("unknown protocol '%1' (known: create2, kobuki, arduino)").arg(args.first()));
    }
    if (parser.isSet(QStringLiteral("fault"))) {
      for (const QString& f : parser.value(QStringLiteral("fault")).split(QLatin1Char(','))) {
        const QString name = f.trimmed();
        using hw::serial::EmulatorFault;
        if (name == QLatin1String("silence"))
          emulator->setFault(EmulatorFault::Silence, true);
        else if (name == QLatin1String("garbage"))
          emulator->setFault(EmulatorFault::Garbage, true);
        else if (name == QLatin1String("bad-checksum"))
          emulator->setFault(EmulatorFault::BadChecksum, true);
        else if (name == QLatin1String("bump"))
          emulator->setFault(EmulatorFault::Bump, true);
        else if (name == QLatin1String("wheel-drop"))
          emulator->setFault(EmulatorFault::WheelDrop, true);
        else
          return console.fail(kExitUsage,
                              tr("--fault: unknown fault '%1' (known: silence, garbage, "
                                 "bad-checksum, bump, wheel-drop)")
                                  .arg(name));
      }
    }
    if (parser.isSet(QStringLiteral("link"))) emulator->setLinkPath(parser.value("link"));
    QString error;
    if (!emulator->start(&error)) return console.fail(kExitTaskFailed, error);
    const QString path =
        emulator->linkPath().isEmpty() ? emulator->slavePath() : emulator->linkPath();
    console.out() << emulator->slavePath() << Qt::endl;
    console.out() << tr("try: retrace drive --robot %1:%2").arg(args.first(), path) << Qt::endl;

    gEmulateInterrupted = 0;
    auto previous = std::signal(SIGINT, onEmulateInterrupt);
    auto previousTerm = std::signal(SIGTERM, onEmulateInterrupt);
    Pose2D printed = emulator->truth();
    QEventLoop loop;
    QTimer poll;
    int ticks = 0;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
      if (gEmulateInterrupted) loop.quit();
      if (++ticks % 20 != 0) return;
      const Pose2D p = emulator->truth();
      if (p == printed) return;
      printed = p;
      console.out() << tr("truth: x=%1 m z=%2 m heading=%3 deg")
                           .arg(p.x_m, 0, 'f', 3)
                           .arg(p.z_m, 0, 'f', 3)
                           .arg(p.heading_deg, 0, 'f', 1)
                    << Qt::endl;
    });
    poll.start(50);
    loop.exec();
    std::signal(SIGINT, previous);
    std::signal(SIGTERM, previousTerm);
    emulator->unplug();
    return kExitSuccess;
  }
};

RETRACE_REGISTER_COMMAND(EmulateCommand)

}  // namespace retrace::app
