#include "ui/widgets/JoystickPad.h"

#include <QMouseEvent>
#include <QPainter>
#include <cmath>

namespace retrace::ui {

JoystickPad::JoystickPad(QWidget* parent) : QWidget(parent) {
  setMinimumSize(120, 120);
  setToolTip(tr("Drag to drive; let go to stop."));
}

double JoystickPad::radius() const { return std::min(width(), height()) / 2.0 - 12.0; }

void JoystickPad::setFromPosition(const QPointF& position) {
  const QPointF centre = rect().center();
  QPointF d((position.x() - centre.x()) / radius(), -(position.y() - centre.y()) / radius());
  const double length = std::hypot(d.x(), d.y());
  if (length > 1.0) d /= length;
  deflection_ = d;
  update();
  emit moved(d.x(), d.y());
}

void JoystickPad::mousePressEvent(QMouseEvent* event) { setFromPosition(event->position()); }
void JoystickPad::mouseMoveEvent(QMouseEvent* event) { setFromPosition(event->position()); }

void JoystickPad::mouseReleaseEvent(QMouseEvent*) {
  deflection_ = {};
  update();
  emit moved(0.0, 0.0);
}

void JoystickPad::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QPointF c = QRectF(rect()).center();
  const double r = radius();
  p.setPen(QPen(QColor(120, 120, 130), 2));
  p.setBrush(QColor(60, 60, 68));
  p.drawEllipse(c, r, r);
  p.setPen(QPen(QColor(90, 90, 100), 1, Qt::DashLine));
  p.drawLine(QPointF(c.x() - r, c.y()), QPointF(c.x() + r, c.y()));
  p.drawLine(QPointF(c.x(), c.y() - r), QPointF(c.x(), c.y() + r));
  const QPointF knob(c.x() + deflection_.x() * r, c.y() - deflection_.y() * r);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(80, 160, 230));
  p.drawEllipse(knob, 18, 18);
}

}  // namespace retrace::ui
