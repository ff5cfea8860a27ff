#pragma once

#include <QStringList>

namespace retrace::app {

/// What `retrace` needs to know before it creates its application object.
struct PreScan {
  QString subcommand;  ///< first positional argument, empty when none
  QString language;    ///< value of --lang, empty for the system locale
  bool needsGui = false;
};

/// Looks at the raw arguments (argv[0] first) without translations or an application object.
PreScan preScan(const QStringList& arguments);

/// Parses the arguments and runs the subcommand; returns the process exit code.
/// Expects the application object and the translators to exist.
int runCommandLine(const QStringList& arguments);

}  // namespace retrace::app
