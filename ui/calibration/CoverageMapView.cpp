#include "ui/calibration/CoverageMapView.h"

#include <QPainter>

#include "core/calibration/CalibrationCoverage.h"

namespace retrace::ui {

CoverageMapView::CoverageMapView(const calibration::CalibrationCoverage* coverage, QWidget* parent)
    : QWidget(parent), coverage_(coverage) {
  setMinimumSize(160, 120);
  setToolTip(
      tr("Where the board's corners have been captured: cover the whole image, edges and "
         "corners included."));
}

void CoverageMapView::setCoverage(const calibration::CalibrationCoverage* coverage) {
  coverage_ = coverage;
  update();
}

void CoverageMapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  if (!coverage_ || coverage_->imageSize().width <= 0) return;
  // Keep the image's aspect ratio inside the widget.
  const double aspect = double(coverage_->imageSize().width) / coverage_->imageSize().height;
  QRectF area(0, 0, width(), width() / aspect);
  if (area.height() > height() - 20) area = QRectF(0, 0, (height() - 20) * aspect, height() - 20);
  const double cw = area.width() / coverage_->columns();
  const double ch = area.height() / coverage_->rows();
  const int most = std::max(1, coverage_->maxCount());
  for (int r = 0; r < coverage_->rows(); ++r) {
    for (int c = 0; c < coverage_->columns(); ++c) {
      const QRectF cell(area.left() + c * cw, area.top() + r * ch, cw, ch);
      const int n = coverage_->count(c, r);
      if (n > 0) {
        const int shade = 60 + 160 * n / most;
        p.fillRect(cell, QColor(30, shade, 60));
        p.setPen(QColor(20, 20, 20));
      } else {
        p.fillRect(cell, QColor(40, 40, 40));
        p.setPen(QColor(200, 60, 60));
      }
      p.drawRect(cell.adjusted(0.5, 0.5, -0.5, -0.5));
    }
  }
  p.setPen(palette().windowText().color());
  p.drawText(QRectF(0, area.bottom() + 2, width(), 18), Qt::AlignLeft | Qt::AlignVCenter,
             tr("%1% covered, %n view(s)", nullptr, coverage_->views())
                 .arg(qRound(100.0 * coverage_->coveredFraction())));
}

}  // namespace retrace::ui
