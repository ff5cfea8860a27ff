#include "ui/ConnectionDialog.h"

#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "hardware/RigFactory.h"
#include "hardware/RobotFactory.h"
#include "hardware/camera/CameraFactory.h"
#include "hardware/serial/SerialPorts.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::ui {

ConnectionDialog::ConnectionDialog(const RigSettings& current, QWidget* parent)
    : QDialog(parent), base_(current) {
  setObjectName(QStringLiteral("connectionDialog"));
  setWindowTitle(tr("Connect"));
  world_ = new QComboBox;
  world_->setObjectName(QStringLiteral("connectionWorld"));
  world_->setEditable(true);
  for (const QString& name : sim::builtinWorldNames()) {
    world_->addItem(QStringLiteral("builtin:") + name);
  }
  world_->setCurrentText(current.world);
  auto* browse = new QPushButton(tr("World file…"));
  auto* worldRow = new QHBoxLayout;
  worldRow->addWidget(world_, 1);
  worldRow->addWidget(browse);
  robot_ = new QComboBox;
  robot_->setObjectName(QStringLiteral("connectionRobot"));
  robot_->setEditable(true);
  robot_->addItem(QStringLiteral("sim:"));
  // Each serial port the system knows, with each protocol (the Arduino base needs its geometry).
  for (const hw::serial::SerialPortEntry& port : hw::serial::availableSerialPorts()) {
    robot_->addItem(QStringLiteral("create2:") + port.systemLocation);
    robot_->addItem(QStringLiteral("kobuki:") + port.systemLocation);
    robot_->addItem(QStringLiteral("arduino:") + port.systemLocation +
                    QStringLiteral("?ticks_per_m=…&base_m=…"));
  }
  robot_->setCurrentText(current.robotUri);
  robot_->setToolTip(
      tr("Known schemes: %1").arg(hw::knownRobotSchemes().join(QStringLiteral(", "))));
  camera_ = new QComboBox;
  camera_->setObjectName(QStringLiteral("connectionCamera"));
  camera_->setEditable(true);
  camera_->addItems({QStringLiteral("sim:"), QStringLiteral("device:0"),
                     QStringLiteral("device:0?width=640&height=480&fps=30")});
  camera_->setCurrentText(current.cameraUri);
  camera_->setToolTip(
      tr("Known schemes: %1").arg(hw::knownCameraSchemes().join(QStringLiteral(", "))));
  auto* note = new QLabel(
      tr("Use sim: for both to drive the simulated world. A real robot (%1) needs a real camera "
         "(device:, file:, images:); docs/hardware.md explains the URIs and the wiring. OK "
         "opens the robot and the camera once to check them.")
          .arg(hw::knownRobotSchemes().join(QStringLiteral(", "))));
  note->setWordWrap(true);
  refusal_ = new QLabel;
  refusal_->setObjectName(QStringLiteral("connectionRefusal"));
  refusal_->setWordWrap(true);
  refusal_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  refusal_->setStyleSheet(QStringLiteral("QLabel { color: #b71c1c; }"));
  refusal_->hide();
  setMinimumWidth(600);
  auto* form = new QFormLayout(this);
  form->addRow(tr("Simulated world:"), worldRow);
  form->addRow(tr("Robot:"), robot_);
  form->addRow(tr("Camera:"), camera_);
  form->addRow(note);
  form->addRow(refusal_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(browse, &QPushButton::clicked, this, &ConnectionDialog::browseWorld);
}

void ConnectionDialog::browseWorld() {
  const QString file = QFileDialog::getOpenFileName(this, tr("World file"), QString(),
                                                    tr("Worlds (*.json);;All files (*)"));
  if (!file.isEmpty()) world_->setCurrentText(file);
}

void ConnectionDialog::accept() {
  const RigSettings chosen = settings();
  QString why;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const bool ok = hw::probeRig(rigSpecOf(chosen), rigSpecOf(base_), &why);
  QApplication::restoreOverrideCursor();
  if (!ok) {
    // Every reason names what it is about; the robot and the camera are named in any case.
    const bool named = why.contains(chosen.robotUri) && why.contains(chosen.cameraUri);
    refusal_->setText(named ? tr("Not connected: %1").arg(why)
                            : tr("Not connected (robot %1, camera %2): %3")
                                  .arg(chosen.robotUri, chosen.cameraUri, why));
    refusal_->show();
    adjustSize();  // room for the reason
    return;        // the dialog stays open; nothing is applied or saved
  }
  refusal_->clear();
  refusal_->hide();
  QDialog::accept();
}

QString ConnectionDialog::refusal() const { return refusal_->text(); }

RigSettings ConnectionDialog::settings() const {
  RigSettings s = base_;
  QString world = world_->currentText().trimmed();
  if (world.startsWith(QLatin1String("sim:"))) world = world.mid(4);  // sim:FILE
  s.world = world;
  s.robotUri = robot_->currentText().trimmed();
  s.cameraUri = camera_->currentText().trimmed();
  return s;
}

}  // namespace retrace::ui
