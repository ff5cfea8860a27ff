#pragma once

#include <QPointF>
#include <QWidget>
#include <memory>
#include <vector>

#include "core/Pose.h"
#include "hardware/sim/MapGeometry.h"
#include "ui/widgets/RingBuffer.h"

namespace retrace::sim {
struct World;
}
namespace retrace::route {
struct Route;
}

namespace retrace::ui {

/// A top-down map of a simulated world (+x right, +z up): walls and boxes, the taught route and
/// its numbered waypoints, the robot's ground-truth pose and trail, and its odometry estimate.
/// Waypoint numbers that would overlap another number or dot on screen are left out, the target's
/// kept first, then the first and the last waypoint's; hovering a waypoint names it in a tooltip.
class SimMapView : public QWidget {
  Q_OBJECT

 public:
  explicit SimMapView(QWidget* parent = nullptr);
  ~SimMapView() override;

  void setWorld(const sim::World& world);
  void setRoute(const route::Route& route);
  void setTarget(int waypoint);
  /// The robot's poses after a step (ground truth when known, odometry always).
  void setRobot(const Pose2D& groundTruth, bool hasGroundTruth, const Pose2D& odometry);
  void clearTrail();
  QSize sizeHint() const override { return {360, 300}; }

  /// The waypoint labels drawn at the present size: (waypoint index, the label's rectangle).
  std::vector<std::pair<int, QRectF>> waypointLabels() const;
  /// The waypoint within a few pixels of `position` (widget coordinates), or -1.
  int waypointAt(const QPointF& position) const;

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;

 private:
  /// Where the floor lands in the widget at its present size.
  sim::MapFrame frame() const;
  QPointF toWidget(double x_m, double z_m) const;
  void drawRobot(class QPainter& p, const Pose2D& pose, const QColor& colour, bool filled) const;

  struct Segment {
    QPointF from, to;
  };
  std::vector<Segment> walls_;
  std::vector<QPolygonF> boxes_;
  std::vector<QPointF> waypoints_;
  QPointF routeStart_;
  bool hasRoute_ = false;
  int target_ = -1;
  /// The floor shown before a world with walls is set.
  static constexpr sim::MapBounds kNoWorld{-1, 1, -1, 1, false};
  sim::MapBounds bounds_ = kNoWorld;
  RingBuffer<QPointF> trail_;
  Pose2D truth_, odometry_;
  bool hasTruth_ = false, hasRobot_ = false;
  QString title_;
};

}  // namespace retrace::ui
