#include "ui/widgets/SimMapView.h"

#include <QHelpEvent>
#include <QPainter>
#include <QPolygonF>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "core/route/Route.h"
#include "hardware/sim/MapGeometry.h"
#include "hardware/sim/World.h"
#include "hardware/sim/WorldTitle.h"

namespace retrace::ui {

SimMapView::SimMapView(QWidget* parent) : QWidget(parent), trail_(20000) {
  setMinimumSize(200, 160);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

SimMapView::~SimMapView() = default;

void SimMapView::setWorld(const sim::World& world) {
  walls_.clear();
  boxes_.clear();
  title_ = sim::worldTitle(world);
  sim::MapBounds bounds;
  for (const sim::Wall& w : world.walls) {
    walls_.push_back({QPointF(w.from.x, w.from.z), QPointF(w.to.x, w.to.z)});
    bounds.add(w.from.x, w.from.z);
    bounds.add(w.to.x, w.to.z);
  }
  for (const sim::Box& b : world.boxes) {
    QPolygonF poly;
    for (const sim::Vec2& corner : sim::boxCorners(b)) poly << QPointF(corner.x, corner.z);
    boxes_.push_back(poly);
  }
  bounds_ = bounds.empty ? kNoWorld : bounds;
  trail_.clear();
  update();
}

void SimMapView::setRoute(const route::Route& route) {
  waypoints_.clear();
  for (const route::Waypoint& w : route.waypoints) {
    const Pose2D p = w.groundTruth.value_or(w.odometry);
    waypoints_.emplace_back(p.x_m, p.z_m);
  }
  hasRoute_ = !waypoints_.empty();
  target_ = -1;
  update();
}

void SimMapView::setTarget(int waypoint) {
  if (waypoint == target_) return;
  target_ = waypoint;
  update();
}

void SimMapView::setRobot(const Pose2D& groundTruth, bool hasGroundTruth, const Pose2D& odometry) {
  truth_ = groundTruth;
  hasTruth_ = hasGroundTruth;
  odometry_ = odometry;
  hasRobot_ = true;
  const QPointF p = hasGroundTruth ? QPointF(groundTruth.x_m, groundTruth.z_m)
                                   : QPointF(odometry.x_m, odometry.z_m);
  if (trail_.empty() || std::hypot(trail_.back().x() - p.x(), trail_.back().y() - p.y()) > 0.02) {
    trail_.push(p);
  }
  update();
}

void SimMapView::clearTrail() {
  trail_.clear();
  update();
}

sim::MapFrame SimMapView::frame() const {
  const double margin = 0.5;
  const double w = bounds_.maxX - bounds_.minX + 2 * margin;
  const double h = bounds_.maxZ - bounds_.minZ + 2 * margin;
  const double scale = std::min((width() - 10) / w, (height() - 24) / h);
  const double ox = (width() - w * scale) / 2, oy = 20 + (height() - 20 - h * scale) / 2;
  return {bounds_, margin, scale, ox, oy};
}

QPointF SimMapView::toWidget(double x_m, double z_m) const {
  const sim::MapPixel p = frame().toPixel(x_m, z_m);
  return {p.x_px, p.y_px};
}

std::vector<std::pair<int, QRectF>> SimMapView::waypointLabels() const {
  std::vector<std::pair<int, QRectF>> labels;
  const int n = int(waypoints_.size());
  if (n == 0) return labels;
  // The target first (always named), then the ends, then the others in order: each is kept where
  // it overlaps no label kept before it and no waypoint's dot.
  std::vector<int> order;
  if (target_ >= 0 && target_ < n) order.push_back(target_);
  for (int i : {0, n - 1}) {
    if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
  }
  for (int i = 1; i < n - 1; ++i) {
    if (i != target_) order.push_back(i);
  }
  std::vector<QPointF> dots;
  for (const QPointF& q : waypoints_) dots.push_back(toWidget(q.x(), q.y()));
  const QFontMetricsF metrics(font());
  for (int i : order) {
    const QString text = QString::number(i + 1);
    const QPointF dot = dots[size_t(i)];
    const double w = metrics.horizontalAdvance(text), h = metrics.height();
    // Beside the dot, up right first; then above, below and to the left of it (a horizontal run
    // of waypoints has no room beside them).
    const QPointF topLefts[] = {dot + QPointF(7, -5 - metrics.ascent()),
                                dot + QPointF(-w / 2, -8 - h), dot + QPointF(-w / 2, 8),
                                dot + QPointF(-7 - w, -5 - metrics.ascent())};
    for (const QPointF& topLeft : topLefts) {
      const QRectF rect(topLeft, QSizeF(w, h));
      const bool clash =
          std::any_of(labels.begin(), labels.end(),
                      [&](const auto& kept) { return kept.second.intersects(rect); }) ||
          std::any_of(dots.begin(), dots.end(),
                      [&](const QPointF& d) { return rect.adjusted(-3, -3, 3, 3).contains(d); });
      if (!clash) {
        labels.emplace_back(i, rect);
        break;
      }
    }
    if (i == target_ && (labels.empty() || labels.back().first != i)) {
      labels.emplace_back(i, QRectF(topLefts[0], QSizeF(w, h)));  // the target is always named
    }
  }
  return labels;
}

int SimMapView::waypointAt(const QPointF& position) const {
  int best = -1;
  double bestDistance = 8.0;  // px
  for (int i = 0; i < int(waypoints_.size()); ++i) {
    const QPointF d = toWidget(waypoints_[size_t(i)].x(), waypoints_[size_t(i)].y()) - position;
    const double distance = std::hypot(d.x(), d.y());
    if (distance <= bestDistance) {
      best = i;
      bestDistance = distance;
    }
  }
  return best;
}

bool SimMapView::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const int i = waypointAt(help->pos());
    if (i >= 0) {
      QToolTip::showText(help->globalPos(),
                         tr("Waypoint %1 of %2").arg(i + 1).arg(waypoints_.size()), this);
    } else {
      QToolTip::hideText();
      event->ignore();
    }
    return true;
  }
  return QWidget::event(event);
}

