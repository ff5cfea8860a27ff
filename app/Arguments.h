#pragma once

#include <QCommandLineParser>
#include <QString>
#include <optional>

#include "core/Pose.h"

namespace retrace::app {

class Console;

/// Reads "X,Z,HEADING" (metres, metres, degrees).
std::optional<Pose2D> parsePose(const QString& text);

/// The value of a numeric option: its default when unset; nothing after printing
/// "retrace SUB: --name: expected a number ..." when it is not a number within [min, max].
std::optional<double> numberOption(const QCommandLineParser& parser, const QString& name,
                                   double defaultValue, double min, double max, Console& console);

/// The value of a required option; nothing after printing "--name is required".
std::optional<QString> requiredOption(const QCommandLineParser& parser, const QString& name,
                                      Console& console);

}  // namespace retrace::app
