#include "core/dataset/DatasetRecorder.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QLocale>
#include <opencv2/imgcodecs.hpp>

#include "core/Logging.h"
#include "core/dataset/DatasetJson.h"

namespace retrace::dataset {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(DatasetRecorder)
};

QByteArray number(double v) { return QByteArray::number(v, 'g', QLocale::FloatingPointShortest); }

QByteArray poseLine(double t_s, const Pose2D& p) {
  return number(t_s) + ',' + number(p.x_m) + ',' + number(p.z_m) + ',' + number(p.heading_deg) +
         '\n';
}
}  // namespace

struct DatasetRecorder::Item {
  enum Kind { Frame, Odometry, Command, GroundTruth, Telemetry } kind = Frame;
  cv::Mat image;
  double t_s = 0.0;
  std::uint64_t seq = 0;
  Pose2D pose;
  double v_mps = 0.0;
  double w_dps = 0.0;
  homing::TelemetryRow row;
};

struct DatasetRecorder::Files {
  QFile frames;
  QFile odometry;
  QFile commands;
  QFile groundTruth;
  homing::TelemetryCsvWriter telemetry;
  bool telemetryOpen = false;
};

DatasetRecorder::DatasetRecorder(DatasetRecorderSettings settings) : settings_(settings) {}

DatasetRecorder::~DatasetRecorder() { finish(nullptr); }

bool DatasetRecorder::open(const QString& folder, const DatasetInfo& info, QString* error) {
  auto fail = [error](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (open_) return fail(Tr::tr("%1: the recorder is already recording").arg(folder));
  QDir dir(folder);
  if (QFile::exists(dir.filePath(files::kInfo))) {
    return fail(Tr::tr("%1: already holds a dataset; choose an empty folder").arg(folder));
  }
  if (!QDir().mkpath(dir.filePath(files::kImages))) {
    return fail(Tr::tr("%1: cannot create the folder").arg(dir.filePath(files::kImages)));
  }
  folder_ = folder;
  info_ = info;
  files_ = std::make_unique<Files>();
  const std::pair<QFile*, QByteArray> csvs[] = {
      {&files_->frames, "seq,t_s,file\n"},
      {&files_->odometry, "t_s,x_m,z_m,heading_deg\n"},
      {&files_->commands, "t_s,v_mps,w_dps\n"},
  };
  const char* names[] = {files::kFrames, files::kOdometry, files::kCommands};
  for (int i = 0; i < 3; ++i) {
    QFile& f = *csvs[i].first;
    f.setFileName(dir.filePath(names[i]));
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(csvs[i].second) < 0) {
      return fail(Tr::tr("%1: cannot be written: %2").arg(f.fileName(), f.errorString()));
    }
  }
  QString jsonError;
  if (!writeDatasetInfo(dir.filePath(files::kInfo), info_, completionJson(false, 0, 0, {}),
                        &jsonError)) {
    return fail(jsonError);
  }
  open_ = true;
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
  return true;
}

void DatasetRecorder::push(Item item) {
  if (!open_ || failed_) return;
  {
    std::unique_lock lock(mutex_);
    if (stopping_) return;
    if (item.kind == Item::Frame) {
      if (settings_.wait_when_full) {
        room_.wait(lock, [this] {
          return stopping_ || failed_ || queuedFrames_ < settings_.max_queued_frames;
        });
        if (stopping_ || failed_) return;
      }
      if (queuedFrames_ >= settings_.max_queued_frames) {
        ++framesDropped_;
        return;
      }
      ++queuedFrames_;
    }
    queue_.push_back(std::move(item));
  }
  wake_.notify_one();
}

void DatasetRecorder::addFrame(const cv::Mat& image, double t_s, std::uint64_t seq) {
  Item item;
  item.kind = Item::Frame;
  item.image = image.clone();  // the caller may reuse its buffer
  item.t_s = t_s;
  item.seq = seq;
  push(std::move(item));
}

void DatasetRecorder::addOdometry(double t_s, const Pose2D& pose) {
  Item item;
  item.kind = Item::Odometry;
  item.t_s = t_s;
  item.pose = pose;
  push(std::move(item));
}

void DatasetRecorder::addCommand(double t_s, double v_mps, double w_dps) {
  Item item;
  item.kind = Item::Command;
  item.t_s = t_s;
  item.v_mps = v_mps;
  item.w_dps = w_dps;
  push(std::move(item));
}

void DatasetRecorder::addGroundTruth(double t_s, const Pose2D& pose) {
  Item item;
  item.kind = Item::GroundTruth;
  item.t_s = t_s;
  item.pose = pose;
  push(std::move(item));
}

void DatasetRecorder::addTelemetry(const homing::TelemetryRow& row) {
  Item item;
  item.kind = Item::Telemetry;
  item.row = row;
  push(std::move(item));
}

QString DatasetRecorder::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

void DatasetRecorder::stopWithFailure(const QString& message) {
  {
    std::lock_guard lock(mutex_);
    if (failed_) return;
    failure_ = message;
    failed_ = true;
    queue_.clear();
    queuedFrames_ = 0;
  }
  room_.notify_all();
  qCWarning(lcCore).noquote() << message;
}

