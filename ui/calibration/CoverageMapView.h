#pragma once

#include <QWidget>

namespace retrace::calibration {
class CalibrationCoverage;
}

namespace retrace::ui {

/// Draws a CalibrationCoverage: the image's area as a grid, each cell shaded by how many corners
/// were captured in it, empty cells outlined in red, and the share covered.
class CoverageMapView : public QWidget {
  Q_OBJECT

 public:
  explicit CoverageMapView(const calibration::CalibrationCoverage* coverage,
                           QWidget* parent = nullptr);
  void setCoverage(const calibration::CalibrationCoverage* coverage);
  QSize sizeHint() const override { return {240, 180}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  const calibration::CalibrationCoverage* coverage_;
};

}  // namespace retrace::ui
