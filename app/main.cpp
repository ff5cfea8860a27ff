#include <QApplication>
#include <QCoreApplication>
#include <memory>

#include "app/CommandLine.h"
#include "ui/Language.h"

int main(int argc, char** argv) {
  QStringList arguments;
  for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
  const retrace::app::PreScan scan = retrace::app::preScan(arguments);

  QCoreApplication::setOrganizationName(QStringLiteral("Retrace"));
  QCoreApplication::setApplicationName(QStringLiteral("retrace"));
  QCoreApplication::setApplicationVersion(QStringLiteral(RETRACE_VERSION));

  std::unique_ptr<QCoreApplication> app;
  if (scan.needsGui) {
    app = std::make_unique<QApplication>(argc, argv);
  } else {
    app = std::make_unique<QCoreApplication>(argc, argv);
  }
  retrace::ui::installTranslations(*app, scan.language);
  return retrace::app::runCommandLine(arguments);
}
