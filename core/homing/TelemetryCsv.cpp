#include "core/homing/TelemetryCsv.h"

#include <QCoreApplication>
#include <QFile>
#include <QLocale>
#include <QTextStream>
#include <cerrno>

#include "core/WriteFailure.h"

#include "core/InputFile.h"

namespace retrace::homing {

namespace {
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(TelemetryCsv)
};

const char* const kColumns[] = {
    "t_s",           "state",      "waypoint",         "matches", "inliers",
    "mean_du_px",    "mean_dv_px", "phi_deg",          "v_mps",   "w_dps",
    "processing_ms", "arrived",    "gt_x_m",           "gt_z_m",  "gt_heading_deg",
    "odom_x_m",      "odom_z_m",   "odom_heading_deg", "yaw_deg", "arrival_signal_px"};
constexpr int kColumnCount = int(sizeof(kColumns) / sizeof(kColumns[0]));

QString number(double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); }

void appendPose(QStringList& cells, const std::optional<Pose2D>& pose) {
  if (pose) {
    cells << number(pose->x_m) << number(pose->z_m) << number(pose->heading_deg);
  } else {
    cells << QString() << QString() << QString();
  }
}

std::optional<HomingState> parseState(const QString& name) {
  for (HomingState s :
       {HomingState::Search, HomingState::Approach, HomingState::Align, HomingState::Odometry,
        HomingState::Recover, HomingState::Finished, HomingState::Lost, HomingState::Stopped}) {
    if (name == QLatin1String(homingStateName(s))) return s;
  }
  return std::nullopt;
}
}  // namespace

QString telemetryCsvHeader() {
  QStringList names;
  for (const char* c : kColumns) names << QLatin1String(c);
  return names.join(QLatin1Char(','));
}

TelemetryCsvWriter::TelemetryCsvWriter() = default;
TelemetryCsvWriter::~TelemetryCsvWriter() { close(nullptr); }

bool TelemetryCsvWriter::open(const QString& path, QString* error) {
  file_ = std::make_unique<QFile>(path);
  if (!file_->open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
    if (error) *error = QStringLiteral("%1: %2").arg(path, file_->errorString());
    file_.reset();
    return false;
  }
  stream_ = std::make_unique<QTextStream>(file_.get());
  failure_.clear();
  *stream_ << telemetryCsvHeader() << '\n';
  flush();
  return true;
}

void TelemetryCsvWriter::flush() {
  errno = 0;
  stream_->flush();
  if (failure_.isEmpty() &&
      (file_->error() != QFileDevice::NoError || stream_->status() != QTextStream::Ok)) {
    failure_ = writeFailureReason(*file_, errno);
  }
}

void TelemetryCsvWriter::write(const TelemetryRow& row) {
  if (!stream_ || !failure_.isEmpty()) return;
  const TelemetryRecord& r = row.record;
  QStringList cells{number(r.t_s),
                    QLatin1String(homingStateName(r.state)),
                    QString::number(r.waypoint),
                    QString::number(r.matches),
                    QString::number(r.inliers),
                    number(r.mean_du_px),
                    number(r.mean_dv_px),
                    number(r.phi_deg),
                    number(r.v_mps),
                    number(r.w_dps),
                    number(r.processing_ms),
                    r.arrived ? QStringLiteral("1") : QStringLiteral("0")};
  appendPose(cells, row.groundTruth);
  appendPose(cells, row.odometry);
  cells << number(r.yaw_deg) << number(r.arrival_signal_px);
  *stream_ << cells.join(QLatin1Char(',')) << '\n';
  if (++unflushed_ >= 10) {
    flush();
    unflushed_ = 0;
  }
}

bool TelemetryCsvWriter::close(QString* error) {
  if (!file_) return true;
  if (failure_.isEmpty()) flush();
  stream_.reset();
  errno = 0;
  file_->close();
  if (failure_.isEmpty() && file_->error() != QFileDevice::NoError) {
    failure_ = writeFailureReason(*file_, errno);
  }
  const QString path = file_->fileName();
  file_.reset();
  if (failure_.isEmpty()) return true;
  // A truncated telemetry.csv reads as a shorter run; no file says plainly that there is none.
  QFile::remove(path);
  if (error) {
    *error = Tr::tr("%1: cannot be written: %2; the partial file was removed").arg(path, failure_);
  }
  return false;
}

std::optional<std::vector<TelemetryRow>> readTelemetryCsv(const QString& path, QString* error) {
  QString problem;
  const auto bytes = readInputFile(path, input_limits::kTableBytes, &problem);
  if (!bytes) {
    if (error) *error = QStringLiteral("%1: %2").arg(path, problem);
    return std::nullopt;
  }
  QTextStream in(*bytes);
  const QString header = in.readLine();
  if (header != telemetryCsvHeader()) {
    if (error) *error = Tr::tr("%1: line 1: not a Retrace telemetry header").arg(path);
    return std::nullopt;
  }
  std::vector<TelemetryRow> rows;
  int lineNo = 1;
  while (!in.atEnd()) {
    const QString line = in.readLine();
    ++lineNo;
    if (line.isEmpty()) continue;
    const QStringList c = line.split(QLatin1Char(','));
    const auto fail = [&](const QString& what) {
      if (error) *error = Tr::tr("%1: line %2: %3").arg(path).arg(lineNo).arg(what);
      return std::nullopt;
    };
    if (c.size() != kColumnCount) {
      return fail(Tr::tr("expected %1 columns, got %2").arg(kColumnCount).arg(c.size()));
    }
    TelemetryRow row;
    TelemetryRecord& r = row.record;
    bool ok = true;
    const auto num = [&](int i) {
      bool good = false;
      const double v = c[i].toDouble(&good);
      ok = ok && good;
      return v;
    };
    r.t_s = num(0);
    const auto state = parseState(c[1]);
    if (!state) return fail(Tr::tr("state: unknown state '%1'").arg(c[1]));
    r.state = *state;
    r.waypoint = int(num(2));
    r.matches = int(num(3));
    r.inliers = int(num(4));
    r.mean_du_px = num(5);
    r.mean_dv_px = num(6);
    r.phi_deg = num(7);
    r.v_mps = num(8);
    r.w_dps = num(9);
    r.processing_ms = num(10);
    r.arrived = c[11] == QLatin1String("1");
    for (int base : {12, 15}) {
      if (c[base].isEmpty()) continue;
      const Pose2D pose{num(base), num(base + 1), num(base + 2)};
      (base == 12 ? row.groundTruth : row.odometry) = pose;
    }
    r.yaw_deg = num(18);
    r.arrival_signal_px = num(19);
    if (!ok) return fail(Tr::tr("a number could not be read"));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace retrace::homing
