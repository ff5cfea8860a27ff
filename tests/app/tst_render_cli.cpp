// `retrace render` and `retrace bench render` from the command line.
#include <QDir>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/RetraceProcess.h"

using retrace::test::runRetrace;

class RenderCliTest : public QObject {
  Q_OBJECT

 private slots:
  void rendersAFrameOfABuiltinWorld() {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("frame.png"));
    const auto r = runRetrace(
        {QStringLiteral("render"), QStringLiteral("--world"), QStringLiteral("builtin:hallway-l28"),
         QStringLiteral("--pose"), QStringLiteral("1.2,2,0"), QStringLiteral("--width"),
         QStringLiteral("640"), QStringLiteral("--height"), QStringLiteral("480"),
         QStringLiteral("--no-noise"), QStringLiteral("--out"), out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const cv::Mat image = cv::imread(QFile::encodeName(out).toStdString(), cv::IMREAD_UNCHANGED);
    QCOMPARE(image.cols, 640);
    QCOMPARE(image.rows, 480);
    QCOMPARE(image.channels(), 1);
    double lo = 0, hi = 0;
    cv::minMaxLoc(image, &lo, &hi);
    QVERIFY(hi - lo > 100);  // a scene, not a flat image
  }

  void badInputExitsWithUsage_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("named");
    const QString w = QStringLiteral("builtin:hallway-l28");
    QTest::newRow("pose with two numbers")
        << QStringList{"--world", w, "--pose", "1,2", "--out", "a.png"} << "--pose";
    QTest::newRow("pose not a number")
        << QStringList{"--world", w, "--pose", "1,x,0", "--out", "a.png"} << "--pose";
    QTest::newRow("no pose") << QStringList{"--world", w, "--out", "a.png"} << "--pose";
    QTest::newRow("no world") << QStringList{"--pose", "1,2,0", "--out", "a.png"} << "--world";
    QTest::newRow("missing world file")
        << QStringList{"--world", "/nonexistent/w.json", "--pose", "1,2,0", "--out", "a.png"}
        << "--world";
    QTest::newRow("unknown builtin")
        << QStringList{"--world", "builtin:nowhere", "--pose", "1,2,0", "--out", "a.png"}
        << "--world";
    QTest::newRow("width without height")
        << QStringList{"--world", w, "--pose", "1,2,0", "--width", "640", "--out", "a.png"}
        << "--width";
    QTest::newRow("bad time") << QStringList{"--world", w,      "--pose", "1,2,0",
                                             "--time",  "soon", "--out",  "a.png"}
                              << "--time";
    QTest::newRow("no out") << QStringList{"--world", w, "--pose", "1,2,0"} << "--out";
    QTest::newRow("bad image type")
        << QStringList{"--world", w, "--pose", "1,2,0", "--out", "a.xyz"} << "--out";
  }

  void badInputExitsWithUsage() {
    QFETCH(QStringList, args);
    QFETCH(QString, named);
    QTemporaryDir dir;
    for (QString& a : args) {
      if (a == QLatin1String("a.png") || a == QLatin1String("a.xyz")) a = dir.filePath(a);
    }
    const auto r = runRetrace(QStringList{QStringLiteral("render")} + args);
    QCOMPARE(r.exitCode, 2);
    const QString err = QString::fromUtf8(r.err).trimmed();
    QVERIFY2(!err.contains(QLatin1Char('\n')), qPrintable(err));  // one line
    QVERIFY2(err.startsWith(QLatin1String("retrace render: ")), qPrintable(err));
    QVERIFY2(err.contains(named), qPrintable(err));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("a.png"))));
  }

  void benchPrintsATable() {
    const auto r = runRetrace({QStringLiteral("bench"), QStringLiteral("render"),
                               QStringLiteral("--world"), QStringLiteral("builtin:office-u"),
                               QStringLiteral("--frames"), QStringLiteral("5")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QString out = QString::fromUtf8(r.out);
    QVERIFY2(out.contains(QLatin1String("median_ms")), qPrintable(out));
    QVERIFY2(out.contains(QLatin1String("320x240")) && out.contains(QLatin1String("640x480")),
             qPrintable(out));
    const auto bad = runRetrace({QStringLiteral("bench"), QStringLiteral("nothing")});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY(QString::fromUtf8(bad.err).contains(QLatin1String("render")));
    const auto frames = runRetrace({QStringLiteral("bench"), QStringLiteral("render"),
                                    QStringLiteral("--frames"), QStringLiteral("0")});
    QCOMPARE(frames.exitCode, 2);
    QVERIFY(QString::fromUtf8(frames.err).contains(QLatin1String("--frames")));
  }
};

QTEST_GUILESS_MAIN(RenderCliTest)
#include "tst_render_cli.moc"
