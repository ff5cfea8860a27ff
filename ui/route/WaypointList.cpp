#include "ui/route/WaypointList.h"

#include <QTimer>
#include <algorithm>

#include "ui/ImageConversion.h"

namespace retrace::ui {

QString waypointKindLabel(route::WaypointKind kind) {
  switch (kind) {
    case route::WaypointKind::Intermediate:
      return WaypointList::tr("Intermediate");
    case route::WaypointKind::Stop:
      return WaypointList::tr("Stop");
    case route::WaypointKind::Final:
      return WaypointList::tr("Final");
  }
  return {};
}

WaypointList::WaypointList(QWidget* parent) : QListWidget(parent) {
  setObjectName(QStringLiteral("waypointList"));
  setIconSize(QSize(96, 72));
  setSelectionMode(QAbstractItemView::SingleSelection);
  setDragDropMode(QAbstractItemView::InternalMove);
  setDefaultDropAction(Qt::MoveAction);
  connect(model(), &QAbstractItemModel::rowsMoved, this,
          [this](const QModelIndex&, int start, int, const QModelIndex&, int row) {
            if (rebuilding_) return;
            const int to = row > start ? row - 1 : row;
            // After the view has finished its drop: the document's answer rebuilds the list.
            QTimer::singleShot(0, this, [this, start, to] { emit moveRequested(start, to); });
          });
}

void WaypointList::showRoute(const route::Route& route, int current) {
  rebuilding_ = true;
  clear();
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    const route::Waypoint& w = route.waypoints[i];
    const QImage thumb =
        matToQImage(w.image).scaled(96, 72, Qt::KeepAspectRatio, Qt::SmoothTransformation);
    QString text = tr("%1  %2\nx %3 m, z %4 m, %5°")
                       .arg(i + 1)
                       .arg(waypointKindLabel(w.kind))
                       .arg(w.odometry.x_m, 0, 'f', 2)
                       .arg(w.odometry.z_m, 0, 'f', 2)
                       .arg(w.odometry.heading_deg, 0, 'f', 0);
    if (!w.notes.isEmpty()) text += QLatin1Char('\n') + w.notes.section(QLatin1Char('\n'), 0, 0);
    auto* item = new QListWidgetItem(QIcon(QPixmap::fromImage(thumb)), text);
    item->setToolTip(w.notes);
    addItem(item);
  }
  const int n = count();
  rebuilding_ = false;
  if (n > 0) setCurrentRow(std::clamp(current, 0, n - 1));
}

}  // namespace retrace::ui
