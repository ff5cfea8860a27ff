#include "core/teach/ReferenceSelector.h"

#include <algorithm>
#include <cmath>

namespace retrace::teach {

ReferenceSelector::ReferenceSelector(ReferenceSelectionParameters parameters) : p_(parameters) {}

void ReferenceSelector::newReference(double odometry_m) {
  firstMatches_ = -1;
  referenceAt_m_ = odometry_m;
}

ReferenceAction ReferenceSelector::start(double odometry_m) {
  newReference(odometry_m);
  finished_ = false;
  awaitingDeparture_ = false;
  return ReferenceAction::CaptureDeparting;
}

ReferenceAction ReferenceSelector::onFrame(TeachMotion motion, int matches, double odometry_m) {
  if (finished_) return ReferenceAction::None;
  if (motion == TeachMotion::Rotating) return ReferenceAction::None;
  if (awaitingDeparture_) {
    if (motion != TeachMotion::Driving) return ReferenceAction::None;
    // The first frame of the next leg after the stop: the departing image.
    awaitingDeparture_ = false;
    newReference(odometry_m);
    return ReferenceAction::CaptureDeparting;
  }
  if (motion != TeachMotion::Driving || matches < 0) return ReferenceAction::None;
  if (firstMatches_ < 0) {
    firstMatches_ = matches;
    return ReferenceAction::None;
  }
  const double limit = std::max<double>(p_.min_matches, p_.fraction * firstMatches_);
  if (matches < limit && std::abs(odometry_m - referenceAt_m_) >= p_.min_spacing_m) {
    newReference(odometry_m);
    return ReferenceAction::CaptureIntermediate;
  }
  return ReferenceAction::None;
}

ReferenceAction ReferenceSelector::markStop(double odometry_m) {
  if (finished_) return ReferenceAction::None;
  newReference(odometry_m);
  awaitingDeparture_ = true;
  return ReferenceAction::CaptureStop;
}

ReferenceAction ReferenceSelector::finish() {
  if (finished_) return ReferenceAction::None;
  finished_ = true;
  return ReferenceAction::CaptureFinal;
}

}  // namespace retrace::teach
