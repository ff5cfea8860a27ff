#include "app/experiments/TrialPool.h"

#include <QCoreApplication>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <thread>
#include <vector>

namespace retrace::app {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(TrialPool)
};

QString duration(double s) {
  const int total = int(s + 0.5);
  if (total >= 3600) {
    return QStringLiteral("%1:%2:%3")
        .arg(total / 3600)
        .arg(total / 60 % 60, 2, 10, QLatin1Char('0'))
        .arg(total % 60, 2, 10, QLatin1Char('0'));
  }
  return QStringLiteral("%1:%2").arg(total / 60).arg(total % 60, 2, 10, QLatin1Char('0'));
}
}  // namespace

TrialPool::TrialPool(int jobs, QTextStream& progress, bool terminal)
    : jobs_(std::max(1, jobs)), progress_(progress), terminal_(terminal) {}

int TrialPool::defaultJobs() { return std::max(1, int(std::thread::hardware_concurrency())); }

void TrialPool::run(const QString& title, int count, const std::function<void(int)>& work) {
  if (count <= 0) return;
  // One OpenCV thread per trial worker: the trials are the parallelism, and SIFT's own
  // parallel_for_ would only compete with them.
  const int previousThreads = cv::getNumThreads();
  cv::setNumThreads(1);
  std::atomic<int> next{0};
  std::mutex mutex;
  std::condition_variable changed;
  int done = 0;
  const auto started = std::chrono::steady_clock::now();
  const int workers = std::min(jobs_, count);
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) {
    threads.emplace_back([&] {
      for (int i = next++; i < count; i = next++) {
        work(i);
        std::lock_guard lock(mutex);
        ++done;
        changed.notify_all();
      }
    });
  }
  int reported = -1;
  std::unique_lock lock(mutex);
  while (true) {
    changed.wait_for(lock, std::chrono::seconds(1));
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const double eta = done > 0 ? elapsed / done * (count - done) : 0.0;
    if (terminal_) {
      const int width = 30;
      const int filled = width * done / count;
      progress_ << '\r' << title << " [" << QString(filled, QLatin1Char('#'))
                << QString(width - filled, QLatin1Char('.')) << "] " << done << '/' << count << "  "
                << Tr::tr("elapsed %1").arg(duration(elapsed));
      if (done > 0 && done < count) progress_ << "  " << Tr::tr("ETA %1").arg(duration(eta));
      progress_ << "   ";
      if (done == count) progress_ << '\n';
      progress_.flush();
    } else if (done != reported) {
      progress_ << Tr::tr("%1: %2/%3 trials done, %4 elapsed")
                       .arg(title)
                       .arg(done)
                       .arg(count)
                       .arg(duration(elapsed));
      if (done > 0 && done < count) progress_ << ", " << Tr::tr("ETA %1").arg(duration(eta));
      progress_ << Qt::endl;
      reported = done;
    }
    if (done == count) break;
  }
  lock.unlock();
  for (std::thread& t : threads) t.join();
  cv::setNumThreads(previousThreads);
}

}  // namespace retrace::app
