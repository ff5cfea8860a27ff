#pragma once

#include <memory>

class QThread;

namespace retrace::ui {

class RigWorker;

/// Owns one RigWorker on its own QThread. shutdown() asks the worker to stop the robot and let go
/// of the rig, then waits a bounded time for the thread to end; nothing calls terminate().
class WorkerThread {
 public:
  WorkerThread();
  ~WorkerThread();
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;

  /// Moves `worker` to a new thread, starts it and queues RigWorker::initialize().
  void start(std::unique_ptr<RigWorker> worker);
  RigWorker* worker() const { return worker_; }
  bool running() const { return worker_ != nullptr; }
  /// Stops the worker and its thread; false when the thread did not end within `timeout_ms`
  /// (the worker is then left alone rather than killed).
  bool shutdown(int timeout_ms = 5000);

 private:
  std::unique_ptr<QThread> thread_;
  RigWorker* worker_ = nullptr;
};

}  // namespace retrace::ui
