// A camera mounted tilted on the simulated robot: the teaching run estimates the mount, the route
// stores it, `retrace route info` shows it, and a replay's camera check accepts the rig that does
// not report it (core/teach/TeachMountEstimator through run::TeachRun).
#include <QFile>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "core/route/CameraMatch.h"
#include "core/route/RouteStorage.h"
#include "core/teach/TeachMountEstimator.h"
#include "hardware/sim/MvhTeachRun.h"
#include "hardware/sim/Renderer.h"
#include "hardware/sim/WorldLoader.h"
#include "tests/support/RetraceProcess.h"

using namespace retrace;
using namespace retrace::sim;

namespace {

World arenaWith(double pitch, double roll, double k1) {
  WorldError error;
  std::optional<World> world = loadWorld(QStringLiteral("builtin:homing-arena"), &error);
  if (!world) qFatal("builtin:homing-arena: %s", qPrintable(error.message()));
  world->camera.pitch_deg = pitch;
  world->camera.roll_deg = roll;
  world->camera.radial_k1 = k1;
  return *world;
}

/// Feeds `estimator` the frames of a turn on the spot by `turn_deg` in 1° steps, then `drive_m`
/// straight ahead in 5 cm steps, from the arena route's start (odometry = truth).
void feed(teach::TeachMountEstimator& estimator, Renderer& renderer, double turn_deg,
          double drive_m) {
  const Pose2D start = renderer.world().route->start;
  Pose2D pose = start;
  const double step_deg = turn_deg > 0 ? 1.0 : -1.0;
  for (double turned = 0.0; std::abs(turned) <= std::abs(turn_deg); turned += step_deg) {
    pose.heading_deg = start.heading_deg + turned;
    estimator.onFrame(renderer.render(pose, 0.0), pose);
  }
  const double h = pose.heading_deg * std::numbers::pi / 180.0;
  const Pose2D turnedPose = pose;
  for (double d = 0.05; d <= drive_m + 1e-9; d += 0.05) {
    pose.x_m = turnedPose.x_m + d * std::sin(h);
    pose.z_m = turnedPose.z_m + d * std::cos(h);
    estimator.onFrame(renderer.render(pose, 0.0), pose);
  }
}

}  // namespace

class SimTeachMountTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  /// `retrace teach`'s run in homing-arena with the camera pitched 10°, rolled 3° and a barrel
  /// lens: the route's mount is estimated within 1°, and shown by `route info`.
  void teachingEstimatesTheMount() {
    const World world = arenaWith(10.0, 3.0, -0.15);
    QString error;
    const std::optional<route::Route> route =
        runMvhTeach(world, MvhTeachSettings{}, QStringLiteral("tilted"), &error);
    QVERIFY2(route, qPrintable(error));
    const CameraMount& mount = route->camera.mount;
    qInfo("estimated pitch %.3f°, roll %.3f° (±%.3f°); true 10°, 3°", mount.pitch_deg,
          mount.roll_deg, mount.uncertainty_deg);
    QCOMPARE(mount.source, CameraMount::Source::Estimated);
    QVERIFY(std::abs(mount.pitch_deg - 10.0) < 1.0);
    QVERIFY(std::abs(mount.roll_deg - 3.0) < 1.0);
    QVERIFY(mount.uncertainty_deg > 0.0 && mount.uncertainty_deg < 1.0);
    // The intrinsics and the lens are the simulated camera's, exactly.
    CameraModel expected = world.camera.model();
    QCOMPARE(expected.k1, -0.15);
    expected.mount = mount;
    QCOMPARE(route->camera, expected);

    // The rig reports no mount (assumed, level): a replay accepts it for the estimated route.
    const CameraModel rig = world.camera.model();
    QString mismatch;
    QVERIFY2(route::checkCameraMatchesRoute(rig, *route, false, &mismatch), qPrintable(mismatch));

    const QString folder = dir_.filePath(QStringLiteral("tilted.retrace"));
    QVERIFY(route::RouteStorage::save(*route, folder).ok());
    const auto loaded = route::RouteStorage::load(folder);
    QVERIFY(loaded.ok());
    QCOMPARE(loaded.route->camera.mount, mount);
    const auto info = test::runRetrace({"route", "info", folder});
    QCOMPARE(info.exitCode, 0);
    const QString expectedLine =
        QStringLiteral("camera mount:  pitch %1°, roll %2° (estimated from the teaching run, ±%3°)")
            .arg(mount.pitch_deg, 0, 'f', 1)
            .arg(mount.roll_deg, 0, 'f', 1)
            .arg(mount.uncertainty_deg, 0, 'f', 1);
    QVERIFY2(QString::fromUtf8(info.out).contains(expectedLine), info.out.constData());

    // `retrace replay` in that world accepts the route's camera (it compared the world's camera
    // without its lens and refused every route taught with radial_k1) and replays it.
    const QString worldFile = dir_.filePath(QStringLiteral("tilted-world.json"));
    QFile file(worldFile);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(worldToJson(world)).toJson());
    file.close();
    const auto replay = test::runRetrace({"replay", "--route", folder, "--world", worldFile,
                                          "--out", dir_.filePath(QStringLiteral("tilted-replay"))});
    QVERIFY2(replay.exitCode == 0, replay.err.constData());
  }

  /// The same run with the built-in level camera estimates a level mount.
  void levelCameraIsEstimatedLevel() {
    QString error;
    const std::optional<route::Route> route =
        runMvhTeach(arenaWith(0.0, 0.0, 0.0), MvhTeachSettings{}, QStringLiteral("level"), &error);
    QVERIFY2(route, qPrintable(error));
    const CameraMount& mount = route->camera.mount;
    qInfo("estimated pitch %.3f°, roll %.3f° (±%.3f°); true 0°, 0°", mount.pitch_deg,
          mount.roll_deg, mount.uncertainty_deg);
    QCOMPARE(mount.source, CameraMount::Source::Estimated);
    QVERIFY(std::abs(mount.pitch_deg) < 1.0);
    QVERIFY(std::abs(mount.roll_deg) < 1.0);
  }

  /// A calibration's mount stays in the route; the estimate that disagrees by more than 2° is a
  /// warning.
  void calibrationMountIsKept() {
    Renderer renderer(arenaWith(10.0, 3.0, 0.0));
    CameraModel calibrated = renderer.model();
    calibrated.mount = {0.5, 0.0, CameraMount::Source::Calibration, 0.0};
    teach::TeachMountEstimator estimator(calibrated);
    feed(estimator, renderer, -30.0, 1.0);
    QVERIFY(estimator.estimate().mount);
    QTest::ignoreMessage(QtInfoMsg, QRegularExpression("camera mount estimated from"));
    QTest::ignoreMessage(QtWarningMsg,
                         QRegularExpression("the calibration's camera mount \\(pitch 0\\.5°, roll "
                                            "0\\.0°\\) differs from the one the teaching run "
                                            "shows \\(pitch (9|10)\\.\\d°, roll [23]\\.\\d°\\)"));
    QCOMPARE(estimator.routeMount(), calibrated.mount);
  }

  /// Driving straight without a turn: the mount stays the camera's (assumed), and the log says
  /// why.
  void straightRunKeepsTheAssumedMount() {
    Renderer renderer(arenaWith(10.0, 3.0, 0.0));
    teach::TeachMountEstimator estimator(renderer.model());
    feed(estimator, renderer, 0.0, 1.5);
    QVERIFY(estimator.keyframes() >= 6);
    QTest::ignoreMessage(QtWarningMsg,
                         QRegularExpression("camera mount not estimated from \\d+ keyframes.*"
                                            "pitch but not its roll.*assumed"));
    QCOMPARE(estimator.routeMount(), CameraMount{});
  }

 private:
  QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(SimTeachMountTest)
#include "tst_sim_teach_mount.moc"
