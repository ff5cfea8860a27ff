#pragma once

#include <QString>

namespace retrace::route {

/// Why a route could not be read or written: the file, the field in it (a JSON path such as
/// `waypoints[3].kind`, or empty) and the problem, shown as one line.
struct RouteError {
  QString file;
  QString field;
  QString problem;

  /// "FILE: FIELD: PROBLEM" (the field part left out when empty).
  QString toString() const {
    QString line = file;
    if (!field.isEmpty()) line += QStringLiteral(": ") + field;
    return line + QStringLiteral(": ") + problem;
  }
};

}  // namespace retrace::route
