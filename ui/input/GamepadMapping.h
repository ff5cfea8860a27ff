#pragma once

#include <QString>
#include <array>

class QSettings;

namespace retrace::ui {

/// A gamepad's axes, in the order of SDL_GameControllerAxis (SDL's standard layout).
enum class GamepadAxis { LeftX, LeftY, RightX, RightY, LeftTrigger, RightTrigger };
inline constexpr int kGamepadAxisCount = 6;

/// Every axis of a gamepad at one instant, each in [-1, 1] (triggers in [0, 1]).
using GamepadAxes = std::array<double, kGamepadAxisCount>;

/// "left-x", "left-y", "right-x", "right-y", "left-trigger", "right-trigger".
QString gamepadAxisName(GamepadAxis axis);
/// The axis of a gamepadAxisName(); false for anything else.
bool gamepadAxisFromName(const QString& name, GamepadAxis* axis);
/// The axis's name for the operator (translated), e.g. "Left stick, up/down".
QString gamepadAxisLabel(GamepadAxis axis);

/// How a gamepad drives: which axis is forward speed and which is turn, their inversion and the
/// deadzone. Kept in QSettings under "gamepad/".
struct GamepadMapping {
  /// |axis| below this (after normalisation) counts as centred; the rest is rescaled to [0, 1].
  double deadzone = 0.15;
  GamepadAxis forwardAxis = GamepadAxis::LeftY;
  GamepadAxis turnAxis = GamepadAxis::LeftX;
  /// SDL's stick Y grows downwards: inverted, pushing the stick away drives forward.
  bool invertForward = true;
  bool invertTurn = false;  ///< stick right turns right (positive), as the arrow keys do

  /// The settings stored by save(); defaults for keys missing or out of range.
  static GamepadMapping load(const QSettings& settings);
  void save(QSettings& settings) const;
  bool operator==(const GamepadMapping&) const = default;
};

/// Deflections in [-1, 1], as TeachModeWidget::sendDrive() takes them: forward and turn (right
/// positive). Both zero means stop.
struct GamepadDeflection {
  double forward = 0.0;
  double turn = 0.0;
  bool isZero() const { return forward == 0.0 && turn == 0.0; }
  bool operator==(const GamepadDeflection&) const = default;
};

/// A drive command from the gamepad.
struct GamepadCommand {
  double v_mps = 0.0;
  double w_dps = 0.0;
};

/// An SDL axis reading (-32768..32767) as a value in [-1, 1].
double normalizeGamepadAxis(int raw);
/// One axis through the deadzone: 0 inside it, rescaled to reach ±1 at full deflection.
double applyDeadzone(double value, double deadzone);
/// The axes as forward and turn deflections: axis choice, deadzone, inversion, clamped to [-1, 1].
GamepadDeflection gamepadDeflection(const GamepadAxes& axes, const GamepadMapping& mapping);
/// The deflections scaled by the speed and turn limits (the Teach mode's sliders).
GamepadCommand gamepadCommand(const GamepadAxes& axes, const GamepadMapping& mapping,
                              double maxSpeed_mps, double maxTurn_dps);

}  // namespace retrace::ui
