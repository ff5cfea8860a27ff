#include "core/JsonFieldReader.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <cmath>
#include <limits>

#include "core/Elide.h"
#include "core/StrictJson.h"

namespace retrace {

QString describeJsonValue(const QJsonValue& value) {
  switch (value.type()) {
    case QJsonValue::Null:
      return QCoreApplication::translate("JsonFieldReader", "null");
    case QJsonValue::Bool:
      return QCoreApplication::translate("JsonFieldReader", "a boolean (%1)")
          .arg(value.toBool() ? QStringLiteral("true") : QStringLiteral("false"));
    case QJsonValue::Double:
      return QCoreApplication::translate("JsonFieldReader", "a number (%1)")
          .arg(formatJsonNumber(value.toDouble()));
    case QJsonValue::String:
      return QCoreApplication::translate("JsonFieldReader", "a string (\"%1\")")
          .arg(elide(value.toString()));
    case QJsonValue::Array:
      return QCoreApplication::translate("JsonFieldReader", "an array");
    case QJsonValue::Object:
      return QCoreApplication::translate("JsonFieldReader", "an object");
    case QJsonValue::Undefined:
      break;
  }
  return QCoreApplication::translate("JsonFieldReader", "nothing");
}

QString formatJsonNumber(double value) { return QString::number(value, 'g', 12); }

JsonField::JsonField(QJsonValue value, QString path)
    : value_(std::move(value)), path_(std::move(path)) {}

QString JsonField::keyPath(const QString& key) const {
  return path_.isEmpty() ? elide(key) : path_ + QLatin1Char('.') + elide(key);
}

QString JsonField::indexPath(qsizetype index) const {
  return path_ + QLatin1Char('[') + QString::number(index) + QLatin1Char(']');
}

void JsonField::fail(const QString& problem) const { throw JsonFieldError{path_, problem}; }

double JsonField::number() const {
  if (!value_.isDouble())
    fail(QCoreApplication::translate("JsonFieldReader", "expected a number, got %1")
             .arg(describeJsonValue(value_)));
  const double v = value_.toDouble();
  if (!std::isfinite(v))
    fail(QCoreApplication::translate("JsonFieldReader", "expected a finite number"));
  return v;
}

double JsonField::atMost(double v, double max) const {
  if (v > max)
    fail(QCoreApplication::translate("JsonFieldReader", "must be at most %1, got %2")
             .arg(formatJsonNumber(max), formatJsonNumber(v)));
  return v;
}

double JsonField::positive(double max) const {
  const double v = number();
  if (v <= 0.0)
    fail(QCoreApplication::translate("JsonFieldReader", "must be positive, got %1")
             .arg(formatJsonNumber(v)));
  return atMost(v, max);
}

double JsonField::nonNegative(double max) const {
  const double v = number();
  if (v < 0.0)
    fail(QCoreApplication::translate("JsonFieldReader", "must not be negative, got %1")
             .arg(formatJsonNumber(v)));
  return atMost(v, max);
}

double JsonField::between(double min, double max) const {
  const double v = number();
  if (v < min || v > max) {
    fail(QCoreApplication::translate("JsonFieldReader", "must be between %1 and %2, got %3")
             .arg(formatJsonNumber(min), formatJsonNumber(max), formatJsonNumber(v)));
  }
  return v;
}

double JsonField::strictlyBetween(double min, double max) const {
  const double v = number();
  if (v <= min || v >= max) {
    fail(QCoreApplication::translate("JsonFieldReader",
                                     "must be greater than %1 and less than %2, got %3")
             .arg(formatJsonNumber(min), formatJsonNumber(max), formatJsonNumber(v)));
  }
  return v;
}

std::int64_t JsonField::integer(std::int64_t min, std::int64_t max) const {
  if (!value_.isDouble())
    fail(QCoreApplication::translate("JsonFieldReader", "expected a whole number, got %1")
             .arg(describeJsonValue(value_)));
  const double v = value_.toDouble();
  if (!std::isfinite(v) || std::trunc(v) != v)
    fail(QCoreApplication::translate("JsonFieldReader", "expected a whole number, got %1")
             .arg(formatJsonNumber(v)));
  if (v < static_cast<double>(min) || v > static_cast<double>(max)) {
    fail(QCoreApplication::translate("JsonFieldReader", "must be between %1 and %2, got %3")
             .arg(QString::number(min), QString::number(max), formatJsonNumber(v)));
  }
  return static_cast<std::int64_t>(v);
}

int JsonField::integer() const {
  return static_cast<int>(
      integer(std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

QString JsonField::string() const {
  if (!value_.isString())
    fail(QCoreApplication::translate("JsonFieldReader", "expected a string, got %1")
             .arg(describeJsonValue(value_)));
  return value_.toString();
}

bool JsonField::boolean() const {
  if (!value_.isBool())
    fail(QCoreApplication::translate("JsonFieldReader", "expected true or false, got %1")
             .arg(describeJsonValue(value_)));
  return value_.toBool();
}

std::vector<double> JsonField::numbers(qsizetype count) const {
  const QJsonArray array = value_.toArray();
  bool ok = value_.isArray() && array.size() == count;
  for (qsizetype i = 0; ok && i < array.size(); ++i) ok = array[i].isDouble();
  if (!ok)
    fail(QCoreApplication::translate("JsonFieldReader", "expected an array of %1 numbers")
             .arg(count));
  std::vector<double> result;
  for (qsizetype i = 0; i < array.size(); ++i) {
    result.push_back(JsonField(array[i], indexPath(i)).number());
  }
  return result;
}

std::vector<JsonField> JsonField::elements() const {
  if (!value_.isArray())
    fail(QCoreApplication::translate("JsonFieldReader", "expected an array, got %1")
             .arg(describeJsonValue(value_)));
  const QJsonArray array = value_.toArray();
  std::vector<JsonField> result;
  result.reserve(static_cast<size_t>(array.size()));
  for (qsizetype i = 0; i < array.size(); ++i) result.emplace_back(array[i], indexPath(i));
  return result;
}

JsonObjectReader JsonField::object(const QStringList& allowedKeys) const {
  const QJsonObject object = objectOfAnyKeys();
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (!allowedKeys.contains(it.key())) {
      throw JsonFieldError{
          keyPath(it.key()),
          QCoreApplication::translate("JsonFieldReader", "unknown key (allowed here: %1)")
              .arg(allowedKeys.join(QStringLiteral(", ")))};
    }
  }
  return JsonObjectReader(object, *this);
}

QJsonObject JsonField::objectOfAnyKeys() const {
  if (!value_.isObject())
    fail(QCoreApplication::translate("JsonFieldReader", "expected an object, got %1")
             .arg(describeJsonValue(value_)));
  return value_.toObject();
}

JsonObjectReader::JsonObjectReader(QJsonObject object, JsonField self)
    : object_(std::move(object)), self_(std::move(self)) {}

JsonField JsonObjectReader::required(const QString& key) const {
  if (!object_.contains(key))
    throw JsonFieldError{self_.keyPath(key),
                         QCoreApplication::translate("JsonFieldReader", "required key is missing")};
  return JsonField(object_.value(key), self_.keyPath(key));
}

std::optional<JsonField> JsonObjectReader::optional(const QString& key) const {
  if (!object_.contains(key)) return std::nullopt;
  return JsonField(object_.value(key), self_.keyPath(key));
}

void JsonObjectReader::requireOnly(const QString& onlyKey, const QString& problem) const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (it.key() != onlyKey) throw JsonFieldError{self_.keyPath(it.key()), problem};
  }
}

QJsonObject parseJsonFile(const QByteArray& text) {
  StrictJsonError error;
  std::optional<QJsonObject> root = parseStrictJsonObject(text, &error);
  if (root) return std::move(*root);
  switch (error.kind) {
    case StrictJsonError::Kind::Syntax:
      throw JsonFieldError{
          QString(),
          QCoreApplication::translate("JsonFieldReader",
                                      "not valid JSON at line %1, column %2 (byte %3 of %4): %5")
              .arg(error.line)
              .arg(error.column)
              .arg(error.offset)
              .arg(text.size())
              .arg(error.problem)};
    case StrictJsonError::Kind::NotAnObject:
      throw JsonFieldError{QString(),
                           QCoreApplication::translate("JsonFieldReader",
                                                       "expected a JSON object at the top level")};
    case StrictJsonError::Kind::Refused:
      break;
  }
  throw JsonFieldError{error.path, error.problem};
}

void checkJsonFileFormat(const QJsonObject& root, const QString& format, int version) {
  const JsonField top(root, QString());
  const QString formatKey = QStringLiteral("format");
  const JsonField name(root.value(formatKey), top.keyPath(formatKey));
  if (!root.contains(formatKey)) {
    name.fail(QCoreApplication::translate(
                  "JsonFieldReader",
                  "required key is missing; the file should start with \"format\": \"%1\"")
                  .arg(format));
  }
  if (name.string() != format) {
    name.fail(QCoreApplication::translate("JsonFieldReader", "expected \"%1\", got \"%2\"")
                  .arg(format, elide(name.string())));
  }
  const QString versionKey = QStringLiteral("version");
  const JsonField number(root.value(versionKey), top.keyPath(versionKey));
  if (!root.contains(versionKey))
    number.fail(QCoreApplication::translate("JsonFieldReader", "required key is missing"));
  if (const int v = number.integer(); v != version) {
    number.fail(QCoreApplication::translate(
                    "JsonFieldReader", "version %1 is not supported; this build reads version %2")
                    .arg(v)
                    .arg(version));
  }
}

}  // namespace retrace
