// A replay refuses a camera whose resolution or calibration is not the route's, unless the user
// allows rescaling.
#include <QTest>

#include "core/route/CameraMatch.h"
#include "core/route/Route.h"

using namespace retrace;

class TestCameraMatch : public QObject {
  Q_OBJECT

 private slots:
  void check_data() {
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    QTest::addColumn<double>("fxFactor");
    QTest::addColumn<double>("k1");
    QTest::addColumn<bool>("rescale");
    QTest::addColumn<QString>("message");  // empty: accepted
    QTest::newRow("same") << 640 << 480 << 1.0 << 0.0 << false << "";
    QTest::newRow("fx within 1%") << 640 << 480 << 1.005 << 0.0 << false << "";
    QTest::newRow("half size") << 320 << 240 << 0.5 << 0.0 << false << "taught at 640×480";
    QTest::newRow("half size, rescaled") << 320 << 240 << 0.5 << 0.0 << true << "";
    QTest::newRow("other focal") << 640 << 480 << 1.1 << 0.0 << false << "calibration";
    QTest::newRow("other focal, rescaled") << 640 << 480 << 1.1 << 0.0 << true << "";
    QTest::newRow("other distortion") << 640 << 480 << 1.0 << -0.2 << false << "calibration";
    QTest::newRow("other aspect") << 640 << 360 << 1.0 << 0.0 << true << "aspect ratios differ";
  }
  void check() {
    QFETCH(int, width);
    QFETCH(int, height);
    QFETCH(double, fxFactor);
    QFETCH(double, k1);
    QFETCH(bool, rescale);
    QFETCH(QString, message);
    route::Route route;
    route.name = "hall";
    route.camera = CameraModel{640, 480, 535.9, 535.9, 342.3, 235.6, 0.0, 0.0};
    CameraModel camera = route.camera.scaledTo(width, height);
    camera.fx_px = route.camera.fx_px * fxFactor;
    camera.fy_px = route.camera.fy_px * fxFactor;
    camera.k1 = k1;
    QString error;
    const bool ok = route::checkCameraMatchesRoute(camera, route, rescale, &error);
    QCOMPARE(ok, message.isEmpty());
    if (!ok) {
      QVERIFY2(error.contains(message), qPrintable(error));
      QVERIFY(error.contains("hall"));
    }
  }
};

QTEST_GUILESS_MAIN(TestCameraMatch)
#include "tst_camera_match.moc"
