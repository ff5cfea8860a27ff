#include "ui/widgets/ReplaySummary.h"

#include <QCoreApplication>
#include <QStringList>

#include "core/homing/ReplayReport.h"

namespace retrace::ui {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(ReplaySummary)
};
}  // namespace

int reachedWaypoints(const homing::ReplayReport& report) {
  int reached = 0;
  for (const homing::WaypointResult& w : report.waypoints) reached += w.reached ? 1 : 0;
  return reached;
}

QString replaySummaryHtml(const homing::ReplayReport& report) {
  QString text =
      report.success
          ? Tr::tr("<b>Route finished.</b> ")
          : Tr::tr("<b>The replay did not finish:</b> %1. ").arg(report.failure.toHtmlEscaped());
  text += Tr::tr("Duration %1 s, distance %2 m, %3 of %4 waypoints reached.")
              .arg(report.duration_s, 0, 'f', 1)
              .arg(report.distance_m, 0, 'f', 2)
              .arg(reachedWaypoints(report))
              .arg(report.waypoints.size());
  QStringList errors;
  for (const homing::WaypointResult& w : report.waypoints) {
    if (w.reached && w.lateral_error_m && w.forward_error_m) {
      errors << Tr::tr("%1: %2/%3 cm")
                    .arg(w.index + 1)
                    .arg(*w.lateral_error_m * 100, 0, 'f', 1)
                    .arg(*w.forward_error_m * 100, 0, 'f', 1);
    }
  }
  if (!errors.isEmpty()) {
    text += QStringLiteral("<br>") +
            Tr::tr("Errors (lateral/forward): %1").arg(errors.join(QStringLiteral(", ")));
  }
  return text;
}

}  // namespace retrace::ui
