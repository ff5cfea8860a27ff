#pragma once
// Runs the retrace executable ($RETRACE_EXE) as a user does, and finds the source tree.

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace retrace::test {

/// What a run of the retrace executable printed and returned.
struct ProcessResult {
  int exitCode = -1;
  QByteArray out;
  QByteArray err;
  bool crashed = false;
};

/// Runs the retrace executable named by $RETRACE_EXE with `arguments` (in `workingDirectory`
/// when given); fails the test when the variable is missing or the process does not finish within
/// `timeoutMs`.
ProcessResult runRetrace(const QStringList& arguments, int timeoutMs = 120000,
                         const QString& workingDirectory = QString());

/// The source tree ($RETRACE_SOURCE_DIR).
QString sourceDir();

}  // namespace retrace::test
