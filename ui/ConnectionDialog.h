#pragma once

#include <QDialog>

#include "ui/controllers/RigTypes.h"

class QComboBox;
class QLineEdit;

namespace retrace::ui {

/// Chooses the robot and the camera: a simulated world from the built-in list or a world file
/// (sim:FILE), and the robot and camera URIs (sim: today; the serial robots of
/// hardware/RobotFactory, e.g. create2:/dev/ttyUSB0, and device cameras come next).
class ConnectionDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ConnectionDialog(const RigSettings& current, QWidget* parent = nullptr);
  /// The settings chosen (the fields not in the dialog are kept from `current`).
  RigSettings settings() const;

 private:
  void browseWorld();

  RigSettings base_;
  QComboBox* world_;
  QLineEdit* robot_;
  QLineEdit* camera_;
};

}  // namespace retrace::ui
