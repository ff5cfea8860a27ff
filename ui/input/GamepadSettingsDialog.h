#pragma once

#include <QDialog>

#include "ui/input/GamepadMapping.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace retrace::ui {

class Gamepad;

/// Edits the gamepad's mapping: deadzone, which axis drives forward and which turns, and their
/// inversion; shows the gamepad in use and its live deflections. The caller stores the result
/// (GamepadMapping::save) when the dialog is accepted.
class GamepadSettingsDialog : public QDialog {
  Q_OBJECT

 public:
  GamepadSettingsDialog(const GamepadMapping& mapping, const Gamepad* gamepad,
                        QWidget* parent = nullptr);

  GamepadMapping mapping() const;

 private:
  QComboBox* axisBox(GamepadAxis current);

  QDoubleSpinBox* deadzone_;
  QComboBox* forward_;
  QComboBox* turn_;
  QCheckBox* invertForward_;
  QCheckBox* invertTurn_;
  QLabel* live_;
};

}  // namespace retrace::ui
