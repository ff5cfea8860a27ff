#include "ui/calibration/CalibrationLauncher.h"

#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QSpinBox>
#include <memory>

#include "core/Clock.h"
#include "hardware/Camera.h"
#include "hardware/camera/CameraFactory.h"
#include "ui/calibration/CalibrationWizard.h"

namespace retrace::ui {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(CalibrationLauncher)
};
}  // namespace

QString runCalibrationWizard(QWidget* parent, const QString& cameraUri) {
  QDialog ask(parent);
  ask.setWindowTitle(Tr::tr("Calibrate a camera"));
  auto* form = new QFormLayout(&ask);
  auto* uri = new QLineEdit(cameraUri.startsWith(QLatin1String("sim:")) ? QString() : cameraUri);
  uri->setObjectName(QStringLiteral("calibrationCameraUri"));
  uri->setPlaceholderText(Tr::tr("device:0, file:clip.avi or images:DIR"));
  auto* columns = new QSpinBox;
  columns->setRange(2, 50);
  columns->setValue(9);
  auto* rows = new QSpinBox;
  rows->setRange(2, 50);
  rows->setValue(6);
  auto* square = new QDoubleSpinBox;
  square->setRange(1.0, 500.0);
  square->setDecimals(1);
  square->setValue(25.0);
  square->setSuffix(Tr::tr(" mm"));
  form->addRow(Tr::tr("Camera:"), uri);
  form->addRow(Tr::tr("Inner corners per row:"), columns);
  form->addRow(Tr::tr("Inner corners per column:"), rows);
  form->addRow(Tr::tr("Square size:"), square);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  form->addRow(buttons);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &ask, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &ask, &QDialog::reject);
  if (ask.exec() != QDialog::Accepted) return {};

  const QString chosen = uri->text().trimmed();
  if (chosen.isEmpty() || chosen.startsWith(QLatin1String("sim:"))) {
    QMessageBox::warning(parent, Tr::tr("Calibrate a camera"),
                         Tr::tr("Choose a real camera: the simulator's camera is ideal already."));
    return {};
  }
  WallClock clock;
  hw::CameraContext context;
  context.clock = &clock;
  QString error;
  std::unique_ptr<hw::Camera> camera = hw::makeCamera(chosen, context, &error);
  if (!camera || !camera->open(&error)) {
    QMessageBox::warning(parent, Tr::tr("Calibrate a camera"),
                         Tr::tr("The camera could not be opened: %1").arg(error));
    return {};
  }
  calibration::ChessboardSettings board;
  board.inner_columns = columns->value();
  board.inner_rows = rows->value();
  board.square_m = square->value() / 1000.0;
  CalibrationWizard wizard(camera.get(), board, parent);
  QString attached;
  QObject::connect(&wizard, &CalibrationWizard::calibrationAttached, &wizard,
                   [&attached](const QString& cameraUri, const QString&) { attached = cameraUri; });
  wizard.exec();
  camera->close();
  return attached;
}

}  // namespace retrace::ui
