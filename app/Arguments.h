#pragma once

#include <QCommandLineParser>
#include <QString>
#include <optional>
#include <vector>

#include "core/Pose.h"

namespace retrace::app {

class Console;

/// Reads "X,Z,HEADING" (metres, metres, degrees).
std::optional<Pose2D> parsePose(const QString& text);

/// The value of a numeric option: its default when unset; nothing after printing
/// "retrace SUB: --name: expected a number ..." when it is not a number within [min, max].
std::optional<double> numberOption(const QCommandLineParser& parser, const QString& name,
                                   double defaultValue, double min, double max, Console& console);

/// The value of an option that counts something (a seed, trials, frames): its default when unset;
/// nothing after printing "--name: expected a whole number ..." when it is not an integer within
/// [min, max] ("1.5", "nan" and "1e3" are refused).
std::optional<qint64> integerOption(const QCommandLineParser& parser, const QString& name,
                                    qint64 defaultValue, qint64 min, qint64 max, Console& console);

/// The values of a comma-separated list of numbers, each finite and within [min, max]; an empty
/// list when unset; nothing after printing "--name: expected numbers ..." otherwise.
std::optional<std::vector<double>> numberListOption(const QCommandLineParser& parser,
                                                    const QString& name, double min, double max,
                                                    Console& console);

/// Why no file can be written at `path` (an --out FILE): its folder does not exist, is not a
/// folder or cannot be written; empty when writing may be tried. A bad path is the user's input
/// (exit 2), found before the work that would be lost.
QString outputFolderProblem(const QString& path);

/// True when no positional argument was given; false after printing "unexpected argument
/// 'FIRST'" (for a subcommand that takes options only).
bool noPositionalArguments(const QCommandLineParser& parser, Console& console);

/// The value of an option, or `fallback` when it is not given.
QString optionOr(const QCommandLineParser& parser, const QString& name, const QString& fallback);

/// Creates the folder an --out DIR names (and its parents); false after printing "--out: cannot
/// create the folder DIR".
bool createOutputFolder(const QString& path, Console& console);

/// The value of a required option; nothing after printing "--name is required".
std::optional<QString> requiredOption(const QCommandLineParser& parser, const QString& name,
                                      Console& console);

}  // namespace retrace::app
