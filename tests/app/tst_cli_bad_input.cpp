// Arguments and inputs that used to abort `retrace` (an uncaught cv::Exception) or slip through
// (NaN, 1.5 as a seed): each is bad input, refused in one line with exit 2 before any work; and
// whatever OpenCV still throws ends the command with exit 1, never an abort (issue 14, items 7
// and 12).
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/RetraceProcess.h"

using retrace::test::runRetrace;

namespace {

void writeGreyImage(const QString& path, int side) {
  const cv::Mat image(side, side, CV_8UC1, cv::Scalar(128));
  QVERIFY(cv::imwrite(QFile::encodeName(path).toStdString(), image));
}

/// A world whose first wall shows `texture` (a picture next to the world file).
QString worldWithImageTexture(const QDir& dir, const QString& texture) {
  const QString path = dir.filePath(QStringLiteral("world.json"));
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return {};
  file.write(R"({"format": "retrace-world", "version": 1, "name": "Image wall",
  "camera": {"width": 320, "height": 240, "hfov_deg": 62.2, "vfov_deg": 46.4,
             "height_m": 0.45, "noise_sigma": 2.0},
  "robot": {"max_speed_mps": 1.2, "max_accel_mps2": 1.0, "max_turn_dps": 90,
            "latency_s": 0.05, "odometry_noise": 0.01},
  "floor": {"texture": {"kind": "carpet", "seed": 1}},
  "ceiling": {"height_m": 2.6, "texture": {"kind": "ceiling-tiles", "seed": 2}},
  "walls": [
    {"from": [0, 0], "to": [6, 0], "texture": {"kind": "image", "path": ")" +
             texture.toUtf8() + R"("}},
    {"from": [6, 0], "to": [6, 4], "texture": {"kind": "wood", "seed": 5}},
    {"from": [6, 4], "to": [0, 4], "texture": {"kind": "wood", "seed": 5}},
    {"from": [0, 4], "to": [0, 0], "texture": {"kind": "wood", "seed": 5}}]})");
  return path;
}

}  // namespace

class CliBadInputTest : public QObject {
  Q_OBJECT

 private slots:
  void refusedBeforeAnyWork_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    const QString w = QStringLiteral("builtin:homing-arena");
    const QString img = QStringLiteral("board.png");  // written by the test in its folder
    QTest::newRow("calibrate 2x2 board")
        << QStringList{"calibrate", "--images", img, "--board", "2x2", "--out", "c.yml"}
        << "--board: expected inner corners as COLUMNSxROWS, each from 3 to 100";
    QTest::newRow("calibrate 2x9 board")
        << QStringList{"calibrate", "--images", img, "--board", "2x9", "--out", "c.yml"}
        << "got '2x9'";
    QTest::newRow("map scale nan")
        << QStringList{"world", "map", "--world", w, "--out", "m.png", "--scale-px-per-m", "nan"}
        << "--scale-px-per-m: expected a number from 5 to 400, got 'nan'";
    QTest::newRow("colour frame as pgm")
        << QStringList{"render", "--world", w, "--pose", "1,1,0", "--color", "--out", "x.pgm"}
        << "--out: a .pgm file holds grey images";
    QTest::newRow("out in a missing folder")
        << QStringList{"render", "--world", w, "--pose", "1,1,0", "--out", "/proc/foo/x.png"}
        << "--out: the folder /proc/foo does not exist";
    QTest::newRow("out in a file")
        << QStringList{"render", "--world", w, "--pose", "1,1,0", "--out", "board.png/x.png"}
        << "board.png is not a folder";
    QTest::newRow("speeds nan") << QStringList{"experiment", "table3", "--speeds",
                                               "0.1,nan",    "--out",  "e"}
                                << "--speeds: expected numbers from 0.01 to 1.2";
    QTest::newRow("speeds inf") << QStringList{"experiment", "table3", "--speeds",
                                               "inf",        "--out",  "e"}
                                << "got 'inf'";
    QTest::newRow("teach seed 1.5")
        << QStringList{"teach", "--world", w, "--seed", "1.5", "--out", "t.retrace"}
        << "--seed: expected a whole number from 0 to 4294967295, got '1.5'";
    QTest::newRow("replay seed nan")
        << QStringList{"replay", "--route", "r", "--seed", "nan", "--out", "o"} << "--seed";
    QTest::newRow("experiment trials 2.5")
        << QStringList{"experiment", "table2", "--trials", "2.5", "--out", "e"}
        << "--trials: expected a whole number";
    QTest::newRow("experiment jobs 1e3")
        << QStringList{"experiment", "table2", "--jobs", "1e3", "--out", "e"} << "--jobs";
    QTest::newRow("render width 16.5")
        << QStringList{"render", "--world",  w,    "--pose", "1,1,0", "--width",
                       "16.5",   "--height", "20", "--out",  "x.png"}
        << "--width: expected a whole number from 16 to 8192";
    QTest::newRow("bench frames nan")
        << QStringList{"bench", "render", "--frames", "nan"} << "--frames: expected a whole number";
    // The option reader's refusals (app/Arguments) say the same in every command.
    QTest::newRow("render stray argument")
        << QStringList{"render", "stray", "--world", w, "--pose", "1,1,0", "--out", "x.png"}
        << "unexpected argument 'stray'";
    QTest::newRow("calibrate stray argument")
        << QStringList{"calibrate", "stray", "--images", img, "--out", "c.yml"}
        << "unexpected argument 'stray'";
    QTest::newRow("experiment out under a file")
        << QStringList{"experiment", "table2", "--out", "board.png/e"}
        << "--out: cannot create the folder board.png/e";
    QTest::newRow("long value cut")
        << QStringList{"teach", "--world",  w, "--seed", QString(100000, QLatin1Char('7')),
                       "--out", "t.retrace"}
        << "… (100000 characters)";
  }

  void refusedBeforeAnyWork() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    QTemporaryDir dir;
    writeGreyImage(dir.filePath(QStringLiteral("board.png")), 64);
    const auto r = runRetrace(arguments, 120000, dir.path());
    QVERIFY2(!r.crashed, r.err.constData());
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
    QVERIFY2(r.err.size() < 400, "the refusal echoes a cut value");
    // Nothing was made: no experiment folder, no route, no image.
    const QStringList made = QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries);
    QCOMPARE(made, QStringList{QStringLiteral("board.png")});
  }

  /// A 4 px wall picture aborted `world check` and `render` in cv::resize (issue 14, items 6 and
  /// 7). The world probe now decodes a picture that small whole, so both commands succeed.
  void aTinyWallPictureIsDrawnNotAnAbort_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<bool>("writesFrame");
    QTest::newRow("world check") << QStringList{"world", "check", "world.json"} << false;
    QTest::newRow("render") << QStringList{"render",  "--world", "world.json", "--pose",
                                           "3,2,180", "--out",   "f.png"}
                            << true;
  }

  void aTinyWallPictureIsDrawnNotAnAbort() {
    QFETCH(QStringList, arguments);
    QFETCH(bool, writesFrame);
    QTemporaryDir dir;
    writeGreyImage(dir.filePath(QStringLiteral("tiny.png")), 4);
    QVERIFY(!worldWithImageTexture(QDir(dir.path()), QStringLiteral("tiny.png")).isEmpty());
    const auto r = runRetrace(arguments, 120000, dir.path());
    QVERIFY2(!r.crashed, r.err.constData());
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(QFile::exists(dir.filePath(QStringLiteral("f.png"))), writesFrame);
  }
};

QTEST_GUILESS_MAIN(CliBadInputTest)
#include "tst_cli_bad_input.moc"
