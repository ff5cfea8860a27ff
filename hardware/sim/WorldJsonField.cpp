#include "hardware/sim/WorldJsonField.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <cmath>
#include <limits>

#include "core/Elide.h"

namespace retrace::sim::detail {

namespace {

QString typeName(const QJsonValue& value) {
  switch (value.type()) {
    case QJsonValue::Null:
      return QCoreApplication::translate("WorldLoader", "null");
    case QJsonValue::Bool:
      return QCoreApplication::translate("WorldLoader", "true or false");
    case QJsonValue::Double:
      return QCoreApplication::translate("WorldLoader", "a number");
    case QJsonValue::String:
      return QCoreApplication::translate("WorldLoader", "a string");
    case QJsonValue::Array:
      return QCoreApplication::translate("WorldLoader", "an array");
    case QJsonValue::Object:
      return QCoreApplication::translate("WorldLoader", "an object");
    case QJsonValue::Undefined:
      break;
  }
  return QCoreApplication::translate("WorldLoader", "nothing");
}

}  // namespace

QString formatNumber(double value) { return QString::number(value, 'g', 12); }

JsonField::JsonField(QJsonValue value, QString path)
    : value_(std::move(value)), path_(std::move(path)) {}

QString JsonField::keyPath(const QString& key) const {
  return path_.isEmpty() ? elide(key) : path_ + QLatin1Char('.') + elide(key);
}

QString JsonField::indexPath(qsizetype index) const {
  return path_ + QLatin1Char('[') + QString::number(index) + QLatin1Char(']');
}

void JsonField::fail(const QString& problem) const { throw FieldError{path_, problem}; }

double JsonField::number() const {
  if (!value_.isDouble())
    fail(QCoreApplication::translate("WorldLoader", "expected a number, got %1")
             .arg(typeName(value_)));
  const double v = value_.toDouble();
  if (!std::isfinite(v))
    fail(QCoreApplication::translate("WorldLoader", "expected a finite number"));
  return v;
}

double JsonField::positive(double max) const {
  const double v = number();
  if (v <= 0.0)
    fail(QCoreApplication::translate("WorldLoader", "must be positive (got %1)")
             .arg(formatNumber(v)));
  if (v > max)
    fail(QCoreApplication::translate("WorldLoader", "must be at most %1 (got %2)")
             .arg(formatNumber(max), formatNumber(v)));
  return v;
}

double JsonField::nonNegative(double max) const {
  const double v = number();
  if (v < 0.0)
    fail(QCoreApplication::translate("WorldLoader", "must not be negative (got %1)")
             .arg(formatNumber(v)));
  if (v > max)
    fail(QCoreApplication::translate("WorldLoader", "must be at most %1 (got %2)")
             .arg(formatNumber(max), formatNumber(v)));
  return v;
}

double JsonField::between(double min, double max) const {
  const double v = number();
  if (v < min || v > max) {
    fail(QCoreApplication::translate("WorldLoader", "must be between %1 and %2 (got %3)")
             .arg(formatNumber(min), formatNumber(max), formatNumber(v)));
  }
  return v;
}

double JsonField::strictlyBetween(double min, double max) const {
  const double v = number();
  if (v <= min || v >= max) {
    fail(QCoreApplication::translate("WorldLoader",
                                     "must be greater than %1 and less than %2 (got %3)")
             .arg(formatNumber(min), formatNumber(max), formatNumber(v)));
  }
  return v;
}

std::int64_t JsonField::integer(std::int64_t min, std::int64_t max) const {
  if (!value_.isDouble())
    fail(QCoreApplication::translate("WorldLoader", "expected a whole number, got %1")
             .arg(typeName(value_)));
  const double v = value_.toDouble();
  if (!std::isfinite(v) || std::trunc(v) != v) {
    fail(QCoreApplication::translate("WorldLoader", "expected a whole number (got %1)")
             .arg(formatNumber(v)));
  }
  if (v < static_cast<double>(min) || v > static_cast<double>(max)) {
    fail(QCoreApplication::translate("WorldLoader", "must be between %1 and %2 (got %3)")
             .arg(QString::number(min), QString::number(max), formatNumber(v)));
  }
  return static_cast<std::int64_t>(v);
}

std::uint32_t JsonField::seed() const {
  return static_cast<std::uint32_t>(integer(0, std::numeric_limits<std::uint32_t>::max()));
}

QString JsonField::string() const {
  if (!value_.isString())
    fail(QCoreApplication::translate("WorldLoader", "expected a string, got %1")
             .arg(typeName(value_)));
  return value_.toString();
}

bool JsonField::boolean() const {
  if (!value_.isBool())
    fail(QCoreApplication::translate("WorldLoader", "expected true or false, got %1")
             .arg(typeName(value_)));
  return value_.toBool();
}

std::vector<double> JsonField::numbers(qsizetype count) const {
  const QJsonArray array = value_.toArray();
  bool ok = value_.isArray() && array.size() == count;
  for (qsizetype i = 0; ok && i < array.size(); ++i) ok = array[i].isDouble();
  if (!ok)
    fail(QCoreApplication::translate("WorldLoader", "expected an array of %1 numbers").arg(count));
  std::vector<double> result;
  for (qsizetype i = 0; i < array.size(); ++i) {
    result.push_back(JsonField(array[i], indexPath(i)).number());
  }
  return result;
}

Vec2 JsonField::point() const {
  numbers(2);  // checks the shape
  const QJsonArray array = value_.toArray();
  const double x = JsonField(array[0], indexPath(0)).between(-kMaxCoordinate_m, kMaxCoordinate_m);
  const double z = JsonField(array[1], indexPath(1)).between(-kMaxCoordinate_m, kMaxCoordinate_m);
  return {x, z};
}

std::vector<JsonField> JsonField::elements() const {
  if (!value_.isArray())
    fail(QCoreApplication::translate("WorldLoader", "expected an array, got %1")
             .arg(typeName(value_)));
  const QJsonArray array = value_.toArray();
  std::vector<JsonField> result;
  result.reserve(static_cast<size_t>(array.size()));
  for (qsizetype i = 0; i < array.size(); ++i) result.emplace_back(array[i], indexPath(i));
  return result;
}

JsonObjectReader JsonField::object(const QStringList& allowedKeys) const {
  if (!value_.isObject())
    fail(QCoreApplication::translate("WorldLoader", "expected an object, got %1")
             .arg(typeName(value_)));
  const QJsonObject object = value_.toObject();
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (!allowedKeys.contains(it.key())) {
      throw FieldError{keyPath(it.key()), QCoreApplication::translate(
                                              "WorldLoader", "unknown key (expected one of: %1)")
                                              .arg(allowedKeys.join(", "))};
    }
  }
  return JsonObjectReader(object, *this);
}

JsonObjectReader::JsonObjectReader(QJsonObject object, JsonField self)
    : object_(std::move(object)), self_(std::move(self)) {}

JsonField JsonObjectReader::required(const QString& key) const {
  if (!object_.contains(key))
    throw FieldError{self_.keyPath(key),
                     QCoreApplication::translate("WorldLoader", "required key is missing")};
  return JsonField(object_.value(key), self_.keyPath(key));
}

std::optional<JsonField> JsonObjectReader::optional(const QString& key) const {
  if (!object_.contains(key)) return std::nullopt;
  return JsonField(object_.value(key), self_.keyPath(key));
}

void JsonObjectReader::requireOnly(const QString& onlyKey, const QString& problem) const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (it.key() != onlyKey) throw FieldError{self_.keyPath(it.key()), problem};
  }
}

}  // namespace retrace::sim::detail
