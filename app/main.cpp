#include <QApplication>
#include <QCoreApplication>
#include <QSettings>
#include <memory>

#include "app/CommandLine.h"
#include "ui/Language.h"

// mallopt() is glibc's; __GLIBC__ comes from <features.h>, which the headers above include.
#ifdef __GLIBC__
#include <malloc.h>
#endif

int main(int argc, char** argv) {
  // OpenCV's SIFT allocates its image pyramids (tens of MB at 640x480) afresh for every frame.
  // With glibc's defaults they are mmap'ed and handed back each time, and the next frame faults
  // every page in again: a third of a homing step's time (docs/benchmarks.md). Keep them.
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
#endif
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
  QString language = scan.language;
  if (language.isEmpty() && scan.needsGui) {
    // The language chosen in the application's View > Language menu.
    language = QSettings().value(QStringLiteral("language")).toString();
  }
  retrace::ui::installTranslations(*app, language);
  return retrace::app::runCommandLine(arguments);
}
