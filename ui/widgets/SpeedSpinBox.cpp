#include "ui/widgets/SpeedSpinBox.h"

#include <cmath>

namespace retrace::ui {

SpeedSpinBox::SpeedSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
  setDecimals(2);
  setSingleStep(0.05);
  setSuffix(tr(" m/s"));
}

std::optional<double> SpeedSpinBox::typedValue(const QString& input) const {
  QString text = input;
  if (!suffix().isEmpty() && text.endsWith(suffix())) text.chop(suffix().size());
  text = text.trimmed();
  bool ok = false;
  const double value = locale().toDouble(text, &ok);
  if (!ok || !std::isfinite(value)) return std::nullopt;
  return value;
}

QValidator::State SpeedSpinBox::validate(QString& input, int& pos) const {
  const QValidator::State state = QDoubleSpinBox::validate(input, pos);
  // A number out of the range is refused outright above the maximum: say so.
  if (state == QValidator::Invalid) {
    if (const auto value = typedValue(input); value && *value > maximum()) refuse(*value);
  }
  return state;
}

void SpeedSpinBox::fixup(QString& input) const {
  // Called when editing ends on a value that is not acceptable (e.g. below the minimum).
  if (const auto value = typedValue(input); value && (*value < minimum() || *value > maximum())) {
    refuse(*value);
  }
  QDoubleSpinBox::fixup(input);
}

void SpeedSpinBox::refuse(double value) const {
  emit refused(tr("%1 m/s is refused: %2 is %3 to %4 m/s.")
                   .arg(locale().toString(value, 'f', decimals()), meaning_,
                        locale().toString(minimum(), 'f', decimals()),
                        locale().toString(maximum(), 'f', decimals())));
}

}  // namespace retrace::ui
