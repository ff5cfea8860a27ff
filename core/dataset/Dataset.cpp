#include "core/dataset/Dataset.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTextStream>
#include <algorithm>
#include <cmath>
#include <functional>
#include <opencv2/imgcodecs.hpp>

#include "core/AtomicFile.h"
#include "core/InputFile.h"
#include "core/dataset/DatasetJson.h"
#include "core/vision/ImageDecoder.h"

namespace retrace::dataset {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(Dataset)
};

/// Reads a CSV with the given header; each data line's cells go to `row`, which returns an empty
/// string or the problem.
bool readCsv(const QString& path, const QString& header, bool required,
             const std::function<QString(const QStringList&)>& row, QString* error) {
  if (!QFile::exists(path) && !required) return true;
  QString problem;
  const auto bytes = readInputFile(path, input_limits::kTableBytes, &problem);
  if (!bytes) {
    if (error) *error = Tr::tr("%1: %2").arg(path, problem);
    return false;
  }
  QTextStream in(*bytes);
  if (in.readLine() != header) {
    if (error) *error = Tr::tr("%1:1: the header must be '%2'").arg(path, header);
    return false;
  }
  int line = 1;
  while (!in.atEnd()) {
    const QString text = in.readLine();
    ++line;
    if (text.isEmpty()) continue;
    const QString problem = row(text.split(QLatin1Char(',')));
    if (!problem.isEmpty()) {
      if (error) *error = Tr::tr("%1:%2: %3").arg(path).arg(line).arg(problem);
      return false;
    }
  }
  return true;
}

QString numbers(const QStringList& cells, int count, double* out) {
  if (cells.size() != count)
    return Tr::tr("expected %1 values, got %2").arg(count).arg(cells.size());
  for (int i = 0; i < count; ++i) {
    bool ok = false;
    out[i] = cells[i].toDouble(&ok);
    if (!ok || !std::isfinite(out[i]))
      return Tr::tr("value %1 '%2' is not a number").arg(i + 1).arg(cells[i]);
  }
  return {};
}

QString poses(const QStringList& cells, std::vector<PoseSample>* samples) {
  double v[4];
  const QString problem = numbers(cells, 4, v);
  if (!problem.isEmpty()) return problem;
  if (!samples->empty() && v[0] < samples->back().t_s) return Tr::tr("the time goes backwards");
  samples->push_back({v[0], {v[1], v[2], v[3]}});
  return {};
}
}  // namespace

cv::Mat Dataset::loadImage(size_t index, QString* error) const {
  if (index >= frames.size()) {
    if (error) *error = Tr::tr("%1: no frame %2").arg(path).arg(index);
    return {};
  }
  const QString file =
      QDir(path).filePath(QStringLiteral("%1/%2").arg(files::kImages, frames[index].file));
  QString problem;
  cv::Mat image = vision::readImageFile(file, cv::IMREAD_UNCHANGED, &problem);
  if (image.empty()) {
    if (error) *error = Tr::tr("%1: %2").arg(file, problem);
  }
  return image;
}

std::optional<Dataset> readDataset(const QString& path, QString* error) {
  Dataset d;
  d.path = path;
  const QDir dir(path);
  if (!dir.exists()) {
    if (error) *error = Tr::tr("%1: no such folder").arg(path);
    return std::nullopt;
  }
  if (!readDatasetInfo(dir.filePath(files::kInfo), &d.info, error)) return std::nullopt;
  const bool ok =
      readCsv(
          dir.filePath(files::kFrames), "seq,t_s,file", true,
          [&](const QStringList& cells) -> QString {
            if (cells.size() != 3) return Tr::tr("expected seq,t_s,file");
            bool okSeq = false, okT = false;
            FrameRecord f{cells[0].toULongLong(&okSeq), cells[1].toDouble(&okT), cells[2]};
            if (!okSeq || !okT) return Tr::tr("seq and t_s must be numbers");
            if (f.file.isEmpty() || f.file.contains(QLatin1Char('/')) ||
                f.file.contains(QLatin1String(".."))) {
              return Tr::tr("'%1' is not a file name in images/").arg(f.file);
            }
            if (!d.frames.empty() &&
                !(f.t_s >= d.frames.back().t_s && f.seq > d.frames.back().seq)) {
              return Tr::tr("frames must be in order of time and sequence number");
            }
            d.frames.push_back(f);
            return {};
          },
          error) &&
      readCsv(
          dir.filePath(files::kOdometry), "t_s,x_m,z_m,heading_deg", true,
          [&](const QStringList& c) { return poses(c, &d.odometry); }, error) &&
      readCsv(
          dir.filePath(files::kGroundTruth), "t_s,x_m,z_m,heading_deg", false,
          [&](const QStringList& c) { return poses(c, &d.groundTruth); }, error) &&
      readCsv(
          dir.filePath(files::kCommands), "t_s,v_mps,w_dps", true,
          [&](const QStringList& c) -> QString {
            double v[3];
            const QString problem = numbers(c, 3, v);
            if (problem.isEmpty()) d.commands.push_back({v[0], v[1], v[2]});
            return problem;
          },
          error);
  if (!ok) return std::nullopt;
  if (QFile::exists(dir.filePath(files::kTelemetry))) {
    auto rows = homing::readTelemetryCsv(dir.filePath(files::kTelemetry), error);
    if (!rows) return std::nullopt;
    d.telemetry = std::move(*rows);
  }
  return d;
}

std::optional<Pose2D> poseAt(const std::vector<PoseSample>& samples, double t_s) {
  if (samples.empty()) return std::nullopt;
  auto it = std::upper_bound(samples.begin(), samples.end(), t_s,
                             [](double t, const PoseSample& s) { return t < s.t_s; });
  if (it == samples.begin()) return samples.front().pose;
  return std::prev(it)->pose;
}

bool writeTumTrajectory(const QString& path, const std::vector<PoseSample>& samples,
                        QString* error) {
  QByteArray bytes;
  QTextStream out(&bytes);
  out.setRealNumberPrecision(9);
  out << "# timestamp tx ty tz qx qy qz qw\n";
  for (const PoseSample& s : samples) {
    const double half = s.pose.heading_deg * M_PI / 360.0;
    out << QString::number(s.t_s, 'f', 6) << ' ' << s.pose.x_m << ' ' << 0.0 << ' ' << s.pose.z_m
        << ' ' << 0.0 << ' ' << std::sin(half) << ' ' << 0.0 << ' ' << std::cos(half) << '\n';
  }
  out.flush();
  return writeFileAtomically(path, bytes, error);
}

}  // namespace retrace::dataset
