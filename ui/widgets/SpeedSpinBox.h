#pragma once

#include <QDoubleSpinBox>
#include <QHash>
#include <optional>

namespace retrace::ui {

/// A replay method's speed in m/s (its range is the method's, run::replayMethodInfo()) that
/// says why a typed value is refused (refused() with the reason) instead of dropping the keystroke
/// or clamping it silently, as QDoubleSpinBox does. It keeps the speed chosen for each method.
class SpeedSpinBox : public QDoubleSpinBox {
  Q_OBJECT

 public:
  explicit SpeedSpinBox(QWidget* parent = nullptr);

  /// The speed of `method` from now on: its range, and the value last chosen for it (at first its
  /// own speed); false for an unknown method.
  bool setMethod(const QString& method);

  QValidator::State validate(QString& input, int& pos) const override;
  void fixup(QString& input) const override;

 signals:
  /// A typed value was refused; `why` names the value, the range and what it is for.
  void refused(const QString& why) const;

 private:
  /// The number in `input` (the suffix and spaces removed); nothing when it is not a number.
  std::optional<double> typedValue(const QString& input) const;
  void refuse(double value) const;

  QString meaning_;                ///< what the speed is, named in the refusal
  QHash<QString, double> chosen_;  ///< the speed chosen for each method
  QString method_;
};

}  // namespace retrace::ui
