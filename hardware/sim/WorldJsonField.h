#pragma once

// Internal to the world loader: reading JSON values that know their path ("walls[3].to") so that
// every refusal names the field. Not part of the public API.

#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>
#include <vector>

#include "hardware/sim/World.h"

namespace retrace::sim::detail {

/// Thrown while reading a world; caught by the loader and turned into a WorldError.
struct FieldError {
  QString path;
  QString problem;
};

class JsonObjectReader;

/// A JSON value and where it is in the document.
class JsonField {
 public:
  JsonField(QJsonValue value, QString path);

  const QString& path() const { return path_; }
  const QJsonValue& value() const { return value_; }
  /// The path of a key of this object, or of an element of this array.
  QString keyPath(const QString& key) const;
  QString indexPath(qsizetype index) const;

  [[noreturn]] void fail(const QString& problem) const;

  double number() const;
  /// A number in (0, max].
  double positive(double max) const;
  /// A number in [0, max].
  double nonNegative(double max) const;
  /// A number in [min, max].
  double between(double min, double max) const;
  /// A number in (min, max).
  double strictlyBetween(double min, double max) const;
  /// A whole number in [min, max].
  std::int64_t integer(std::int64_t min, std::int64_t max) const;
  std::uint32_t seed() const;
  QString string() const;
  bool boolean() const;
  /// [x, z] in metres, each within the world's coordinate limit.
  Vec2 point() const;
  /// An array of exactly `count` numbers.
  std::vector<double> numbers(qsizetype count) const;
  /// The elements of an array, each with its indexed path.
  std::vector<JsonField> elements() const;
  /// An object that may only contain `allowedKeys`; any other key is refused.
  JsonObjectReader object(const QStringList& allowedKeys) const;

 private:
  QJsonValue value_;
  QString path_;
};

/// The keys of a JSON object, all checked against a list of allowed keys.
class JsonObjectReader {
 public:
  JsonObjectReader(QJsonObject object, JsonField self);
  const JsonField& self() const { return self_; }
  bool has(const QString& key) const { return object_.contains(key); }
  /// The value of a key that must be present.
  JsonField required(const QString& key) const;
  /// The value of a key that may be absent.
  std::optional<JsonField> optional(const QString& key) const;
  /// Refuses every key but `onlyKey` (for objects whose keys exclude each other).
  void requireOnly(const QString& onlyKey, const QString& problem) const;

 private:
  QJsonObject object_;
  JsonField self_;
};

/// Coordinates beyond this many metres from the origin are refused (they are typos).
inline constexpr double kMaxCoordinate_m = 1000.0;

/// A number as users read it in messages: "62.2", "4096", "0.001".
QString formatNumber(double value);

}  // namespace retrace::sim::detail
