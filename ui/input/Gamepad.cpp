#include "ui/input/Gamepad.h"

#include <SDL.h>

#include <QTimer>

#include "ui/Logging.h"

namespace retrace::ui {

static_assert(int(GamepadAxis::LeftX) == SDL_CONTROLLER_AXIS_LEFTX);
static_assert(int(GamepadAxis::LeftY) == SDL_CONTROLLER_AXIS_LEFTY);
static_assert(int(GamepadAxis::RightX) == SDL_CONTROLLER_AXIS_RIGHTX);
static_assert(int(GamepadAxis::RightY) == SDL_CONTROLLER_AXIS_RIGHTY);
static_assert(int(GamepadAxis::LeftTrigger) == SDL_CONTROLLER_AXIS_TRIGGERLEFT);
static_assert(int(GamepadAxis::RightTrigger) == SDL_CONTROLLER_AXIS_TRIGGERRIGHT);
static_assert(kGamepadAxisCount == SDL_CONTROLLER_AXIS_MAX);

namespace {
bool loggedUnavailable = false;  // "logged once" per process, however many start() calls
}  // namespace

Gamepad::Gamepad(QObject* parent) : QObject(parent), timer_(new QTimer(this)) {
  connect(timer_, &QTimer::timeout, this, &Gamepad::poll);
}

Gamepad::~Gamepad() {
  blockSignals(true);  // the receivers may be half destroyed (e.g. the parent widget)
  close();
  if (sdlStarted_) SDL_QuitSubSystem(SDL_INIT_GAMECONTROLLER);
}

bool Gamepad::start(int pollInterval_ms) {
  if (!sdlStarted_) {
    // SDL must not take SIGINT/SIGTERM from Qt, and reads gamepads without a focused SDL window.
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    if (SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER) != 0) {
      sdlError_ = QString::fromUtf8(SDL_GetError());
      if (!loggedUnavailable) {
        qCInfo(lcUi) << "gamepad: SDL's game controller support did not start, driving by "
                        "gamepad is off:"
                     << sdlError_;
        loggedUnavailable = true;
      }
      return false;
    }
    sdlStarted_ = true;
    openFirstPresent();
    if (!controller_ && !loggedUnavailable) {
      qCInfo(lcUi) << "gamepad: none present (one plugged in later is used)";
      loggedUnavailable = true;
    }
  }
  timer_->start(pollInterval_ms);
  return true;
}

QString Gamepad::statusText() const {
  if (!sdlStarted_ && !sdlError_.isEmpty()) return tr("No gamepad (SDL: %1)").arg(sdlError_);
  if (!controller_) return tr("No gamepad");
  return tr("Gamepad: %1").arg(name_);
}

void Gamepad::setMapping(const GamepadMapping& mapping) {
  mapping_ = mapping;
  if (controller_) poll();
}

void Gamepad::poll() {
  if (!sdlStarted_) return;
  SDL_Event event;
  while (SDL_PollEvent(&event)) {
    if (event.type == SDL_CONTROLLERDEVICEADDED) {
      // The first to appear is used; others wait until it goes.
      if (!controller_) open(event.cdevice.which);
    } else if (event.type == SDL_CONTROLLERDEVICEREMOVED) {
      if (controller_ && event.cdevice.which == instanceId_) {
        qCInfo(lcUi) << "gamepad: unplugged:" << name_;
        close();
        openFirstPresent();
      }
    }
  }
  if (!controller_) return;
  GamepadAxes axes{};
  for (int i = 0; i < kGamepadAxisCount; ++i) {
    axes[size_t(i)] =
        normalizeGamepadAxis(SDL_GameControllerGetAxis(controller_, SDL_GameControllerAxis(i)));
  }
  emitDeflection(gamepadDeflection(axes, mapping_));
}

void Gamepad::openFirstPresent() {
  for (int i = 0; i < SDL_NumJoysticks() && !controller_; ++i) {
    if (SDL_IsGameController(i)) open(i);
  }
}

bool Gamepad::open(int deviceIndex) {
  SDL_GameController* c = SDL_GameControllerOpen(deviceIndex);
  if (!c) {
    qCWarning(lcUi) << "gamepad: cannot open device" << deviceIndex << SDL_GetError();
    return false;
  }
  controller_ = c;
  instanceId_ = SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(c));
  const char* name = SDL_GameControllerName(c);
  name_ = name ? QString::fromUtf8(name) : tr("unnamed gamepad");
  qCInfo(lcUi) << "gamepad: using" << name_;
  emit connectionChanged(true, name_);
  return true;
}

void Gamepad::close() {
  if (!controller_) return;
  SDL_GameControllerClose(controller_);
  controller_ = nullptr;
  instanceId_ = -1;
  const QString was = name_;
  name_.clear();
  emitDeflection({});  // unplugged while driving: stop
  emit connectionChanged(false, was);
}

void Gamepad::emitDeflection(const GamepadDeflection& d) {
  if (d == deflection_) return;
  deflection_ = d;
  emit driveChanged(d.forward, d.turn);
}

}  // namespace retrace::ui
