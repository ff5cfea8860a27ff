#pragma once

#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "core/Pose.h"
#include "core/homing/Telemetry.h"

class QFile;
class QTextStream;

namespace retrace::homing {

/// A telemetry record with the poses known at that step (ground truth only in the simulator).
struct TelemetryRow {
  TelemetryRecord record;
  std::optional<Pose2D> groundTruth;
  std::optional<Pose2D> odometry;
};

/// The CSV header: column names with their units.
QString telemetryCsvHeader();

/// Streams telemetry rows to a CSV file, one row per homing step, flushed as it goes so that a
/// crash loses at most the last rows. When a write fails (a full disk) it writes nothing more,
/// and close() removes the file rather than leave a truncated one.
class TelemetryCsvWriter {
 public:
  TelemetryCsvWriter();
  ~TelemetryCsvWriter();
  /// Creates (truncates) the file and writes the header; false with *error on failure.
  bool open(const QString& path, QString* error);
  void write(const TelemetryRow& row);
  /// Flushes and closes the file; false with *error ("PATH: cannot be written: disk full; the
  /// partial file was removed") when any write failed.
  bool close(QString* error);

 private:
  void flush();

  std::unique_ptr<QFile> file_;
  std::unique_ptr<QTextStream> stream_;
  int unflushed_ = 0;
  QString failure_;  ///< why the first write failed; empty while all is well
};

/// Reads a telemetry CSV written by TelemetryCsvWriter; nothing with *error naming the line.
std::optional<std::vector<TelemetryRow>> readTelemetryCsv(const QString& path, QString* error);

}  // namespace retrace::homing
