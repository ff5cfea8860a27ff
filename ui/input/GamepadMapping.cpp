#include "ui/input/GamepadMapping.h"

#include <QCoreApplication>
#include <QSettings>
#include <algorithm>
#include <cmath>

namespace retrace::ui {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(GamepadMapping)
};

constexpr double kMaxDeadzone = 0.9;

const char* const kAxisNames[kGamepadAxisCount] = {"left-x",  "left-y",       "right-x",
                                                   "right-y", "left-trigger", "right-trigger"};

GamepadAxis axisSetting(const QSettings& settings, const char* key, GamepadAxis fallback) {
  GamepadAxis axis = fallback;
  if (!gamepadAxisFromName(settings.value(QLatin1String(key)).toString(), &axis)) return fallback;
  return axis;
}
}  // namespace

QString gamepadAxisName(GamepadAxis axis) {
  const int i = int(axis);
  return i >= 0 && i < kGamepadAxisCount ? QString::fromLatin1(kAxisNames[i]) : QString();
}

bool gamepadAxisFromName(const QString& name, GamepadAxis* axis) {
  for (int i = 0; i < kGamepadAxisCount; ++i) {
    if (name == QLatin1String(kAxisNames[i])) {
      *axis = GamepadAxis(i);
      return true;
    }
  }
  return false;
}

QString gamepadAxisLabel(GamepadAxis axis) {
  switch (axis) {
    case GamepadAxis::LeftX:
      return Tr::tr("Left stick, left/right");
    case GamepadAxis::LeftY:
      return Tr::tr("Left stick, up/down");
    case GamepadAxis::RightX:
      return Tr::tr("Right stick, left/right");
    case GamepadAxis::RightY:
      return Tr::tr("Right stick, up/down");
    case GamepadAxis::LeftTrigger:
      return Tr::tr("Left trigger");
    case GamepadAxis::RightTrigger:
      return Tr::tr("Right trigger");
  }
  return {};
}

GamepadMapping GamepadMapping::load(const QSettings& settings) {
  GamepadMapping m;
  bool ok = false;
  const double deadzone = settings.value(QStringLiteral("gamepad/deadzone")).toDouble(&ok);
  if (ok && std::isfinite(deadzone) && deadzone >= 0.0 && deadzone <= kMaxDeadzone) {
    m.deadzone = deadzone;
  }
  m.forwardAxis = axisSetting(settings, "gamepad/forwardAxis", m.forwardAxis);
  m.turnAxis = axisSetting(settings, "gamepad/turnAxis", m.turnAxis);
  m.invertForward =
      settings.value(QStringLiteral("gamepad/invertForward"), m.invertForward).toBool();
  m.invertTurn = settings.value(QStringLiteral("gamepad/invertTurn"), m.invertTurn).toBool();
  return m;
}

void GamepadMapping::save(QSettings& settings) const {
  settings.setValue(QStringLiteral("gamepad/deadzone"), deadzone);
  settings.setValue(QStringLiteral("gamepad/forwardAxis"), gamepadAxisName(forwardAxis));
  settings.setValue(QStringLiteral("gamepad/turnAxis"), gamepadAxisName(turnAxis));
  settings.setValue(QStringLiteral("gamepad/invertForward"), invertForward);
  settings.setValue(QStringLiteral("gamepad/invertTurn"), invertTurn);
}

double normalizeGamepadAxis(int raw) { return std::clamp(double(raw) / 32767.0, -1.0, 1.0); }

double applyDeadzone(double value, double deadzone) {
  if (!std::isfinite(value)) return 0.0;
  const double dz = std::clamp(deadzone, 0.0, kMaxDeadzone);
  const double magnitude = std::min(1.0, std::abs(value));
  if (magnitude <= dz) return 0.0;
  return std::copysign((magnitude - dz) / (1.0 - dz), value);
}

GamepadDeflection gamepadDeflection(const GamepadAxes& axes, const GamepadMapping& mapping) {
  const auto axis = [&axes](GamepadAxis a) {
    const int i = int(a);
    return i >= 0 && i < kGamepadAxisCount ? axes[size_t(i)] : 0.0;
  };
  GamepadDeflection d;
  d.forward = applyDeadzone(axis(mapping.forwardAxis), mapping.deadzone);
  d.turn = applyDeadzone(axis(mapping.turnAxis), mapping.deadzone);
  if (mapping.invertForward) d.forward = -d.forward;
  if (mapping.invertTurn) d.turn = -d.turn;
  // No negative zero: "stop" compares equal whatever the inversion.
  d.forward += 0.0;
  d.turn += 0.0;
  return d;
}

GamepadCommand gamepadCommand(const GamepadAxes& axes, const GamepadMapping& mapping,
                              double maxSpeed_mps, double maxTurn_dps) {
  const GamepadDeflection d = gamepadDeflection(axes, mapping);
  return {d.forward * maxSpeed_mps, d.turn * maxTurn_dps};
}

}  // namespace retrace::ui
