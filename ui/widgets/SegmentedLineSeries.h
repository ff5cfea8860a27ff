#pragma once

#include <QColor>
#include <QList>
#include <QPen>
#include <QPointF>
#include <QString>
#include <vector>

class QChart;
class QLineSeries;
class QValueAxis;

namespace retrace::ui {

/// One plotted quantity drawn as separate lines where its data breaks off (a pause, a stop): a
/// QLineSeries joins all its points, so each run gets a series of its own, made as needed and
/// reused. Only the first is in the legend.
class SegmentedLineSeries {
 public:
  SegmentedLineSeries(QChart* chart, QValueAxis* x, QValueAxis* y, const QString& name,
                      const QPen& pen);

  /// The runs to draw; the series left over are emptied.
  void setRuns(const std::vector<QList<QPointF>>& runs);
  /// The runs drawn now (the non-empty series).
  int runCount() const { return runs_; }
  /// The series of run `i` (i < runCount()).
  QLineSeries* series(int i) const { return series_[std::size_t(i)]; }
  /// The series in the legend.
  QLineSeries* first() const { return series_.front(); }

 private:
  QLineSeries* addSeries();

  QChart* chart_;
  QValueAxis* x_;
  QValueAxis* y_;
  QString name_;
  QPen pen_;
  std::vector<QLineSeries*> series_;
  int runs_ = 0;
};

}  // namespace retrace::ui
