#pragma once

#include <optional>
#include <vector>

#include "hardware/serial/SerialDialect.h"

namespace retrace::hw::serial {

/// A robot's wheel encoders as the odometry sees them.
struct WheelEncoderModel {
  double metres_per_count = 0.0;
  /// The counters wrap at 2^counter_bits (the difference of two readings is taken modulo that);
  /// 0: they do not wrap.
  int counter_bits = 0;
  /// The fastest a wheel of this robot can turn, m/s.
  double max_wheel_mps = 0.0;
  /// Readings are at least this far apart in the robot's own time (its frame period): the
  /// shortest interval a wheel's travel is measured over, so frames that arrive together are not
  /// taken for a jump.
  double min_interval_s = 0.001;
};

/// Turns a robot's cumulative encoder readings into wheel travel, and rejects a reading that
/// implies a wheel faster than kPlausibleFactor times the robot's limit: a frame that passed its
/// checksum with absurd counts, a counter reset. Such a reading is reported as ImplausibleTravel
/// and never integrated. The reference stays the last accepted reading, so one bad frame loses
/// no travel; when a reading agrees with the rejected one before it but not with the reference,
/// the counters really jumped (a reset) and counting goes on from there. Every serial dialect
/// that reads encoders uses this one filter.
class WheelTravelFilter {
 public:
  /// A reading is implausible above this multiple of the robot's wheel speed limit (the margin
  /// covers frames that arrive late or bunched).
  static constexpr double kPlausibleFactor = 2.0;

  explicit WheelTravelFilter(WheelEncoderModel model) : model_(model) {}
  /// A new connection: the next reading is the new reference.
  void reset();
  /// A reading of both counters at now_s: appends WheelTravel (the travel since the reference) or
  /// ImplausibleTravel to `events`, or nothing for the first reading.
  void add(long long leftCount, long long rightCount, double now_s,
           std::vector<SerialEvent>* events);
  /// The wheel speed above which a reading is rejected, m/s.
  double limit_mps() const { return kPlausibleFactor * model_.max_wheel_mps; }

 private:
  struct Reading {
    long long left = 0;
    long long right = 0;
    double at_s = 0.0;
  };
  double travel_m(long long from, long long to) const;
  /// The wheel travel from `from` to `to` when it is plausible.
  std::optional<SerialEvent> travelFrom(const Reading& from, const Reading& to) const;

  WheelEncoderModel model_;
  std::optional<Reading> reference_;
  std::optional<Reading> rejected_;
};

}  // namespace retrace::hw::serial
