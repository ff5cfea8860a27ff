// A Gamepad with no device present (CI has none): it starts without error or warning, says
// "No gamepad", and emits no motion however often it polls.
#include <QSignalSpy>
#include <QTest>

#include "ui/input/Gamepad.h"

using namespace retrace::ui;

class TestGamepadNone : public QObject {
  Q_OBJECT

 private slots:
  void noGamepadIsNotAnError() {
    QTest::failOnWarning(QRegularExpression(QStringLiteral(".*")));
    Gamepad gamepad;
    QSignalSpy drive(&gamepad, &Gamepad::driveChanged);
    QSignalSpy connection(&gamepad, &Gamepad::connectionChanged);
    gamepad.start();  // false only when SDL cannot start: inactive, also not an error
    QVERIFY(!gamepad.isConnected());
    QVERIFY(gamepad.name().isEmpty());
    QVERIFY2(gamepad.statusText().startsWith(QStringLiteral("No gamepad")),
             qPrintable(gamepad.statusText()));
    for (int i = 0; i < 20; ++i) gamepad.poll();
    QVERIFY(drive.isEmpty());
    QVERIFY(connection.isEmpty());
    QVERIFY(gamepad.deflection().isZero());
  }

  void startingTwiceIsHarmless() {
    QTest::failOnWarning(QRegularExpression(QStringLiteral(".*")));
    Gamepad gamepad;
    const bool first = gamepad.start();
    QCOMPARE(gamepad.start(), first);
    QCOMPARE(gamepad.isAvailable(), first);
    QVERIFY(!gamepad.isConnected());
  }
};

QTEST_GUILESS_MAIN(TestGamepadNone)
#include "tst_gamepad_none.moc"
