#pragma once

#include <QSet>
#include <QWidget>

class QLabel;
class QListWidget;
class QPushButton;
class QSlider;

namespace retrace::ui {

class Gamepad;
class ImageView;
class JoystickPad;
class SafetySupervisor;
class TeachController;

/// The Teach mode: the live camera view, driving (on-screen joystick, arrows or WASD with Shift
/// for fast, an SDL2 gamepad with its mapping in QSettings, speed and turn sliders for all of
/// them; letting go stops, so does unplugging the gamepad), Start teaching, Mark waypoint, Finish
/// and Discard, the current reference with the live match count, and a strip of captured
/// references.
class TeachModeWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TeachModeWidget(TeachController* controller, QWidget* parent = nullptr);

  double maxSpeed_mps() const;
  double maxTurn_dps() const;
  void setLimits(double speed_mps, double turn_dps);
  /// Stops driving (e.g. when the mode is left or the emergency stop is pressed).
  void letGo();
  /// Driving asks `safety` first (refused while the stop is latched or a replay drives).
  void setSafety(SafetySupervisor* safety) { safety_ = safety; }
  /// Shows `text` where the operator reads the teaching's state.
  void showStatus(const QString& text);
  Gamepad* gamepad() const { return gamepad_; }
  /// Opens the gamepad's settings; an accepted mapping is stored in QSettings and used at once.
  void editGamepadSettings();

 signals:
  /// The operator wants to finish: the main window asks where to save.
  void finishRequested();
  void startRequested();

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void focusOutEvent(QFocusEvent* event) override;

 private:
  void sendDrive(double forward, double turn);
  void updateKeyboardDrive(bool shift);
  void updateButtons();
  void onGamepadDrive(double forward, double turn);
  void confirmDiscard();

  TeachController* controller_;
  SafetySupervisor* safety_ = nullptr;
  ImageView* live_;
  ImageView* reference_;
  QLabel* matches_;
  QLabel* status_;
  QListWidget* strip_;
  JoystickPad* pad_;
  QSlider* speed_;
  QSlider* turn_;
  QPushButton *start_, *mark_, *finish_, *discard_;
  QSet<int> keys_;
  Gamepad* gamepad_;
  QLabel* gamepadStatus_;
  bool gamepadDriving_ = false;
};

}  // namespace retrace::ui
