#include "ui/route/WaypointList.h"

#include <QScrollBar>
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
  int widest_px = 0;  // the number, the kind and the pose, whatever the language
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
    for (const QString& line : text.split(QLatin1Char('\n'))) {
      widest_px = std::max(widest_px, fontMetrics().horizontalAdvance(line));
    }
    if (!w.notes.isEmpty()) text += QLatin1Char('\n') + w.notes.section(QLatin1Char('\n'), 0, 0);
    auto* item = new QListWidgetItem(QIcon(QPixmap::fromImage(thumb)), text);
    item->setToolTip(w.notes);
    addItem(item);
  }
  // Wide enough that no pose is cut (a translation may be wider than English); notes may be.
  const int chrome_px = std::max(iconSize().width(), 96) + 3 * spacing() + 2 * frameWidth() +
                        verticalScrollBar()->sizeHint().width() + 24;
  setMinimumWidth(std::min(560, widest_px + chrome_px));
  const int n = count();
  rebuilding_ = false;
  if (n > 0) setCurrentRow(std::clamp(current, 0, n - 1));
}

}  // namespace retrace::ui
