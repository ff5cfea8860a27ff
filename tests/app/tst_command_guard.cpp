// runGuarded (app/CommandGuard): whatever a subcommand throws ends it with one line on stderr,
// "retrace NAME: failed ...", and exit 1, never std::terminate's abort; a normal return passes
// through unchanged.
#include <unistd.h>
#include <QTemporaryFile>
#include <QTest>
#include <cstdio>
#include <new>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "app/Command.h"
#include "app/CommandGuard.h"

using namespace retrace::app;

namespace {

struct Outcome {
  int code = -1;
  QByteArray err;
};

/// Runs `body` through runGuarded with stderr sent to a temporary file.
Outcome guarded(const std::function<int()>& body) {
  QTemporaryFile file;
  if (!file.open()) return {};
  std::fflush(stderr);
  const int saved = dup(STDERR_FILENO);
  dup2(file.handle(), STDERR_FILENO);
  Outcome o;
  {
    Console console(QStringLiteral("probe"));
    o.code = runGuarded(body, console);
  }
  std::fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
  file.seek(0);
  o.err = file.readAll();
  return o;
}

}  // namespace

class TestCommandGuard : public QObject {
  Q_OBJECT

 private slots:
  void aNormalReturnPassesThrough() {
    const Outcome o = guarded([] { return 2; });
    QCOMPARE(o.code, 2);
    QVERIFY(o.err.isEmpty());
  }

  void anOpenCvExceptionIsOneLineAndExitOne() {
    const Outcome o = guarded([] {
      cv::Mat small(2, 2, CV_8U);
      cv::Mat wrong = small(cv::Rect(0, 0, 5, 5));  // throws cv::Exception (roi out of range)
      return wrong.empty() ? 0 : 3;
    });
    QCOMPARE(o.code, int(kExitTaskFailed));
    QVERIFY2(o.err.startsWith("retrace probe: failed in OpenCV ("), o.err.constData());
    QCOMPARE(o.err.count('\n'), 1);
  }

  void outOfMemoryIsNamed() {
    const Outcome o = guarded([]() -> int { throw std::bad_alloc(); });
    QCOMPARE(o.code, int(kExitTaskFailed));
    QCOMPARE(o.err, QByteArray("retrace probe: failed: out of memory\n"));
  }

  void aStandardExceptionGivesItsTextCut() {
    const std::string huge(100000, 'x');
    const Outcome o = guarded([&]() -> int { throw std::runtime_error("bad thing " + huge); });
    QCOMPARE(o.code, int(kExitTaskFailed));
    QVERIFY2(o.err.startsWith("retrace probe: failed: bad thing xxx"), o.err.constData());
    QVERIFY2(o.err.size() < 200, "the exception's text is echoed in full");
  }

  void anythingElseThrownIsCaughtToo() {
    const Outcome o = guarded([]() -> int { throw 42; });
    QCOMPARE(o.code, int(kExitTaskFailed));
    QCOMPARE(o.err, QByteArray("retrace probe: failed: unknown exception\n"));
  }
};

QTEST_GUILESS_MAIN(TestCommandGuard)
#include "tst_command_guard.moc"
