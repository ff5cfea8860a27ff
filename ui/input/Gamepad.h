#pragma once

#include <QObject>
#include <QString>

#include "ui/input/GamepadMapping.h"

class QTimer;
struct _SDL_GameController;

namespace retrace::ui {

/// A gamepad read through SDL2's GameController API (SDL_INIT_GAMECONTROLLER only, no video):
/// polled on a timer in the thread that owns it. The first gamepad to appear is used, and a
/// gamepad plugged in later is picked up (hot-plug); when it is unplugged the next one present
/// takes over. No gamepad, or SDL failing to start (e.g. in a container), is not an error: it
/// is logged once and the gamepad stays inactive. Emits the deflections through the mapping
/// (deadzone, axes, inversion) whenever they change; letting go (every axis in the deadzone) and
/// unplugging both emit a stop (0, 0). One Gamepad per application: it drains SDL's event queue.
class Gamepad : public QObject {
  Q_OBJECT

 public:
  explicit Gamepad(QObject* parent = nullptr);
  ~Gamepad() override;

  /// Starts SDL's game-controller subsystem and the polling; false (not an error, see
  /// statusText()) when SDL cannot start.
  bool start(int pollInterval_ms = 20);
  /// SDL started: gamepads can be used once one is plugged in.
  bool isAvailable() const { return sdlStarted_; }
  bool isConnected() const { return controller_ != nullptr; }
  /// The gamepad in use; empty without one.
  const QString& name() const { return name_; }
  /// For the operator (translated): "No gamepad", "Gamepad: NAME", or why SDL did not start.
  QString statusText() const;

  const GamepadMapping& mapping() const { return mapping_; }
  void setMapping(const GamepadMapping& mapping);
  /// The last deflections emitted (zero without a gamepad).
  GamepadDeflection deflection() const { return deflection_; }

 public slots:
  /// Reads SDL's events (hot-plug) and the axes of the gamepad in use; the timer calls it.
  void poll();

 signals:
  void connectionChanged(bool connected, const QString& name);
  /// Forward and turn deflections in [-1, 1]; (0, 0) means stop.
  void driveChanged(double forward, double turn);

 private:
  void openFirstPresent();
  bool open(int deviceIndex);
  void close();
  void emitDeflection(const GamepadDeflection& d);

  QTimer* timer_;
  bool sdlStarted_ = false;
  QString sdlError_;
  _SDL_GameController* controller_ = nullptr;
  int instanceId_ = -1;
  QString name_;
  GamepadMapping mapping_;
  GamepadDeflection deflection_;
};

}  // namespace retrace::ui
