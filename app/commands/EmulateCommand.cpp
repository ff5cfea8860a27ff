// `retrace emulate create2|kobuki|arduino`: runs a robot's firmware emulator on a pseudo-terminal
// so that the serial path can be tried by hand with `--robot create2:/dev/pts/N`.
#include <QCoreApplication>
#include <QEventLoop>
#include <QFileInfo>
#include <QTimer>
#include <algorithm>
#include <iterator>
#include <utility>

#include "app/Command.h"
#include "app/TerminationSignals.h"
#include "hardware/serial/emulators/FirmwareEmulator.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::app {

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
                         "garbage, bad-checksum, bump, wheel-drop, noise, truncated, header-only, "
                         "oversized-length, flood, encoder-jump."),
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
      using hw::serial::EmulatorFault;
      const std::pair<const char*, EmulatorFault> known[] = {
          {"silence", EmulatorFault::Silence},
          {"garbage", EmulatorFault::Garbage},
          {"bad-checksum", EmulatorFault::BadChecksum},
          {"bump", EmulatorFault::Bump},
          {"wheel-drop", EmulatorFault::WheelDrop},
          {"noise", EmulatorFault::Noise},
          {"truncated", EmulatorFault::Truncated},
          {"header-only", EmulatorFault::HeaderOnly},
          {"oversized-length", EmulatorFault::OversizedLength},
          {"flood", EmulatorFault::Flood},
          {"encoder-jump", EmulatorFault::EncoderJump},
      };
      QStringList names;
      for (const auto& [name, fault] : known) names << QString::fromLatin1(name);
      for (const QString& f : parser.value(QStringLiteral("fault")).split(QLatin1Char(','))) {
        const QString name = f.trimmed();
        const auto* found = std::find_if(std::begin(known), std::end(known), [&](const auto& k) {
          return name == QLatin1String(k.first);
        });
        if (found == std::end(known)) {
          return console.fail(kExitUsage, tr("--fault: unknown fault '%1' (known: %2)")
                                              .arg(name, names.join(QStringLiteral(", "))));
        }
        emulator->setFault(found->second, true);
      }
    }
    if (parser.isSet(QStringLiteral("link"))) {
      // The link replaces only a symlink (a previous run's): never a file or folder of the user's.
      const QString link = parser.value(QStringLiteral("link"));
      const QFileInfo existing(link);
      if (existing.exists() && !existing.isSymLink()) {
        return console.fail(
            kExitUsage, tr("--link: %1 exists and is not a symlink; it is not replaced").arg(link));
      }
      emulator->setLinkPath(link);
    }
    QString error;
    if (!emulator->start(&error)) return console.fail(kExitTaskFailed, error);
    const QString path =
        emulator->linkPath().isEmpty() ? emulator->slavePath() : emulator->linkPath();
    console.out() << emulator->slavePath() << Qt::endl;
    console.out() << tr("try: retrace drive --robot %1:%2").arg(args.first(), path) << Qt::endl;

    Pose2D printed = emulator->truth();
    QEventLoop loop;
    TerminationSignals termination;
    QObject::connect(&termination, &TerminationSignals::requested, &loop, &QEventLoop::quit);
    QTimer poll;
    int ticks = 0;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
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
    emulator->unplug();
    return kExitSuccess;
  }
};

RETRACE_REGISTER_COMMAND(EmulateCommand)

}  // namespace retrace::app
