#include <QCoreApplication>
#include <QDir>
#include <QJsonDocument>
#include <QSaveFile>
#include <cmath>

#include "app/experiments/Experiments.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::app {

QStringList experimentNames() {
  return {QStringLiteral("table1"), QStringLiteral("table2"), QStringLiteral("table3"),
          QStringLiteral("fig6"), QStringLiteral("unseen")};
}

QString experimentDescription(const QString& name) {
  if (name == QLatin1String("table1")) {
    return QCoreApplication::translate(
        "Experiments",
        "multi-waypoint replays of hall-rectangle, hallway-l28, hallway-l35-similar");
  }
  if (name == QLatin1String("table2")) {
    return QCoreApplication::translate(
        "Experiments", "single-waypoint homing in homing-arena: mvh, evh, mvh-disp (30 trials)");
  }
  if (name == QLatin1String("table3")) {
    return QCoreApplication::translate(
        "Experiments", "office-u at 4-100 cm/s: mvh against qvn (3 trials per cell)");
  }
  if (name == QLatin1String("fig6")) {
    return QCoreApplication::translate("Experiments",
                                       "the mean |v - v'| field around a waypoint (pure geometry)");
  }
  if (name == QLatin1String("unseen")) {
    return QCoreApplication::translate(
        "Experiments", "generated buildings, taught and replayed, also under changed conditions");
  }
  return {};
}

std::optional<ExperimentFunction> experimentByName(const QString& name) {
  if (name == QLatin1String("table1")) return ExperimentFunction(runTable1);
  if (name == QLatin1String("table2")) return ExperimentFunction(runTable2);
  if (name == QLatin1String("table3")) return ExperimentFunction(runTable3);
  if (name == QLatin1String("fig6")) return ExperimentFunction(runFig6);
  if (name == QLatin1String("unseen")) return ExperimentFunction(runUnseen);
  return std::nullopt;
}

sim::SimTiming paperPlatformTiming(const QString& method) {
  sim::SimTiming t;
  if (method == QLatin1String("qvn")) {
    // KLT tracking of 50 corners is cheap: the webcam's 10 frames/s bound the loop; the command
    // leaves after the frame's transfer (~70 ms) and the tracking (~30 ms).
    t.control_period_s = 0.1;
    t.processing_latency_s = 0.1;
  } else {
    // SIFT on the GeForce G 105M plus matching and RANSAC on the Core 2 Duo: about 5 frames/s;
    // the command leaves ~0.2 s after the frame was exposed (transfer plus processing).
    t.control_period_s = 0.2;
    t.processing_latency_s = 0.2;
  }
  return t;
}

QJsonObject timingToJson(const sim::SimTiming& t) {
  return QJsonObject{{"control_period_s", t.control_period_s},
                     {"processing_latency_s", t.processing_latency_s}};
}

TrialOutcome outcomeOf(const homing::ReplayReport& report) {
  TrialOutcome o;
  o.report = report;
  o.runtime_s = report.duration_s;
  if (!report.waypoints.empty()) {
    const homing::WaypointResult& last = report.waypoints.back();
    if (last.lateral_error_m && last.forward_error_m) {
      o.lateral_m = *last.lateral_error_m;
      o.forward_m = *last.forward_error_m;
      o.heading_deg = last.heading_error_deg.value_or(0.0);
    }
    o.success = report.success && last.lateral_error_m && last.forward_error_m &&
                std::abs(o.lateral_m) < 0.17 && std::abs(o.forward_m) < 0.17;
  }
  return o;
}

bool writeJsonFile(const QString& path, const QJsonObject& json, QString* error) {
  return writeTextFile(path, QString::fromUtf8(QJsonDocument(json).toJson()), error);
}

bool writeTextFile(const QString& path, const QString& text, QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(text.toUtf8()) < 0 || !file.commit()) {
    if (error) *error = QStringLiteral("%1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

bool finishExperiment(const ExperimentOptions& options, const QString& name,
                      const QJsonObject& json, const QString& md, const QStringList& written,
                      ExperimentResult* result) {
  const QDir dir(options.outDir);
  const QString jsonPath = dir.filePath(name + QStringLiteral(".json"));
  const QString mdPath = dir.filePath(name + QStringLiteral(".md"));
  if (!writeJsonFile(jsonPath, json, &result->error) ||
      !writeTextFile(mdPath, md, &result->error)) {
    return false;
  }
  result->files = QStringList{jsonPath, mdPath} + written;
  *options.out << md;
  result->ok = true;
  return true;
}

std::optional<sim::World> loadExperimentWorld(const QString& name, QString* error) {
  sim::WorldError worldError;
  auto world = sim::loadWorld(name, &worldError);
  if (!world && error) *error = worldError.message();
  return world;
}

}  // namespace retrace::app
