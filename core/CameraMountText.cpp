#include "core/CameraMountText.h"

#include <QCoreApplication>
#include <QString>

#include "core/CameraModel.h"

namespace retrace {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(CameraMountText)
};
}  // namespace

QString describeMount(const CameraMount& m) {
  using Source = CameraMount::Source;
  if (m.isLevel() && m.source == Source::Assumed) return Tr::tr("level (assumed)");
  QString origin;
  switch (m.source) {
    case Source::Assumed:
      origin = Tr::tr("assumed");
      break;
    case Source::Calibration:
      origin = Tr::tr("from the calibration file");
      break;
    case Source::Estimated:
      origin = Tr::tr("estimated from the teaching run, ±%1°").arg(m.uncertainty_deg, 0, 'f', 1);
      break;
    case Source::World:
      origin = Tr::tr("the simulated world's");
      break;
  }
  return Tr::tr("pitch %1°, roll %2° (%3)")
      .arg(m.pitch_deg, 0, 'f', 1)
      .arg(m.roll_deg, 0, 'f', 1)
      .arg(origin);
}

}  // namespace retrace
