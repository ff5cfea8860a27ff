#pragma once

#include <QString>

namespace retrace::homing {
struct ReplayReport;
}

namespace retrace::ui {

/// The summary an operator reads when a replay ends, in rich text: finished or why not, the
/// duration, the distance, the waypoints reached and, where ground truth exists, each reached
/// waypoint's lateral and forward error.
QString replaySummaryHtml(const homing::ReplayReport& report);

/// How many of the report's waypoints were reached.
int reachedWaypoints(const homing::ReplayReport& report);

}  // namespace retrace::ui
