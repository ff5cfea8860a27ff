// telemetry.csv on a full disk: the writer says "disk full" (not Qt's "Unknown error") and leaves
// no truncated file behind (issue 14, item 13). The full disk is /dev/full behind a symbolic link
// named telemetry.csv: every write to it fails with ENOSPC, and removing the partial file removes
// the link, never the device.
#include <sys/stat.h>

#include <cerrno>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include "core/WriteFailure.h"
#include "core/homing/TelemetryCsv.h"

using namespace retrace;

namespace {
bool isCharacterDevice(const char* path) {
  struct stat st {};
  return ::lstat(path, &st) == 0 && S_ISCHR(st.st_mode);
}
}  // namespace

class TelemetryDiskFullTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY2(isCharacterDevice("/dev/full"), "the test needs /dev/full"); }

  void aFullDiskSaysSoAndLeavesNoPartialFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("telemetry.csv"));
    QVERIFY(QFile::link(QStringLiteral("/dev/full"), path));
    homing::TelemetryCsvWriter writer;
    QString error;
    QVERIFY2(writer.open(path, &error), qPrintable(error));
    homing::TelemetryRow row;
    for (int i = 0; i < 500; ++i) {
      row.record.t_s = 0.1 * i;
      writer.write(row);
    }
    QVERIFY(!writer.close(&error));
    QCOMPARE(error, path + QStringLiteral(": cannot be written: disk full; the partial file was "
                                          "removed"));
    QVERIFY(!QFileInfo(path).exists() && !QFileInfo(path).isSymLink());
    QVERIFY(isCharacterDevice("/dev/full"));
  }

  void aGoodDiskKeepsEveryRow() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("telemetry.csv"));
    homing::TelemetryCsvWriter writer;
    QString error;
    QVERIFY2(writer.open(path, &error), qPrintable(error));
    homing::TelemetryRow row;
    for (int i = 0; i < 25; ++i) {
      row.record.t_s = 0.1 * i;
      writer.write(row);
    }
    QVERIFY2(writer.close(&error), qPrintable(error));
    const auto rows = homing::readTelemetryCsv(path, &error);
    QVERIFY2(rows, qPrintable(error));
    QCOMPARE(rows->size(), size_t(25));
  }

  /// The reason every writer gives (AtomicFile's "PATH: cannot be written: REASON" too).
  void theReasonOfAFailedWriteIsDiskFull() {
    QFile full(QStringLiteral("/dev/full"));
    QVERIFY(full.open(QIODevice::WriteOnly));
    errno = 0;
    const bool written = full.write(QByteArray(100000, 'x')) == 100000 && full.flush();
    const int errorNumber = errno;
    QVERIFY(!written);
    QCOMPARE(writeFailureReason(full, errorNumber), QStringLiteral("disk full"));
    QVERIFY(isDiskFull(ENOSPC));
    QVERIFY(!isDiskFull(EACCES));
  }
};

QTEST_GUILESS_MAIN(TelemetryDiskFullTest)
#include "tst_telemetry_disk_full.moc"
