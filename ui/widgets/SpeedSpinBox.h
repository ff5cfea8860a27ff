#pragma once

#include <QDoubleSpinBox>
#include <optional>

namespace retrace::ui {

/// A speed in m/s that says why a typed value is refused (refused() with the reason) instead of
/// dropping the keystroke or clamping it silently, as QDoubleSpinBox does.
class SpeedSpinBox : public QDoubleSpinBox {
  Q_OBJECT

 public:
  explicit SpeedSpinBox(QWidget* parent = nullptr);

  /// What the speed is for, named in the refusal (e.g. "mvh's maximal speed").
  void setMeaning(const QString& meaning) { meaning_ = meaning; }

  QValidator::State validate(QString& input, int& pos) const override;
  void fixup(QString& input) const override;

 signals:
  /// A typed value was refused; `why` names the value, the range and what it is for.
  void refused(const QString& why) const;

 private:
  /// The number in `input` (the suffix and spaces removed); nothing when it is not a number.
  std::optional<double> typedValue(const QString& input) const;
  void refuse(double value) const;

  QString meaning_;
};

}  // namespace retrace::ui
