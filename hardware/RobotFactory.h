#pragma once

#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

namespace retrace {
class Clock;
}
namespace retrace::sim {
class Simulation;
struct World;
}  // namespace retrace::sim

namespace retrace::hw {

class Robot;

/// A parsed robot URI `scheme:path?key=value&key=value`, e.g. `sim:`, `create2:/dev/ttyUSB0` or
/// `arduino:/dev/ttyACM0?ticks_per_m=1000&base_m=0.3&baud=57600`. The scheme is lower-cased;
/// values are percent-decoded.
struct RobotUri {
  QString scheme;
  QString path;
  QList<QPair<QString, QString>> query;  ///< in the order given; keys are unique
  QString text;                          ///< the URI as given, for messages

  bool has(const QString& key) const;
  QString value(const QString& key) const;
  /// Reads `key` as a finite number in [min, max] into *out; leaves *out alone when the key is
  /// absent. False with a one-line *error naming the key and the value when it is bad.
  bool readDouble(const QString& key, double* out, double min, double max, QString* error) const;
  /// As readDouble, for a whole number.
  bool readInt(const QString& key, int* out, int min, int max, QString* error) const;
  /// False with an error naming the first key that is not in `known`.
  bool checkKeys(const QStringList& known, QString* error) const;
};

/// Parses a robot URI; nothing and a one-line *error when it is malformed.
std::optional<RobotUri> parseRobotUri(const QString& text, QString* error);

/// What a backend may need to build a robot.
struct RobotContext {
  /// `sim:` drives this simulation's robot (through a link the caller owns)...
  sim::Simulation* simulation = nullptr;
  /// ...or, without a simulation, a standalone SimRobot in this world on this clock, which the
  /// caller advances (SimRobot::advanceTo). Both must outlive the robot.
  const sim::World* world = nullptr;
  const Clock* clock = nullptr;
};

/// The schemes makeRobot() knows.
QStringList knownRobotSchemes();

/// Builds the robot a URI names (not yet opened); null and a one-line *error when the URI is bad
/// or the scheme is unknown. `sim:` takes `seed` (odometry noise) and `wheel_base_m`.
std::unique_ptr<Robot> makeRobot(const QString& uri, const RobotContext& ctx, QString* error);

}  // namespace retrace::hw
