#include "core/baselines/QvnMilestones.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

#include "core/StrictJson.h"

namespace retrace::baselines {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(QvnMilestones)
};
double rounded(double v) { return std::round(v * 100.0) / 100.0; }
}  // namespace

QString QvnMilestones::toJsonText() const {
  QJsonArray segments;
  for (const QvnSegment& s : this->segments) {
    QJsonArray features;
    for (size_t i = 0; i < s.start_px.size() && i < s.end_px.size(); ++i) {
      features.append(QJsonArray{rounded(s.start_px[i].x), rounded(s.start_px[i].y),
                                 rounded(s.end_px[i].x), rounded(s.end_px[i].y)});
    }
    segments.append(QJsonObject{{"curvature_per_m", s.curvature_per_m},
                                {"duration_s", s.duration_s},
                                {"features", features}});
  }
  return QString::fromUtf8(
      QJsonDocument(QJsonObject{{"segments", segments}}).toJson(QJsonDocument::Compact));
}

std::optional<QvnMilestones> QvnMilestones::fromJsonText(const QString& text, QString* error) {
  const auto fail = [&](const QString& why) -> std::optional<QvnMilestones> {
    if (error) *error = Tr::tr("teaching.qvn_segments: %1").arg(why);
    return std::nullopt;
  };
  StrictJsonError jsonError;
  const std::optional<QJsonObject> root = parseStrictJsonObject(text.toUtf8(), &jsonError);
  if (!root) {
    if (jsonError.kind != StrictJsonError::Kind::Syntax) return fail(jsonError.located());
    return fail(
        Tr::tr("not valid JSON at character %1: %2").arg(jsonError.offset).arg(jsonError.problem));
  }
  const QJsonValue segments = root->value("segments");
  if (!segments.isArray()) return fail(Tr::tr("'segments' must be an array"));
  QvnMilestones m;
  int index = 0;
  for (const QJsonValue& v : segments.toArray()) {
    const QJsonObject o = v.toObject();
    if (!v.isObject() || !o.value("features").isArray() || !o.value("curvature_per_m").isDouble() ||
        !o.value("duration_s").isDouble()) {
      return fail(
          Tr::tr("segment %1: expected curvature_per_m, duration_s and features").arg(index));
    }
    QvnSegment s;
    s.curvature_per_m = o.value("curvature_per_m").toDouble();
    s.duration_s = o.value("duration_s").toDouble();
    if (!(s.duration_s > 0.0)) {
      return fail(Tr::tr("segment %1: duration_s must be more than 0 s, got %2")
                      .arg(index)
                      .arg(s.duration_s));
    }
    for (const QJsonValue& f : o.value("features").toArray()) {
      const QJsonArray a = f.toArray();
      if (a.size() != 4)
        return fail(Tr::tr("segment %1: a feature must be [u0, v0, u1, v1]").arg(index));
      for (const QJsonValue& c : a) {
        if (!c.isDouble()) {
          return fail(Tr::tr("segment %1: a feature's coordinates must be numbers").arg(index));
        }
      }
      s.start_px.emplace_back(float(a[0].toDouble()), float(a[1].toDouble()));
      s.end_px.emplace_back(float(a[2].toDouble()), float(a[3].toDouble()));
    }
    m.segments.push_back(std::move(s));
    ++index;
  }
  return m;
}

}  // namespace retrace::baselines
