#include "ui/widgets/SpeedSpinBox.h"
#include "core/run/ReplayMethods.h"

#include <cmath>

namespace retrace::ui {

SpeedSpinBox::SpeedSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
  setDecimals(2);
  setSingleStep(0.05);
  setSuffix(tr(" m/s"));
  connect(this, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    if (!method_.isEmpty()) chosen_[method_] = v;
  });
}

bool SpeedSpinBox::setMethod(const QString& method) {
  const run::ReplayMethodInfo* info = run::replayMethodInfo(method);
  if (!info) return false;
  const run::ReplayMethodSpeed* speed = &info->speed;
  method_.clear();  // the range change below must not overwrite the other method's choice
  setRange(speed->min_mps, speed->max_mps);
  meaning_ =
      speed->fixed ? tr("%1's fixed speed").arg(method) : tr("%1's maximal speed").arg(method);
  setToolTip((speed->fixed ? tr("The speed %1 drives at, %2 to %3 m/s")
                           : tr("The most %1 may drive at, %2 to %3 m/s"))
                 .arg(method)
                 .arg(speed->min_mps, 0, 'f', 2)
                 .arg(speed->max_mps, 0, 'f', 2));
  setValue(chosen_.value(method, speed->max_mps));
  method_ = method;
  chosen_[method_] = value();
  return true;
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
