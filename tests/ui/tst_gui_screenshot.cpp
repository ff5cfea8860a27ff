// The window of `retrace gui --screenshot DIR`, offscreen and in-process: ScreenshotTour renders
// each mode to PNG, the images are not blank, and the key widgets exist, looked up by object name
// on the same window.
#include <QApplication>
#include <QDir>
#include <QImage>
#include <QSet>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "ui/MainWindow.h"
#include "ui/ScreenshotTour.h"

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

 public:
  explicit TestGuiScreenshot(QString home) : home_(std::move(home)) {}

 private slots:
  void everyModeIsRendered();

 private:
  QString home_;
};

void TestGuiScreenshot::everyModeIsRendered() {
  ui::MainWindowOptions options;
  options.world = QStringLiteral("builtin:homing-arena");
  options.offerRecovery = false;  // as `retrace gui --screenshot`
  ui::MainWindow window(options);
  window.show();
  const QString out = QDir(home_).filePath(QStringLiteral("shots"));
  ui::ScreenshotTour tour(&window, out);
  QSignalSpy done(&tour, &ui::ScreenshotTour::done);
  QTimer::singleShot(0, &tour, &ui::ScreenshotTour::start);
  QVERIFY(done.wait(600000));
  QVERIFY2(done.first().at(0).toBool(), qPrintable(done.first().at(1).toString()));
  for (const char* name : {"teach.png", "route.png", "replay.png", "map.png"}) {
    const QImage image(QDir(out).filePath(QString::fromLatin1(name)));
    QVERIFY2(!image.isNull(), name);
    QVERIFY2(image.width() >= 300 && image.height() >= 200, name);
    QVERIFY2(distinctColours(image) > 8, name);
  }
  // The key widgets of every mode, by object name.
  QCOMPARE(window.objectName(), QStringLiteral("mainWindow"));
  for (const char* widget :
       {"modeStack",     "modeTeach",   "modeRoute",    "modeReplay",     "emergencyStop",
        "releaseStop",   "teachMode",   "teachCamera",  "teachReference", "teachMatches",
        "joystick",      "teachSpeed",  "teachTurn",    "thumbnailStrip", "teachStart",
        "teachMark",     "teachFinish", "teachDiscard", "routeMode",      "waypointList",
        "waypointImage", "replayMode",  "replayMethod", "replayMaxSpeed", "replayStart",
        "replayPause",   "replayStop",  "replayState",  "replayProgress", "replayPlots",
        "replayCamera",  "replayMap",   "statusRobot",  "statusCamera",   "statusLoopRate",
        "statusClock"}) {
    QVERIFY2(window.findChild<QWidget*>(QString::fromLatin1(widget)), widget);
  }
  // The demo route was cached for the next start.
  QVERIFY(QDir(QDir(home_).filePath(QStringLiteral("data"))).exists());
}

int main(int argc, char** argv) {
  // A fresh home, data and settings folder before anything reads them: the demo route of the
  // arena is taught on first start.
  QTemporaryDir home;
  if (!home.isValid()) return 1;
  qputenv("HOME", home.path().toUtf8());
  qputenv("XDG_DATA_HOME", home.filePath(QStringLiteral("data")).toUtf8());
  qputenv("XDG_CONFIG_HOME", home.filePath(QStringLiteral("config")).toUtf8());
  QCoreApplication::setOrganizationName(QStringLiteral("Retrace"));
  QCoreApplication::setApplicationName(QStringLiteral("retrace"));
  QApplication app(argc, argv);
  app.setAttribute(Qt::AA_Use96Dpi, true);
  TestGuiScreenshot test(home.path());
  return QTest::qExec(&test, argc, argv);
}

#include "tst_gui_screenshot.moc"
