// The gamepad's mapping from axes to drive commands: deadzone (centred means stop), rescaling to
// full deflection, axis choice, inversion, the speed and turn limits, and its QSettings round trip
// with bad values falling back to the defaults.
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include "ui/input/GamepadMapping.h"

using namespace retrace::ui;

namespace {
GamepadAxes axes(double leftX, double leftY, double rightX = 0.0, double rightY = 0.0) {
  return {leftX, leftY, rightX, rightY, 0.0, 0.0};
}
}  // namespace

class TestGamepadMapping : public QObject {
  Q_OBJECT

 private slots:
  void normalizesSdlReadings() {
    QCOMPARE(normalizeGamepadAxis(0), 0.0);
    QCOMPARE(normalizeGamepadAxis(32767), 1.0);
    QCOMPARE(normalizeGamepadAxis(-32768), -1.0);  // clamped, not -1.00003
    QVERIFY(std::abs(normalizeGamepadAxis(16384) - 0.5) < 1e-4);
  }

  void deadzone_data() {
    QTest::addColumn<double>("value");
    QTest::addColumn<double>("deadzone");
    QTest::addColumn<double>("expected");
    QTest::newRow("centred") << 0.0 << 0.15 << 0.0;
    QTest::newRow("drift inside") << 0.14 << 0.15 << 0.0;
    QTest::newRow("edge") << -0.15 << 0.15 << 0.0;
    QTest::newRow("half past") << 0.575 << 0.15 << 0.5;
    QTest::newRow("full") << 1.0 << 0.15 << 1.0;
    QTest::newRow("full back") << -1.0 << 0.15 << -1.0;
    QTest::newRow("beyond full") << 1.2 << 0.15 << 1.0;
    QTest::newRow("no deadzone") << 0.3 << 0.0 << 0.3;
    QTest::newRow("nan") << std::nan("") << 0.15 << 0.0;
  }
  void deadzone() {
    QFETCH(double, value);
    QFETCH(double, deadzone);
    QFETCH(double, expected);
    QVERIFY2(std::abs(applyDeadzone(value, deadzone) - expected) < 1e-12,
             qPrintable(QString::number(applyDeadzone(value, deadzone))));
  }

  void defaultMappingDrivesLikeTheArrowKeys() {
    const GamepadMapping m;
    // Stick pushed away (SDL: negative Y) drives forward; right turns right (positive).
    const GamepadDeflection d = gamepadDeflection(axes(1.0, -1.0), m);
    QCOMPARE(d.forward, 1.0);
    QCOMPARE(d.turn, 1.0);
    const GamepadDeflection back = gamepadDeflection(axes(-1.0, 1.0), m);
    QCOMPARE(back.forward, -1.0);
    QCOMPARE(back.turn, -1.0);
  }

  void lettingGoIsStop() {
    const GamepadMapping m;
    const GamepadDeflection d = gamepadDeflection(axes(0.1, -0.12, 0.9, 0.9), m);
    QVERIFY(d.isZero());
    QCOMPARE(d, GamepadDeflection{});  // no negative zero from the inversion
    const GamepadCommand c = gamepadCommand(axes(0.05, 0.05), m, 0.5, 60.0);
    QCOMPARE(c.v_mps, 0.0);
    QCOMPARE(c.w_dps, 0.0);
  }

  void limitsScaleTheCommand() {
    const GamepadMapping m;
    const GamepadCommand full = gamepadCommand(axes(-1.0, -1.0), m, 0.2, 20.0);
    QCOMPARE(full.v_mps, 0.2);
    QCOMPARE(full.w_dps, -20.0);
    const GamepadCommand half = gamepadCommand(axes(0.0, -0.575), m, 0.4, 20.0);
    QVERIFY(std::abs(half.v_mps - 0.2) < 1e-12);
    QCOMPARE(half.w_dps, 0.0);
  }

  void axisChoiceAndInversion() {
    GamepadMapping m;
    m.forwardAxis = GamepadAxis::RightY;
    m.turnAxis = GamepadAxis::RightX;
    m.invertForward = false;
    m.invertTurn = true;
    m.deadzone = 0.0;
    const GamepadDeflection d = gamepadDeflection(axes(0.9, 0.9, 0.25, 0.5), m);
    QCOMPARE(d.forward, 0.5);
    QCOMPARE(d.turn, -0.25);
  }

  void settingsRoundTrip() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    QCOMPARE(GamepadMapping::load(settings), GamepadMapping{});  // nothing stored: defaults
    GamepadMapping m;
    m.deadzone = 0.3;
    m.forwardAxis = GamepadAxis::RightTrigger;
    m.turnAxis = GamepadAxis::RightX;
    m.invertForward = false;
    m.invertTurn = true;
    m.save(settings);
    QCOMPARE(settings.value("gamepad/forwardAxis").toString(), QString("right-trigger"));
    QCOMPARE(GamepadMapping::load(settings), m);
  }

  void badSettingsFallBackToDefaults() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    settings.setValue("gamepad/deadzone", 2.5);
    settings.setValue("gamepad/forwardAxis", "left-elbow");
    settings.setValue("gamepad/turnAxis", "right-x");
    const GamepadMapping m = GamepadMapping::load(settings);
    QCOMPARE(m.deadzone, GamepadMapping{}.deadzone);
    QCOMPARE(m.forwardAxis, GamepadMapping{}.forwardAxis);
    QCOMPARE(m.turnAxis, GamepadAxis::RightX);
  }

  void axisNames() {
    for (int i = 0; i < kGamepadAxisCount; ++i) {
      GamepadAxis a = GamepadAxis::LeftX;
      QVERIFY(gamepadAxisFromName(gamepadAxisName(GamepadAxis(i)), &a));
      QCOMPARE(int(a), i);
      QVERIFY(!gamepadAxisLabel(GamepadAxis(i)).isEmpty());
    }
    GamepadAxis a = GamepadAxis::LeftY;
    QVERIFY(!gamepadAxisFromName("", &a));
    QCOMPARE(a, GamepadAxis::LeftY);
  }
};

QTEST_GUILESS_MAIN(TestGamepadMapping)
#include "tst_gamepad_mapping.moc"
