// `retrace ports`: lists the serial ports the system knows.
#include <QCoreApplication>

#include "app/Command.h"
#include "hardware/serial/SerialPorts.h"

namespace retrace::app {

class PortsCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(PortsCommand)

 public:
  QString name() const override { return QStringLiteral("ports"); }
  QString summary() const override {
    return tr("List the serial ports a robot can be plugged into.");
  }
  void addOptions(QCommandLineParser& parser) const override { (void)parser; }

  int run(const QCommandLineParser& parser, Console& console) override {
    if (!parser.positionalArguments().isEmpty())
      return console.fail(kExitUsage, tr("ports takes no argument"));
    const auto ports = hw::serial::availableSerialPorts();
    if (ports.isEmpty()) {
      console.out() << tr("no serial ports found (pseudo-terminals from `retrace emulate` are not "
                          "listed; use their /dev/pts/N path)")
                    << Qt::endl;
      return kExitSuccess;
    }
    for (const auto& p : ports) {
      QString ids;
      if (p.vendorId >= 0 && p.productId >= 0) {
        ids = QStringLiteral("%1:%2")
                  .arg(p.vendorId, 4, 16, QLatin1Char('0'))
                  .arg(p.productId, 4, 16, QLatin1Char('0'));
      }
      console.out() << p.systemLocation << '\t' << (ids.isEmpty() ? QStringLiteral("-") : ids)
                    << '\t' << (p.description.isEmpty() ? QStringLiteral("-") : p.description)
                    << '\t' << (p.manufacturer.isEmpty() ? QStringLiteral("-") : p.manufacturer)
                    << Qt::endl;
    }
    return kExitSuccess;
  }
};

RETRACE_REGISTER_COMMAND(PortsCommand)

}  // namespace retrace::app
