#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include "core/homing/MvhParameters.h"

namespace retrace::homing {

/// Every numeric MvhParameters field by its name (the field's name in C++, e.g.
/// "arrival_dv_px"), for `--param name=value` and for writing the parameters used into reports.
QStringList mvhParameterNames();

/// Sets one parameter from "name=value"; false with *error naming the problem.
bool setMvhParameter(MvhParameters& parameters, const QString& assignment, QString* error);

/// All parameters as a JSON object.
QJsonObject mvhParametersToJson(const MvhParameters& parameters);

}  // namespace retrace::homing
