// Hot-plug through SDL's virtual joystick (a game controller without hardware): the first gamepad
// to appear is used, its stick drives through the mapping, letting go stops, and unplugging it
// while driving stops and hands over to the next gamepad present.
#include <SDL.h>

#include <QSignalSpy>
#include <QTest>

#include "ui/input/Gamepad.h"

using namespace retrace::ui;

namespace {
/// A virtual game controller; -1 when SDL refused it.
int attachVirtualGamepad(const char* name) {
  SDL_VirtualJoystickDesc desc;
  SDL_zero(desc);
  desc.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
  desc.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
  desc.naxes = SDL_CONTROLLER_AXIS_MAX;
  desc.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
  desc.name = name;
  return SDL_JoystickAttachVirtualEx(&desc);
}

/// Sets an axis of a virtual device (opened as a joystick to write to it).
void setAxis(SDL_Joystick* joystick, SDL_GameControllerAxis axis, Sint16 value) {
  SDL_JoystickSetVirtualAxis(joystick, axis, value);
}
}  // namespace

class TestGamepadHotplug : public QObject {
  Q_OBJECT

 private slots:
  void firstToAppearDrivesAndUnpluggingStops() {
    Gamepad gamepad;
    QSignalSpy drive(&gamepad, &Gamepad::driveChanged);
    QSignalSpy connection(&gamepad, &Gamepad::connectionChanged);
    QVERIFY2(gamepad.start(1000), "SDL's game controller subsystem did not start");
    QVERIFY(!gamepad.isConnected());

    const int first = attachVirtualGamepad("first pad");
    QVERIFY2(first >= 0, SDL_GetError());
    SDL_Joystick* firstStick = SDL_JoystickOpen(first);
    QVERIFY(firstStick);
    gamepad.poll();
    QVERIFY(gamepad.isConnected());
    QCOMPARE(gamepad.name(), QStringLiteral("first pad"));
    QCOMPARE(connection.size(), 1);
    QVERIFY(drive.isEmpty());  // centred: no motion

    const int second = attachVirtualGamepad("second pad");
    QVERIFY2(second >= 0, SDL_GetError());
    gamepad.poll();
    QCOMPARE(gamepad.name(), QStringLiteral("first pad"));  // the first stays in use

    setAxis(firstStick, SDL_CONTROLLER_AXIS_LEFTY, -32768);  // pushed away: forward
    setAxis(firstStick, SDL_CONTROLLER_AXIS_LEFTX, 32767);   // right
    gamepad.poll();
    QCOMPARE(drive.size(), 1);
    QCOMPARE(drive.last().at(0).toDouble(), 1.0);
    QCOMPARE(drive.last().at(1).toDouble(), 1.0);
    gamepad.poll();
    QCOMPARE(drive.size(), 1);  // emitted on change only

    setAxis(firstStick, SDL_CONTROLLER_AXIS_LEFTY, -1000);  // let go: drift inside the deadzone
    setAxis(firstStick, SDL_CONTROLLER_AXIS_LEFTX, 0);
    gamepad.poll();
    QCOMPARE(drive.size(), 2);
    QCOMPARE(drive.last().at(0).toDouble(), 0.0);
    QCOMPARE(drive.last().at(1).toDouble(), 0.0);

    setAxis(firstStick, SDL_CONTROLLER_AXIS_LEFTY, -32768);
    gamepad.poll();
    QCOMPARE(drive.size(), 3);
    QVERIFY(!gamepad.deflection().isZero());
    // Unplugged while driving: stop, and the second pad takes over.
    SDL_JoystickClose(firstStick);
    QCOMPARE(SDL_JoystickDetachVirtual(first), 0);
    gamepad.poll();
    QVERIFY(drive.size() >= 4);
    QCOMPARE(drive.last().at(0).toDouble(), 0.0);
    QCOMPARE(drive.last().at(1).toDouble(), 0.0);
    QVERIFY(gamepad.deflection().isZero());
    QVERIFY(connection.size() >= 2);
    QCOMPARE(connection.at(1).at(0).toBool(), false);
    QVERIFY(gamepad.isConnected());
    QCOMPARE(gamepad.name(), QStringLiteral("second pad"));

    // The second pad unplugged too: no gamepad, no motion.
    int index = -1;
    for (int i = 0; i < SDL_NumJoysticks(); ++i) {
      if (QByteArray(SDL_JoystickNameForIndex(i)) == "second pad") index = i;
    }
    QVERIFY(index >= 0);
    QCOMPARE(SDL_JoystickDetachVirtual(index), 0);
    gamepad.poll();
    QVERIFY(!gamepad.isConnected());
    QVERIFY(gamepad.statusText().startsWith(QStringLiteral("No gamepad")));
    QVERIFY(gamepad.deflection().isZero());
  }

  void mappingChangesApplyAtOnce() {
    Gamepad gamepad;
    QVERIFY(gamepad.start(1000));
    const int index = attachVirtualGamepad("pad");
    QVERIFY2(index >= 0, SDL_GetError());
    SDL_Joystick* stick = SDL_JoystickOpen(index);
    QVERIFY(stick);
    gamepad.poll();
    QVERIFY(gamepad.isConnected());
    QSignalSpy drive(&gamepad, &Gamepad::driveChanged);
    setAxis(stick, SDL_CONTROLLER_AXIS_RIGHTY, 32767);
    gamepad.poll();
    QVERIFY(drive.isEmpty());  // not a mapped axis by default
    GamepadMapping m;
    m.forwardAxis = GamepadAxis::RightY;
    m.invertForward = false;
    gamepad.setMapping(m);
    QCOMPARE(drive.size(), 1);
    QCOMPARE(drive.last().at(0).toDouble(), 1.0);
    SDL_JoystickClose(stick);
    SDL_JoystickDetachVirtual(index);
    gamepad.poll();
    QVERIFY(gamepad.deflection().isZero());
  }
};

QTEST_GUILESS_MAIN(TestGamepadHotplug)
#include "tst_gamepad_hotplug.moc"
