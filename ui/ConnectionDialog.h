#pragma once

#include <QDialog>

#include "ui/controllers/RigTypes.h"

class QComboBox;
class QLabel;

namespace retrace::ui {

/// Chooses the robot and the camera: a simulated world from the built-in list or a world file
/// (sim:FILE), and the robot and camera URIs: sim: for both, or a serial robot of
/// hardware/RobotFactory (offered for each serial port found, e.g. create2:/dev/ttyUSB0) with a
/// camera of hardware/camera/CameraFactory (device:0, file:, images:).
///
/// OK checks the choice first, as the rig will be built (hw::probeRig): what cannot work (a
/// simulated robot with a real camera, a camera or port that does not open, a world that does not
/// load) is refused with the reason shown in the dialog, which stays open.
class ConnectionDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ConnectionDialog(const RigSettings& current, QWidget* parent = nullptr);
  /// The settings chosen (the fields not in the dialog are kept from `current`).
  RigSettings settings() const;
  /// Closes only when the chosen robot and camera can be connected.
  void accept() override;
  /// Why the last OK was refused (empty when it was not).
  QString refusal() const;

 private:
  void browseWorld();

  RigSettings base_;
  QComboBox* world_;
  QComboBox* robot_;
  QComboBox* camera_;
  QLabel* refusal_;
};

}  // namespace retrace::ui
