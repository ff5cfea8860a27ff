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

  /// The refusal names each field that differs with both values told apart, and suggests only an
  /// option the caller has (`retrace replay` has none; `replay-offline` has --allow-rescale).
  void namesWhatDiffers_data() {
    QTest::addColumn<double>("k1");
    QTest::addColumn<double>("k2");
    QTest::addColumn<QString>("option");
    QTest::addColumn<QString>("message");
    QTest::newRow("k1 and k2, no option")
        << -0.05 << 0.031 << QString()
        << "the camera's calibration differs from the route 'hall': k1 -0.05 (route: -0.0312), "
           "k2 0.031 (route: 0.0123); use the camera the route was taught with";
    QTest::newRow("k1 just beyond the tolerance")
        << -0.04120001 << 0.0123 << QString() << "route 'hall': k1 -0.0412 (route: -0.0312); use";
    QTest::newRow("with the option")
        << -0.05 << 0.0123 << QStringLiteral("--allow-rescale")
        << "; use the camera the route was taught with, or allow rescaling with --allow-rescale";
  }
  void namesWhatDiffers() {
    QFETCH(double, k1);
    QFETCH(double, k2);
    QFETCH(QString, option);
    QFETCH(QString, message);
    route::Route route;
    route.name = "hall";
    route.camera = CameraModel{640, 480, 535.9, 535.9, 342.3, 235.6, -0.0312, 0.0123};
    CameraModel camera = route.camera;
    camera.k1 = k1;
    camera.k2 = k2;
    QString error;
    QVERIFY(!route::checkCameraMatchesRoute(camera, route, false, &error, option));
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY2(!error.contains(QStringLiteral("fx")), qPrintable(error));  // fx is the same
    if (option.isEmpty()) QVERIFY2(!error.contains(QStringLiteral("rescal")), qPrintable(error));
  }

  void aResolutionMismatchSuggestsOnlyAnExistingOption() {
    route::Route route;
    route.name = "hall";
    route.camera = CameraModel{640, 480, 535.9, 535.9, 342.3, 235.6, 0.0, 0.0};
    const CameraModel half = route.camera.scaledTo(320, 240);
    QString error;
    QVERIFY(!route::checkCameraMatchesRoute(half, route, false, &error));
    QVERIFY2(!error.contains(QStringLiteral("rescal")), qPrintable(error));
    QVERIFY(!route::checkCameraMatchesRoute(half, route, false, &error, "--allow-rescale"));
    QVERIFY2(error.contains(QStringLiteral("or allow rescaling with --allow-rescale")),
             qPrintable(error));
  }
};

QTEST_GUILESS_MAIN(TestCameraMatch)
#include "tst_camera_match.moc"