void SimMapView::drawRobot(QPainter& p, const Pose2D& pose, const QColor& colour,
                           bool filled) const {
  const QPointF c = toWidget(pose.x_m, pose.z_m);
  const double h = pose.heading_deg * M_PI / 180.0;  // 0 looks along +z, grows clockwise
  const QPointF tip = toWidget(pose.x_m + 0.35 * std::sin(h), pose.z_m + 0.35 * std::cos(h));
  p.setPen(QPen(colour, 2));
  p.setBrush(filled ? QBrush(colour) : QBrush(Qt::NoBrush));
  p.drawEllipse(c, 6, 6);
  p.drawLine(c, tip);
}

void SimMapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(250, 250, 247));
  p.setPen(QColor(60, 60, 60));
  p.drawText(QRect(4, 2, width() - 8, 18), Qt::AlignLeft, title_);
  p.setPen(QPen(QColor(50, 50, 60), 3));
  for (const Segment& s : walls_) {
    p.drawLine(toWidget(s.from.x(), s.from.y()), toWidget(s.to.x(), s.to.y()));
  }
  p.setPen(QPen(QColor(120, 90, 60), 1));
  p.setBrush(QColor(200, 170, 130));
  for (const QPolygonF& box : boxes_) {
    QPolygonF w;
    for (const QPointF& q : box) w << toWidget(q.x(), q.y());
    p.drawPolygon(w);
  }
  if (hasRoute_) {
    QPolygonF line;
    for (const QPointF& q : waypoints_) line << toWidget(q.x(), q.y());
    p.setPen(QPen(QColor(70, 130, 220), 2, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(line);
    for (int i = 0; i < int(line.size()); ++i) {
      const bool isTarget = i == target_;
      p.setPen(QPen(QColor(30, 80, 180), 1));
      p.setBrush(isTarget ? QColor(255, 170, 0) : QColor(120, 170, 240));
      p.drawEllipse(line[i], isTarget ? 7 : 5, isTarget ? 7 : 5);
    }
    p.setPen(QColor(20, 40, 90));
    for (const auto& [i, rect] : waypointLabels()) {
      p.drawText(rect.bottomLeft() - QPointF(0, QFontMetricsF(font()).descent()),
                 QString::number(i + 1));
    }
  }
  if (trail_.size() > 1) {
    QPolygonF trail;
    for (std::size_t i = 0; i < trail_.size(); ++i) {
      trail << toWidget(trail_.at(i).x(), trail_.at(i).y());
    }
    p.setPen(QPen(QColor(40, 170, 80), 2));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(trail);
  }
  if (hasRobot_) {
    drawRobot(p, odometry_, QColor(150, 150, 150), false);
    if (hasTruth_) drawRobot(p, truth_, QColor(20, 140, 60), true);
  }
  p.setPen(QColor(90, 90, 90));
  p.drawText(QRect(4, height() - 18, width() - 8, 16), Qt::AlignRight,
             tr("green: ground truth and trail · grey: odometry · blue: taught route"));
}

}  // namespace retrace::ui
