// The gamepad's settings dialog edits every part of the mapping, starts from the mapping given,
// and Restore Defaults brings back the defaults.
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QTest>

#include "ui/input/Gamepad.h"
#include "ui/input/GamepadSettingsDialog.h"

using namespace retrace::ui;

class TestGamepadSettingsDialog : public QObject {
  Q_OBJECT

 private slots:
  void editsTheMapping() {
    GamepadMapping start;
    start.deadzone = 0.25;
    start.turnAxis = GamepadAxis::RightX;
    Gamepad gamepad;  // never started: no gamepad
    GamepadSettingsDialog dialog(start, &gamepad);
    QCOMPARE(dialog.mapping(), start);
    QVERIFY(dialog.findChild<QLabel*>("gamepadLive")->text().startsWith("No gamepad"));

    dialog.findChild<QDoubleSpinBox*>("gamepadDeadzone")->setValue(0.4);
    auto* forward = dialog.findChild<QComboBox*>("gamepadForwardAxis");
    forward->setCurrentIndex(forward->findData(int(GamepadAxis::RightTrigger)));
    const auto boxes = dialog.findChildren<QCheckBox*>();
    QCOMPARE(boxes.size(), 2);
    for (QCheckBox* b : boxes) b->setChecked(!b->isChecked());
    const GamepadMapping edited = dialog.mapping();
    QCOMPARE(edited.deadzone, 0.4);
    QCOMPARE(edited.forwardAxis, GamepadAxis::RightTrigger);
    QCOMPARE(edited.turnAxis, GamepadAxis::RightX);
    QCOMPARE(edited.invertForward, !start.invertForward);
    QCOMPARE(edited.invertTurn, !start.invertTurn);

    auto* buttons = dialog.findChild<QDialogButtonBox*>();
    QVERIFY(buttons);
    buttons->button(QDialogButtonBox::RestoreDefaults)->click();
    QCOMPARE(dialog.mapping(), GamepadMapping{});
  }
};

QTEST_MAIN(TestGamepadSettingsDialog)
#include "tst_gamepad_settings_dialog.moc"
