#pragma once

#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/CameraModel.h"
#include "core/Pose.h"
#include "core/homing/TelemetryCsv.h"

namespace cv {
class Mat;
}

namespace retrace::dataset {

/// What a recording is of (dataset.json).
struct DatasetInfo {
  QString source;  ///< e.g. "sim-replay", "teach", "replay"
  QString camera_uri;
  CameraModel camera;
  QString world;  ///< the simulated world, empty for a real robot
  QString route;  ///< the route replayed, if any
  QString notes;
  friend bool operator==(const DatasetInfo&, const DatasetInfo&) = default;
};

/// One recorded image: images/<file>, captured at t_s.
struct FrameRecord {
  std::uint64_t seq = 0;
  double t_s = 0.0;
  QString file;  ///< relative to the dataset's images/ folder
  friend bool operator==(const FrameRecord&, const FrameRecord&) = default;
};

struct PoseSample {
  double t_s = 0.0;
  Pose2D pose;
  friend bool operator==(const PoseSample&, const PoseSample&) = default;
};

struct CommandSample {
  double t_s = 0.0;
  double v_mps = 0.0;
  double w_dps = 0.0;
  friend bool operator==(const CommandSample&, const CommandSample&) = default;
};

/// A recorded run as read back (images stay on disk; loadImage reads one).
struct Dataset {
  QString path;
  DatasetInfo info;
  std::vector<FrameRecord> frames;
  std::vector<PoseSample> odometry;
  std::vector<CommandSample> commands;
  std::vector<PoseSample> groundTruth;  ///< empty unless simulated
  std::vector<homing::TelemetryRow> telemetry;

  /// The image of frames[index], as recorded (grey or BGR); empty with *error when unreadable.
  cv::Mat loadImage(size_t index, QString* error) const;
};

/// The file names of the layout (docs/dataset-format.md).
namespace files {
inline constexpr const char* kInfo = "dataset.json";
inline constexpr const char* kImages = "images";
inline constexpr const char* kFrames = "frames.csv";
inline constexpr const char* kOdometry = "odometry.csv";
inline constexpr const char* kCommands = "commands.csv";
inline constexpr const char* kGroundTruth = "ground_truth.csv";
inline constexpr const char* kTelemetry = "telemetry.csv";
}  // namespace files

/// Reads a dataset folder; nothing with *error naming the file, the line and the problem.
std::optional<Dataset> readDataset(const QString& path, QString* error);

/// The latest sample at or before t_s (the first one before any), nothing when there are none.
std::optional<Pose2D> poseAt(const std::vector<PoseSample>& samples, double t_s);

/// Writes poses in the TUM format (`timestamp tx ty tz qx qy qz qw`, one per line): x and z on
/// the ground, y = 0 up the camera's y axis, the heading as a rotation about y (heading 0 looks
/// along +z, +90° along +x). False with *error on failure.
bool writeTumTrajectory(const QString& path, const std::vector<PoseSample>& samples,
                        QString* error);

}  // namespace retrace::dataset
