#pragma once

#include <QString>

class QWidget;

namespace retrace::ui {

/// Tools → Calibrate camera…: asks for the camera (a URI other than sim:, e.g. device:0 or
/// images:DIR), the chessboard and its square size, opens the camera and runs the
/// CalibrationWizard on it. `cameraUri` is the suggested camera; the returned string is the URI
/// with the saved calibration attached, empty when the user cancelled or nothing was saved.
QString runCalibrationWizard(QWidget* parent, const QString& cameraUri);

}  // namespace retrace::ui
