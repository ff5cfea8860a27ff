// The command line as a user meets it: help, version, refusals and exit codes.
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include "tests/support/RetraceProcess.h"

using retrace::test::runRetrace;

class TestCli : public QObject {
  Q_OBJECT

 private slots:
  void helpListsSubcommandsAndExitCodes() {
    const auto r = runRetrace({"--help"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("Usage: "));
    QVERIFY(r.out.contains("Subcommands:"));
    QVERIFY(r.out.contains("  help "));
    QVERIFY(r.out.contains("Exit codes:"));
    QVERIFY(r.out.contains("--lang <language>"));
    QVERIFY(r.err.isEmpty());
  }

  void versionPrintsNameAndVersion() {
    const auto r = runRetrace({"--version"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(QRegularExpression("^retrace \\d+\\.\\d+\\.\\d+\\n$").match(r.out).hasMatch(),
             r.out.constData());
  }

  void refusesWithOneLineAndExitTwo_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("unknown subcommand") << QStringList{"bogus"} << "'bogus'";
    QTest::newRow("unknown option") << QStringList{"--bogus"} << "bogus";
    QTest::newRow("help of unknown subcommand") << QStringList{"help", "bogus"} << "'bogus'";
    QTest::newRow("option missing its value") << QStringList{"--lang"} << "lang";
  }

  void refusesWithOneLineAndExitTwo() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, mentions);
    const auto r = runRetrace(arguments);
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY(r.err.endsWith('\n'));
    QVERIFY2(r.err.startsWith("retrace"), r.err.constData());
    QVERIFY2(r.err.contains(mentions.toUtf8()), r.err.constData());
  }

  void helpSubcommandShowsTheTopLevelHelp() {
    const auto r = runRetrace({"help"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("Subcommands:"));
  }

  void germanHelpIsTranslated() {
    const auto r = runRetrace({"--lang", "de", "--help"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("Unterbefehle:"), r.out.constData());
    QVERIFY2(r.out.contains("Exit-Codes:"), r.out.constData());
  }

  void traditionalChineseHelpIsTranslated() {
    const auto r = runRetrace({"--lang=zh_TW", "--help"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains(QStringLiteral("子命令：").toUtf8()), r.out.constData());
  }

  void subcommandUsageNamesTheSubcommandInEveryLanguage_data() {
    QTest::addColumn<QString>("language");
    QTest::newRow("en") << "en";
    QTest::newRow("de") << "de";
    QTest::newRow("zh_TW") << "zh_TW";
  }

  void subcommandUsageNamesTheSubcommandInEveryLanguage() {
    QFETCH(QString, language);
    const auto r = runRetrace({"--lang", language, "help", "replay"});
    QCOMPARE(r.exitCode, 0);
    const QByteArray usage = r.out.left(r.out.indexOf('\n'));
    QVERIFY2(usage.contains("retrace replay ["), usage.constData());
  }

  void quietAndVerboseAreAccepted() {
    QCOMPARE(runRetrace({"--quiet", "--version"}).exitCode, 0);
    QCOMPARE(runRetrace({"--verbose", "--version"}).exitCode, 0);
  }

  /// `emulate --link PATH` removed whatever was at PATH before making its symlink there (issue 14's
  /// audit of paths that replace a user's files). Something that is not a symlink is refused.
  void emulateDoesNotReplaceAFileWithItsLink() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("thesis.txt"));
    {
      QFile file(path);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write("precious\n");
    }
    const auto r = runRetrace({"emulate", "create2", "--link", path}, 30000);
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.contains(path.toUtf8()), r.err.constData());
    QVERIFY(!QFileInfo(path).isSymLink());
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(file.readAll(), QByteArray("precious\n"));
  }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
