#pragma once

#include <QPointF>
#include <QWidget>

namespace retrace::ui {

/// An on-screen joystick: drag the knob; it springs back to the centre when released, which is
/// "stop". Emits the deflection in [-1, 1]: x > 0 right (turn right), y > 0 up (forward).
class JoystickPad : public QWidget {
  Q_OBJECT

 public:
  explicit JoystickPad(QWidget* parent = nullptr);
  QPointF deflection() const { return deflection_; }
  QSize sizeHint() const override { return {180, 180}; }

 signals:
  void moved(double x, double y);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  void setFromPosition(const QPointF& position);
  double radius() const;

  QPointF deflection_;
};

}  // namespace retrace::ui
