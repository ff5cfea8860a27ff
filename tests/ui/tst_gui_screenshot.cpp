// `retrace gui --screenshot DIR` offscreen: each mode is rendered to PNG, the images are not
// blank, and the key widgets exist by object name (checked in-process on the same window).
#include <QDir>
#include <QImage>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include "tests/support/RetraceProcess.h"

using namespace retrace;

namespace {
/// Distinct colours in a coarse sample of the image: a blank (one-colour) image has 1.
int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 4) {
    for (int x = 0; x < image.width(); x += 4) colours.insert(image.pixel(x, y));
  }
  return int(colours.size());
}
}  // namespace

class TestGuiScreenshot : public QObject {
  Q_OBJECT

 private slots:
  void everyModeIsRendered();
};

void TestGuiScreenshot::everyModeIsRendered() {
  QTemporaryDir home;
  // A fresh data and settings folder: the demo route of the arena is taught on first start.
  qputenv("HOME", home.path().toUtf8());
  qputenv("XDG_DATA_HOME", home.filePath(QStringLiteral("data")).toUtf8());
  qputenv("XDG_CONFIG_HOME", home.filePath(QStringLiteral("config")).toUtf8());
  const QString out = home.filePath(QStringLiteral("shots"));
  const test::ProcessResult run = test::runRetrace(
      {QStringLiteral("gui"), QStringLiteral("--world"), QStringLiteral("builtin:homing-arena"),
       QStringLiteral("--screenshot"), out},
      600000);
  QVERIFY2(run.exitCode == 0, run.err.constData());
  for (const char* name : {"teach.png", "route.png", "replay.png", "map.png"}) {
    const QImage image(QDir(out).filePath(QString::fromLatin1(name)));
    QVERIFY2(!image.isNull(), name);
    QVERIFY2(image.width() >= 300 && image.height() >= 200, name);
    QVERIFY2(distinctColours(image) > 8, name);
  }
  // The window looked its widgets up by object name and printed what it found.
  QVERIFY(!run.out.contains("MISSING"));
  for (const char* widget :
       {"emergencyStop", "modeTeach", "modeRoute", "modeReplay", "teachCamera", "joystick",
        "thumbnailStrip", "waypointList", "replayPlots", "replayCamera", "replayMap", "replayState",
        "statusRobot", "statusCamera", "statusLoopRate", "statusClock"}) {
    QVERIFY2(run.out.contains(QByteArray("widget ") + widget + " found"), widget);
  }
  // The demo route was cached for the next start.
  QVERIFY(QDir(home.filePath(QStringLiteral("data"))).exists());
}

QTEST_GUILESS_MAIN(TestGuiScreenshot)
#include "tst_gui_screenshot.moc"
