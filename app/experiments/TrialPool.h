#pragma once

#include <QString>
#include <QTextStream>
#include <functional>

namespace retrace::app {

/// Runs `count` independent trials on `jobs` worker threads. Each trial's result depends only on
/// its index (and the seed it derives from it), so the results are identical whatever `jobs` is.
/// Progress goes to `progress`: a bar with an ETA when it is a terminal, plain lines otherwise.
class TrialPool {
 public:
  TrialPool(int jobs, QTextStream& progress, bool terminal);

  /// Calls work(i) for i in [0, count), each exactly once, on the worker threads; returns when
  /// all are done. `work` must be thread-safe for distinct i (each writes only its own result).
  void run(const QString& title, int count, const std::function<void(int)>& work);

  /// All cores (at least 1).
  static int defaultJobs();

 private:
  int jobs_;
  QTextStream& progress_;
  bool terminal_;
};

}  // namespace retrace::app
