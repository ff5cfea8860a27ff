#pragma once

#include <QString>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "core/dataset/Dataset.h"

namespace retrace::dataset {

struct DatasetRecorderSettings {
  /// Frames waiting for the disk beyond this are dropped (and counted): the caller never waits.
  int max_queued_frames = 64;
  /// For runs in simulated time, where waiting for the disk stalls no robot: addFrame() waits for
  /// room instead of dropping, so the dataset holds every frame whatever the host's load.
  bool wait_when_full = false;
  /// Stop the recording when the dataset would grow beyond this many bytes (0: no limit), exactly
  /// as when the disk is full.
  std::int64_t max_bytes = 0;
};

/// Records a run as a dataset (docs/dataset-format.md) on a background thread. Every add*() only
/// queues and returns at once, from the control loop's thread. When writing fails (a full disk,
/// the size limit) the recording stops, failure() says why, and the add*() calls become no-ops:
/// the run itself goes on.
class DatasetRecorder {
 public:
  explicit DatasetRecorder(DatasetRecorderSettings settings = {});
  ~DatasetRecorder();
  DatasetRecorder(const DatasetRecorder&) = delete;
  DatasetRecorder& operator=(const DatasetRecorder&) = delete;

  /// Creates the folder's layout (an existing dataset there is refused) and starts the writer.
  bool open(const QString& folder, const DatasetInfo& info, QString* error);

  void addFrame(const cv::Mat& image, double t_s, std::uint64_t seq);
  void addOdometry(double t_s, const Pose2D& pose);
  void addCommand(double t_s, double v_mps, double w_dps);
  void addGroundTruth(double t_s, const Pose2D& pose);
  void addTelemetry(const homing::TelemetryRow& row);

  /// False once the recording stopped on a failure (or was never opened).
  bool recording() const { return open_ && !failed_; }
  /// Why the recording stopped; empty while it goes well.
  QString failure() const;
  std::uint64_t framesWritten() const { return framesWritten_; }
  /// Frames dropped because the disk could not keep up.
  std::uint64_t framesDropped() const { return framesDropped_; }

  /// Writes what is queued, closes the files and completes dataset.json; false with *error when
  /// the recording failed at any point (what was written up to then stays readable).
  bool finish(QString* error);

 private:
  struct Item;
  struct Files;
  void run();
  void write(Item& item);
  void stopWithFailure(const QString& message);
  void push(Item item);

  DatasetRecorderSettings settings_;
  QString folder_;
  DatasetInfo info_;
  std::unique_ptr<Files> files_;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable room_;
  std::deque<Item> queue_;
  int queuedFrames_ = 0;
  bool stopping_ = false;
  bool open_ = false;
  std::atomic<bool> failed_{false};
  QString failure_;
  std::atomic<std::uint64_t> framesWritten_{0};
  std::atomic<std::uint64_t> framesDropped_{0};
  std::int64_t bytes_ = 0;
};

}  // namespace retrace::dataset