void DatasetRecorder::run() {
  for (;;) {
    std::deque<Item> batch;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty() && stopping_) return;
      batch.swap(queue_);
      queuedFrames_ = 0;
    }
    room_.notify_all();
    for (Item& item : batch) {
      if (failed_) break;
      write(item);
    }
    if (failed_) continue;
    for (QFile* f : {&files_->frames, &files_->odometry, &files_->commands, &files_->groundTruth}) {
      if (f->isOpen() && !f->flush()) {
        stopWithFailure(Tr::tr("%1: writing failed (%2); the recording stopped")
                            .arg(f->fileName(), f->errorString()));
        break;
      }
    }
  }
}

void DatasetRecorder::write(Item& item) {
  QDir dir(folder_);
  auto writeBytes = [&](QFile& file, const QByteArray& bytes) {
    if (settings_.max_bytes > 0 && bytes_ + bytes.size() > settings_.max_bytes) {
      stopWithFailure(Tr::tr("%1: the recording reached its limit of %2 bytes (as on a full disk); "
                             "it stopped after %3 frames")
                          .arg(folder_)
                          .arg(settings_.max_bytes)
                          .arg(framesWritten_));
      return false;
    }
    if (file.write(bytes) != bytes.size()) {
      stopWithFailure(Tr::tr("%1: writing failed (%2); the recording stopped after %3 frames")
                          .arg(file.fileName(), file.errorString())
                          .arg(framesWritten_));
      return false;
    }
    bytes_ += bytes.size();
    return true;
  };

  switch (item.kind) {
    case Item::Frame: {
      const QString name = QStringLiteral("%1.png").arg(item.seq, 6, 10, QLatin1Char('0'));
      std::vector<uchar> png;
      try {
        cv::imencode(".png", item.image, png);
      } catch (const cv::Exception& ex) {
        stopWithFailure(Tr::tr("%1: frame %2 cannot be encoded: %3")
                            .arg(folder_)
                            .arg(item.seq)
                            .arg(QString::fromStdString(ex.msg).simplified()));
        return;
      }
      QFile image(dir.filePath(QStringLiteral("%1/%2").arg(files::kImages, name)));
      if (!image.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        stopWithFailure(Tr::tr("%1: cannot be written (%2); the recording stopped")
                            .arg(image.fileName(), image.errorString()));
        return;
      }
      if (!writeBytes(image, QByteArray(reinterpret_cast<const char*>(png.data()),
                                        qsizetype(png.size())))) {
        return;
      }
      if (!image.flush()) {
        stopWithFailure(Tr::tr("%1: writing failed (%2); the recording stopped")
                            .arg(image.fileName(), image.errorString()));
        return;
      }
      image.close();
      if (!writeBytes(files_->frames, QByteArray::number(quint64(item.seq)) + ',' +
                                          number(item.t_s) + ',' + name.toUtf8() + '\n')) {
        return;
      }
      ++framesWritten_;
      return;
    }
    case Item::Odometry:
      writeBytes(files_->odometry, poseLine(item.t_s, item.pose));
      return;
    case Item::GroundTruth:
      if (!files_->groundTruth.isOpen()) {
        files_->groundTruth.setFileName(dir.filePath(files::kGroundTruth));
        if (!files_->groundTruth.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
            !writeBytes(files_->groundTruth, "t_s,x_m,z_m,heading_deg\n")) {
          stopWithFailure(
              Tr::tr("%1: cannot be written (%2); the recording stopped")
                  .arg(files_->groundTruth.fileName(), files_->groundTruth.errorString()));
          return;
        }
      }
      writeBytes(files_->groundTruth, poseLine(item.t_s, item.pose));
      return;
    case Item::Command:
      writeBytes(files_->commands,
                 number(item.t_s) + ',' + number(item.v_mps) + ',' + number(item.w_dps) + '\n');
      return;
    case Item::Telemetry:
      if (!files_->telemetryOpen) {
        QString error;
        if (!files_->telemetry.open(dir.filePath(files::kTelemetry), &error)) {
          stopWithFailure(Tr::tr("%1; the recording stopped").arg(error));
          return;
        }
        files_->telemetryOpen = true;
      }
      files_->telemetry.write(item.row);
      return;
  }
}

bool DatasetRecorder::finish(QString* error) {
  if (!open_) {
    if (error) *error = failure();
    return false;
  }
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  room_.notify_all();
  if (thread_.joinable()) thread_.join();
  open_ = false;
  for (QFile* f : {&files_->frames, &files_->odometry, &files_->commands, &files_->groundTruth}) {
    if (f->isOpen() && !f->flush() && !failed_) {
      stopWithFailure(Tr::tr("%1: writing failed (%2)").arg(f->fileName(), f->errorString()));
    }
    f->close();
  }
  if (files_->telemetryOpen) {
    QString closeError;
    if (!files_->telemetry.close(&closeError) && !failed_) {
      stopWithFailure(Tr::tr("%1; the recording is incomplete").arg(closeError));
    }
    files_->telemetryOpen = false;
  }
  const QString why = failure();
  QString jsonError;
  // After a full disk this may fail too; dataset.json then keeps its first version.
  writeDatasetInfo(QDir(folder_).filePath(files::kInfo), info_,
                   completionJson(!failed_, framesWritten_, framesDropped_, why), &jsonError);
  if (failed_) {
    if (error) *error = why;
    return false;
  }
  return true;
}

}  // namespace retrace::dataset
