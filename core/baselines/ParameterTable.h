#pragma once

#include <QCoreApplication>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <cmath>
#include <span>
#include <variant>

namespace retrace::baselines {

/// One numeric field of a parameter struct P, by the name it has in C++.
template <class P>
struct ParameterEntry {
  const char* name;
  std::variant<double P::*, int P::*> field;
};

template <class P>
QStringList parameterNames(std::span<const ParameterEntry<P>> entries) {
  QStringList names;
  for (const auto& e : entries) names << QLatin1String(e.name);
  return names;
}

/// Sets one field from "name=value"; false with *error naming the problem.
template <class P>
bool setParameter(std::span<const ParameterEntry<P>> entries, P& p, const QString& assignment,
                  QString* error) {
  const qsizetype eq = assignment.indexOf(QLatin1Char('='));
  const QString name = assignment.left(eq).trimmed();
  const QString text = eq < 0 ? QString() : assignment.mid(eq + 1).trimmed();
  for (const auto& e : entries) {
    if (name != QLatin1String(e.name)) continue;
    bool ok = false;
    const double value = text.toDouble(&ok);
    if (eq < 0 || !ok || !std::isfinite(value)) {
      if (error) {
        *error =
            QCoreApplication::translate("BaselineParameters", "%1: expected a number, got '%2'")
                .arg(name, text);
      }
      return false;
    }
    if (auto* d = std::get_if<double P::*>(&e.field)) {
      p.*(*d) = value;
    } else {
      p.*std::get<int P::*>(e.field) = int(std::lround(value));
    }
    return true;
  }
  if (error) {
    *error = QCoreApplication::translate("BaselineParameters", "unknown parameter '%1' (known: %2)")
                 .arg(name, parameterNames(entries).join(QStringLiteral(", ")));
  }
  return false;
}

template <class P>
QJsonObject parametersToJson(std::span<const ParameterEntry<P>> entries, const P& p) {
  QJsonObject json;
  for (const auto& e : entries) {
    if (auto* d = std::get_if<double P::*>(&e.field)) {
      json.insert(QLatin1String(e.name), p.*(*d));
    } else {
      json.insert(QLatin1String(e.name), p.*std::get<int P::*>(e.field));
    }
  }
  return json;
}

}  // namespace retrace::baselines
