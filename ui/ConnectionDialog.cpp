#include "ui/ConnectionDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include "hardware/RobotFactory.h"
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
  robot_ = new QLineEdit(current.robotUri);
  robot_->setObjectName(QStringLiteral("connectionRobot"));
  robot_->setToolTip(
      tr("Known schemes: %1").arg(hw::knownRobotSchemes().join(QStringLiteral(", "))));
  camera_ = new QLineEdit(current.cameraUri);
  camera_->setObjectName(QStringLiteral("connectionCamera"));
  auto* note = new QLabel(tr("The application drives the simulator (sim:) today. Serial robots "
                             "(%1) work on the command line: retrace ports, retrace drive.")
                              .arg(hw::knownRobotSchemes().join(QStringLiteral(", "))));
  note->setWordWrap(true);
  auto* form = new QFormLayout(this);
  form->addRow(tr("Simulated world:"), worldRow);
  form->addRow(tr("Robot:"), robot_);
  form->addRow(tr("Camera:"), camera_);
  form->addRow(note);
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

RigSettings ConnectionDialog::settings() const {
  RigSettings s = base_;
  QString world = world_->currentText().trimmed();
  if (world.startsWith(QLatin1String("sim:"))) world = world.mid(4);  // sim:FILE
  s.world = world;
  s.robotUri = robot_->text().trimmed();
  s.cameraUri = camera_->text().trimmed();
  return s;
}

}  // namespace retrace::ui
