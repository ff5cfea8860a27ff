#include "ui/widgets/SegmentedLineSeries.h"

#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

namespace retrace::ui {

SegmentedLineSeries::SegmentedLineSeries(QChart* chart, QValueAxis* x, QValueAxis* y,
                                         const QString& name, const QPen& pen)
    : chart_(chart), x_(x), y_(y), name_(name), pen_(pen) {
  addSeries();
}

QLineSeries* SegmentedLineSeries::addSeries() {
  auto* series = new QLineSeries;
  series->setName(name_);
  series->setPen(pen_);
  series->setUseOpenGL(false);
  chart_->addSeries(series);
  series->attachAxis(x_);
  series->attachAxis(y_);
  if (!series_.empty()) {
    for (QLegendMarker* marker : chart_->legend()->markers(series)) marker->setVisible(false);
  }
  series_.push_back(series);
  return series;
}

void SegmentedLineSeries::setRuns(const std::vector<QList<QPointF>>& runs) {
  while (series_.size() < runs.size()) addSeries();
  for (std::size_t i = 0; i < series_.size(); ++i) {
    if (i < runs.size()) {
      series_[i]->replace(runs[i]);
    } else if (series_[i]->count() > 0) {
      series_[i]->clear();
    }
  }
  runs_ = 0;
  for (const QList<QPointF>& run : runs) runs_ += run.isEmpty() ? 0 : 1;
}

}  // namespace retrace::ui
