#include "hardware/serial/WheelTravelFilter.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace retrace::hw::serial {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(WheelTravelFilter)
};
}  // namespace

void WheelTravelFilter::reset() {
  reference_.reset();
  rejected_.reset();
}

double WheelTravelFilter::travel_m(long long from, long long to) const {
  const int bits = model_.counter_bits;
  if (bits <= 0 || bits >= 63) return (double(to) - double(from)) * model_.metres_per_count;
  // The difference modulo 2^bits as a signed number (unsigned arithmetic: no overflow).
  const unsigned long long d =
      (static_cast<unsigned long long>(to) - static_cast<unsigned long long>(from)) &
      ((1ULL << bits) - 1);
  const long long counts =
      d >= (1ULL << (bits - 1)) ? static_cast<long long>(d) - (1LL << bits) : (long long)d;
  return double(counts) * model_.metres_per_count;
}

std::optional<SerialEvent> WheelTravelFilter::travelFrom(const Reading& from,
                                                         const Reading& to) const {
  SerialEvent t;
  t.kind = SerialEvent::Kind::WheelTravel;
  t.left_m = travel_m(from.left, to.left);
  t.right_m = travel_m(from.right, to.right);
  const double interval_s = std::max(to.at_s - from.at_s, model_.min_interval_s);
  const double fastest_mps = std::max(std::abs(t.left_m), std::abs(t.right_m)) / interval_s;
  if (!(fastest_mps <= limit_mps())) return std::nullopt;
  return t;
}

void WheelTravelFilter::add(long long leftCount, long long rightCount, double now_s,
                            std::vector<SerialEvent>* events) {
  const Reading reading{leftCount, rightCount, now_s};
  if (!reference_) {
    reference_ = reading;
    return;
  }
  std::optional<SerialEvent> travel = travelFrom(*reference_, reading);
  if (!travel && rejected_) travel = travelFrom(*rejected_, reading);
  if (travel) {
    events->push_back(*travel);
    reference_ = reading;
    rejected_.reset();
    return;
  }
  SerialEvent e;
  e.kind = SerialEvent::Kind::ImplausibleTravel;
  e.left_m = travel_m(reference_->left, leftCount);
  e.right_m = travel_m(reference_->right, rightCount);
  e.message = Tr::tr(
                  "implausible encoder reading %1 %2: the wheels would have moved %3 m and %4 m "
                  "in %5 s, faster than %6 m/s; not integrated")
                  .arg(leftCount)
                  .arg(rightCount)
                  .arg(e.left_m, 0, 'f', 3)
                  .arg(e.right_m, 0, 'f', 3)
                  .arg(std::max(now_s - reference_->at_s, model_.min_interval_s), 0, 'f', 3)
                  .arg(limit_mps(), 0, 'g', 3);
  events->push_back(e);
  rejected_ = reading;
}

}  // namespace retrace::hw::serial
