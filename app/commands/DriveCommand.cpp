// `retrace drive`: a smoke test of a robot link. Drives at a constant v and w for a while, prints
// the odometry and any fault, and always ends with the robot stopped (Ctrl+C, SIGTERM, SIGHUP and
// SIGQUIT included).
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include "app/Arguments.h"
#include "app/Command.h"
#include "app/TerminationSignals.h"
#include "hardware/Robot.h"
#include "hardware/RobotFactory.h"
#include "hardware/serial/SerialRobot.h"

namespace retrace::app {

namespace {
/// Runs the event loop for ms milliseconds, or until a termination signal when `stopOn` is set.
void spin(int ms, const TerminationSignals* stopOn) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms && !(stopOn && stopOn->received())) {
    QEventLoop loop;
    QTimer::singleShot(10, &loop, &QEventLoop::quit);
    loop.exec();
  }
}

QString faultName(hw::RobotFault f) {
  switch (f) {
    case hw::RobotFault::None:
      return QCoreApplication::translate("DriveCommand", "none");
    case hw::RobotFault::Collision:
      return QCoreApplication::translate("DriveCommand", "collision");
    case hw::RobotFault::WheelDrop:
      return QCoreApplication::translate("DriveCommand", "wheel drop");
    case hw::RobotFault::Stall:
      return QCoreApplication::translate("DriveCommand", "stall");
    case hw::RobotFault::LinkLost:
      return QCoreApplication::translate("DriveCommand", "link lost");
    case hw::RobotFault::ModeLost:
      return QCoreApplication::translate("DriveCommand", "mode lost");
  }
  return {};
}
}  // namespace

class DriveCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(DriveCommand)

 public:
  QString name() const override { return QStringLiteral("drive"); }
  QString summary() const override {
    return tr(
        "Drive a robot at a constant speed for a few seconds and print its odometry (a "
        "smoke test of the link).");
  }
  void addOptions(QCommandLineParser& parser) const override {
    parser.addOption({QStringLiteral("robot"),
                      tr("The robot URI, e.g. create2:/dev/ttyUSB0, kobuki:/dev/ttyUSB0 or "
                         "arduino:/dev/ttyACM0?ticks_per_m=1000&base_m=0.3."),
                      QStringLiteral("uri")});
    parser.addOption(
        {QStringLiteral("v-mps"), tr("Forward speed, m/s (default 0.1)."), QStringLiteral("v")});
    parser.addOption({QStringLiteral("w-dps"),
                      tr("Turn rate, degrees/s, > 0 turns right (default 0)."),
                      QStringLiteral("w")});
    parser.addOption(
        {QStringLiteral("seconds"), tr("How long to drive, s (default 2)."), QStringLiteral("s")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    const auto uri = requiredOption(parser, QStringLiteral("robot"), console);
    if (!uri) return kExitUsage;
    const auto v = numberOption(parser, QStringLiteral("v-mps"), 0.1, -2.0, 2.0, console);
    if (!v) return kExitUsage;
    const auto w = numberOption(parser, QStringLiteral("w-dps"), 0.0, -720.0, 720.0, console);
    if (!w) return kExitUsage;
    const auto seconds = numberOption(parser, QStringLiteral("seconds"), 2.0, 0.0, 600.0, console);
    if (!seconds) return kExitUsage;

    // From here on a termination signal (Ctrl+C, SIGTERM, SIGHUP, SIGQUIT) ends the drive with the
    // robot stopped, instead of killing the program while the robot drives.
    TerminationSignals termination;
    QString error;
    std::unique_ptr<hw::Robot> robot = hw::makeRobot(*uri, {}, &error);
    if (!robot) return console.fail(kExitUsage, error);
    if (!robot->open(&error)) return console.fail(kExitTaskFailed, error);

    bool faulted = false;
    QObject::connect(robot.get(), &hw::Robot::faultRaised, robot.get(),
                     [&](hw::RobotFault f, const QString& message) {
                       faulted = true;
                       console.out() << tr("fault: %1: %2").arg(faultName(f), message) << Qt::endl;
                     });
    if (auto* serial = qobject_cast<hw::serial::SerialRobot*>(robot.get())) {
      QObject::connect(serial, &hw::serial::SerialRobot::limitApplied, serial,
                       [&](const QString& message) {
                         console.out() << tr("limit: %1").arg(message) << Qt::endl;
                       });
    }
    // Wait for the robot to answer.
    QElapsedTimer waited;
    waited.start();
    while (!robot->status().connected && waited.elapsed() < 3000 && !termination.received())
      spin(20, &termination);
    const bool answered = robot->status().connected;
    if (!answered) {
      console.out() << tr("the robot on %1 does not answer").arg(*uri) << Qt::endl;
    }
    QElapsedTimer driving;
    driving.start();
    qint64 lastPrint = -1000;
    while (answered && !faulted && !termination.received() &&
           driving.elapsed() < qint64(*seconds * 1000)) {
      robot->command(*v, *w);
      spin(50, &termination);
      if (driving.elapsed() - lastPrint >= 500) {
        lastPrint = driving.elapsed();
        printOdometry(console, robot->odometry());
      }
    }
    if (termination.received()) {
      console.out()
          << tr("interrupted by %1: stopping").arg(TerminationSignals::name(termination.received()))
          << Qt::endl;
    }
    // Always end stopped: stop through the normal path, let it go out, then stop at once. Further
    // signals meanwhile are absorbed: the stop is not cut short.
    robot->stop();
    spin(300, nullptr);
    robot->emergencyStop();
    spin(50, nullptr);
    printOdometry(console, robot->odometry());
    robot->close();
    // A serial driver knows whether its last word to the robot was a stop that went out.
    if (auto* serial = qobject_cast<hw::serial::SerialRobot*>(robot.get());
        serial && !serial->counters().stopWasLast) {
      console.out() << tr("the stop could not be sent: the link to %1 is down; the robot may "
                          "still be moving")
                           .arg(*uri)
                    << Qt::endl;
      return kExitTaskFailed;
    }
    console.out() << tr("stopped") << Qt::endl;
    if (!answered || termination.received()) return kExitTaskFailed;
    return faulted ? kExitTaskFailed : kExitSuccess;
  }

 private:
  void printOdometry(Console& console, const hw::OdometrySample& o) {
    console.out() << tr("t=%1 s x=%2 m z=%3 m heading=%4 deg v=%5 m/s w=%6 deg/s")
                         .arg(o.t_s, 0, 'f', 2)
                         .arg(o.pose.x_m, 0, 'f', 3)
                         .arg(o.pose.z_m, 0, 'f', 3)
                         .arg(o.pose.heading_deg, 0, 'f', 1)
                         .arg(o.v_mps, 0, 'f', 3)
                         .arg(o.w_dps, 0, 'f', 1)
                  << Qt::endl;
  }
};

RETRACE_REGISTER_COMMAND(DriveCommand)

}  // namespace retrace::app
