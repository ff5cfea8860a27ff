#pragma once

// Reading Retrace's JSON files (route.json, world files) strictly, field by field: every value
// knows its JSON path (`walls[3].height_m`), so that every refusal names the field and says what
// is wrong the same way in every file format.

#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>
#include <vector>

namespace retrace {

/// A refused JSON document: the JSON path of the bad value (empty when the whole document is at
/// fault) and the problem, translated. Thrown by the readers below; each file format catches it
/// and names its file.
struct JsonFieldError {
  QString path;
  QString problem;
};

class JsonObjectReader;

/// A JSON value and where it is in the document. Every check throws JsonFieldError.
class JsonField {
 public:
  JsonField(QJsonValue value, QString path);

  const QString& path() const { return path_; }
  const QJsonValue& value() const { return value_; }
  /// The path of a key of this object (quoted keys are cut, see elide()), or of an element of
  /// this array.
  QString keyPath(const QString& key) const;
  QString indexPath(qsizetype index) const;

  [[noreturn]] void fail(const QString& problem) const;

  /// A finite number.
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
  /// A whole number that fits in an int.
  int integer() const;
  QString string() const;
  bool boolean() const;
  /// An array of exactly `count` numbers.
  std::vector<double> numbers(qsizetype count) const;
  /// The elements of an array, each with its indexed path.
  std::vector<JsonField> elements() const;
  /// An object that may only contain `allowedKeys`; any other key is refused.
  JsonObjectReader object(const QStringList& allowedKeys) const;
  /// An object whose keys are not checked here (route.json's free-form teaching parameters).
  QJsonObject objectOfAnyKeys() const;

 private:
  /// `v`, refused when above `max`.
  double atMost(double v, double max) const;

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

/// Parses a whole Retrace JSON file strictly (parseStrictJsonObject(): no duplicate keys, no
/// control characters, bounded nesting) into its top-level object; throws JsonFieldError.
QJsonObject parseJsonFile(const QByteArray& text);

/// Checks the "format" name and the "version" that every Retrace JSON file starts with, before
/// anything else (a newer file may well have keys this build does not know); throws
/// JsonFieldError.
void checkJsonFileFormat(const QJsonObject& root, const QString& format, int version);

/// A JSON value as messages describe it: "a string (\"foo\")", "a number (3)", "an object", ...
QString describeJsonValue(const QJsonValue& value);

/// A number as users read it in messages: "62.2", "4096", "0.001".
QString formatJsonNumber(double value);

}  // namespace retrace
