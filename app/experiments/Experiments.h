#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QTextStream>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/homing/ReplayReport.h"
#include "core/homing/TelemetryCsv.h"
#include "hardware/sim/SimTiming.h"
#include "hardware/sim/World.h"

namespace retrace::app {

/// How `retrace experiment` was asked to run.
struct ExperimentOptions {
  QString outDir;
  int trials = -1;  ///< < 0: the experiment's default
  int worlds = -1;  ///< unseen: generated worlds (< 0: 50)
  std::uint64_t seed = 1;
  int jobs = 1;
  std::vector<double> speeds_mps;   ///< table3: the replay speeds (empty: the paper's and 1 m/s)
  QTextStream* progress = nullptr;  ///< progress bar or lines (stderr)
  bool terminal = false;            ///< progress is a terminal
  QTextStream* out = nullptr;       ///< the summary (stdout)
};

/// What an experiment wrote, or why it could not.
struct ExperimentResult {
  bool ok = false;
  bool badInput = false;  ///< exit code 2 instead of 1
  QString error;
  QStringList files;
};

using ExperimentFunction = std::function<ExperimentResult(const ExperimentOptions&)>;

/// "table1", "table2", "table3", "fig6", "unseen".
QStringList experimentNames();
/// The experiment's one-line description (translated); empty for an unknown name.
QString experimentDescription(const QString& name);
std::optional<ExperimentFunction> experimentByName(const QString& name);

ExperimentResult runTable1(const ExperimentOptions& options);
ExperimentResult runTable2(const ExperimentOptions& options);
ExperimentResult runTable3(const ExperimentOptions& options);
ExperimentResult runFig6(const ExperimentOptions& options);
ExperimentResult runUnseen(const ExperimentOptions& options);

/// The latency model of the paper's platform (a 2009 laptop, Core 2 Duo P7450, SIFT on the GPU,
/// a USB webcam and a serial link to the robot's DSP), per method: see
/// docs/reproducing-the-paper.md. The robot adds its own actuation latency (RobotSpec).
sim::SimTiming paperPlatformTiming(const QString& method);
QJsonObject timingToJson(const sim::SimTiming& timing);

/// One replay in an experiment and what it measured at its last waypoint.
struct TrialOutcome {
  homing::ReplayReport report;
  bool success = false;  ///< the replay succeeded and the last waypoint is within 17 cm
  double lateral_m = 0, forward_m = 0, heading_deg = 0, runtime_s = 0;
  std::vector<homing::TelemetryRow> telemetry;  ///< only when asked for
};

/// The outcome of a report, success meaning: the replay succeeded and the last waypoint's
/// position errors are within the paper's 17 cm.
TrialOutcome outcomeOf(const homing::ReplayReport& report);

/// Writes JSON (indented) or text atomically; false with *error.
bool writeJsonFile(const QString& path, const QJsonObject& json, QString* error);
bool writeTextFile(const QString& path, const QString& text, QString* error);
/// Ends an experiment that has saved its other files (`written`, plots and CSVs): writes NAME.json
/// and NAME.md into options.outDir, lists every file in result->files (the JSON and the table
/// first), prints the table and sets result->ok. False with result->error when a write fails.
bool finishExperiment(const ExperimentOptions& options, const QString& name,
                      const QJsonObject& json, const QString& md, const QStringList& written,
                      ExperimentResult* result);
/// Loads a built-in world; nothing with *error.
std::optional<sim::World> loadExperimentWorld(const QString& name, QString* error);

}  // namespace retrace::app
