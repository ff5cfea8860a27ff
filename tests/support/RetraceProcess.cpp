#include "tests/support/RetraceProcess.h"

#include <QProcess>
#include <QProcessEnvironment>
#include <QTest>

namespace retrace::test {

ProcessResult runRetrace(const QStringList& arguments, int timeoutMs,
                         const QString& workingDirectory) {
  ProcessResult result;
  const QString exe = qEnvironmentVariable("RETRACE_EXE");
  if (exe.isEmpty()) {
    QTest::qFail("RETRACE_EXE is not set; register the test with NEEDS_APP", __FILE__, __LINE__);
    return result;
  }
  QProcess process;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove(QStringLiteral("LANG"));
  env.remove(QStringLiteral("LANGUAGE"));
  env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C.UTF-8"));
  process.setProcessEnvironment(env);
  if (!workingDirectory.isEmpty()) process.setWorkingDirectory(workingDirectory);
  process.start(exe, arguments);
  if (!process.waitForFinished(timeoutMs)) {
    process.kill();
    process.waitForFinished();
    QTest::qFail(qPrintable(QStringLiteral("retrace %1 did not finish").arg(arguments.join(' '))),
                 __FILE__, __LINE__);
  }
  result.crashed = process.exitStatus() != QProcess::NormalExit;
  result.exitCode = process.exitCode();
  result.out = process.readAllStandardOutput();
  result.err = process.readAllStandardError();
  return result;
}

QString sourceDir() { return qEnvironmentVariable("RETRACE_SOURCE_DIR"); }

}  // namespace retrace::test
