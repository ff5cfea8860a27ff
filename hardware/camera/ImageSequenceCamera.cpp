#include "hardware/camera/ImageSequenceCamera.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTextStream>
#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "core/InputFile.h"
#include "core/NaturalSort.h"
#include "core/vision/ImageDecoder.h"

namespace retrace::hw {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(ImageSequenceCamera)
};
}  // namespace

ImageSequenceCamera::ImageSequenceCamera(QString folder, double fps, QObject* parent)
    : StreamCamera(parent), folder_(std::move(folder)), fps_(fps > 0.0 ? fps : 10.0) {}

QString ImageSequenceCamera::uri() const { return QStringLiteral("images:") + folder_; }

bool ImageSequenceCamera::open(QString* error) {
  close();
  resetStats();
  const QDir dir(folder_);
  if (!dir.exists()) {
    if (error) *error = Tr::tr("%1: no such folder").arg(folder_);
    return false;
  }
  files_ = dir.entryList({"*.png", "*.jpg", "*.jpeg", "*.bmp", "*.pgm", "*.ppm", "*.tif", "*.tiff"},
                         QDir::Files);
  sortNaturally(files_);
  if (files_.isEmpty()) {
    if (error) *error = Tr::tr("%1: the folder holds no images").arg(folder_);
    return false;
  }
  times_s_.clear();
  const QString timesPath = dir.filePath("times.txt");
  if (QFile::exists(timesPath) && !readTimes(timesPath, error)) return false;
  format_ = {0, 0, fps_};
  next_ = 0;
  seq_ = 0;
  open_ = true;
  return true;
}

bool ImageSequenceCamera::readTimes(const QString& path, QString* error) {
  QString problem;
  const auto bytes = readInputFile(path, input_limits::kTableBytes, &problem);
  if (!bytes) {
    if (error) *error = Tr::tr("%1: %2").arg(path, problem);
    return false;
  }
  QTextStream in(*bytes);
  int lineNumber = 0;
  while (!in.atEnd()) {
    const QString line = in.readLine().section(QLatin1Char('#'), 0, 0).trimmed();
    ++lineNumber;
    if (line.isEmpty()) continue;
    const QStringList cells = line.split(QRegularExpression(QStringLiteral("[\\s,]+")));
    bool ok = false;
    const double t = cells.last().toDouble(&ok);
    const size_t index = times_s_.size();
    if (!ok || cells.size() > 2) {
      if (error) *error = Tr::tr("%1:%2: expected 'NAME T_S' or 'T_S'").arg(path).arg(lineNumber);
      return false;
    }
    if (index >= size_t(files_.size())) {
      if (error) {
        *error = Tr::tr("%1:%2: more times than the %3 images")
                     .arg(path)
                     .arg(lineNumber)
                     .arg(files_.size());
      }
      return false;
    }
    if (cells.size() == 2 && cells.first() != files_[int(index)]) {
      if (error) {
        *error = Tr::tr("%1:%2: names '%3', but image %4 is '%5'")
                     .arg(path)
                     .arg(lineNumber)
                     .arg(cells.first())
                     .arg(index)
                     .arg(files_[int(index)]);
      }
      return false;
    }
    if (!times_s_.empty() && !(t > times_s_.back())) {
      if (error) {
        *error = Tr::tr("%1:%2: the time %3 s does not increase").arg(path).arg(lineNumber).arg(t);
      }
      return false;
    }
    times_s_.push_back(t);
  }
  if (times_s_.size() != size_t(files_.size())) {
    if (error) {
      *error =
          Tr::tr("%1: %2 times for %3 images").arg(path).arg(times_s_.size()).arg(files_.size());
    }
    return false;
  }
  return true;
}

void ImageSequenceCamera::close() { open_ = false; }

std::optional<Frame> ImageSequenceCamera::grab() {
  if (!open_) return std::nullopt;
  while (next_ < size_t(files_.size())) {
    const size_t index = next_++;
    const QString path = QDir(folder_).filePath(files_[int(index)]);
    Frame frame;
    QString problem;
    frame.image = vision::readImageFile(path, cv::IMREAD_UNCHANGED, &problem);
    if (frame.image.empty()) {
      ++stats_.dropped;
      report(Tr::tr("%1: %2; skipped").arg(path, problem));
      continue;
    }
    if (frame.image.depth() != CV_8U ||
        (frame.image.channels() != 1 && frame.image.channels() != 3)) {
      ++stats_.dropped;
      report(Tr::tr("%1: not a readable 8-bit grey or colour image; skipped").arg(path));
      continue;
    }
    frame.t_s = times_s_.empty() ? double(index) / fps_ : times_s_[index];
    frame.seq = seq_++;
    if (format_.width == 0) {
      format_.width = frame.image.cols;
      format_.height = frame.image.rows;
    }
    ++stats_.delivered;
    return frame;
  }
  atEnd_ = true;
  return std::nullopt;
}

CameraModel ImageSequenceCamera::model() const { return modelOrNominal(320, 240); }

}  // namespace retrace::hw
