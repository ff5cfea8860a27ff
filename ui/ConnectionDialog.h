#pragma once

#include <QDialog>

#include "ui/controllers/RigTypes.h"

class QComboBox;

namespace retrace::ui {

/// Chooses the robot and the camera: a simulated world from the built-in list or a world file
/// (sim:FILE), and the robot and camera URIs: sim: for both, or a serial robot of
/// hardware/RobotFactory (offered for each serial port found, e.g. create2:/dev/ttyUSB0) with a
/// camera of hardware/camera/CameraFactory (device:0, file:, images:).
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
  QComboBox* robot_;
  QComboBox* camera_;
};

}  // namespace retrace::ui
