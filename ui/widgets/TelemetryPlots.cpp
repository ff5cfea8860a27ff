#include "ui/widgets/TelemetryPlots.h"

#include <QTimer>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "ui/widgets/PlotScale.h"
#include "ui/widgets/SegmentedLineSeries.h"

namespace retrace::ui {

namespace {
constexpr std::size_t kCapacity = 6000;  // 10 minutes at 10 Hz
constexpr int kRepaintInterval_ms = 34;  // < 30 Hz
constexpr int kMaxTicks = 6;

/// Round ticks at the multiples of `range.step`.
void applyRange(QValueAxis* axis, const PlotAxisRange& range) {
  axis->setRange(range.min, range.max);
  axis->setTickAnchor(0.0);
  axis->setTickInterval(range.step);
}

bool endsRun(homing::HomingState state) {
  return state == homing::HomingState::Stopped || state == homing::HomingState::Lost ||
         state == homing::HomingState::Finished;
}

QValueAxis* makeAxis(const QString& name, const QString& title) {
  auto* axis = new QValueAxis;
  axis->setObjectName(name);
  axis->setTitleText(title);
  axis->setLabelFormat(QStringLiteral("%.0f"));
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setMinorTickCount(0);
  axis->setTruncateLabels(false);  // "-40", not "…", when the plot is narrow
  return axis;
}
}  // namespace

TelemetryPlots::TelemetryPlots(QWidget* parent)
    : QWidget(parent), samples_(kCapacity), timer_(new QTimer(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  matches_ = makeChart(QStringLiteral("matchesChart"), tr("Matches and inliers"), tr("count"));
  dv_ = makeChart(QStringLiteral("dvChart"), tr("Mean |Δv|"), tr("px"));
  motion_ = makeChart(QStringLiteral("motionChart"), tr("φ, speed and turn rate"), tr("cm/s, °/s"));
  phiAxis_ = makeAxis(QStringLiteral("phiAxis"), tr("φ (deg)"));
  phiAxis_->setGridLineVisible(false);  // the left axis draws the grid
  motion_.chart->addAxis(phiAxis_, Qt::AlignRight);
  matchSeries_ = addLine(matches_, matches_.y, tr("matches"), QColor(90, 150, 230));
  inlierSeries_ = addLine(matches_, matches_.y, tr("inliers"), QColor(40, 180, 90));
  dvSeries_ = addLine(dv_, dv_.y, tr("mean |Δv|"), QColor(230, 140, 40));
  thresholdSeries_ = new QLineSeries;
  thresholdSeries_->setName(tr("arrival threshold"));
  thresholdSeries_->setPen(QPen(QColor(200, 60, 60), 1, Qt::DashLine));
  dv_.chart->addSeries(thresholdSeries_);
  thresholdSeries_->attachAxis(dv_.x);
  thresholdSeries_->attachAxis(dv_.y);
  arrivalSeries_ = new QScatterSeries;
  arrivalSeries_->setName(tr("arrival"));
  arrivalSeries_->setMarkerSize(9);
  arrivalSeries_->setColor(QColor(200, 40, 160));
  dv_.chart->addSeries(arrivalSeries_);
  arrivalSeries_->attachAxis(dv_.x);
  arrivalSeries_->attachAxis(dv_.y);
  speedSeries_ = addLine(motion_, motion_.y, tr("speed (cm/s)"), QColor(40, 160, 200));
  turnSeries_ = addLine(motion_, motion_.y, tr("turn rate (deg/s)"), QColor(220, 90, 60));
  phiSeries_ = addLine(motion_, phiAxis_, tr("φ (deg)"), QColor(140, 90, 220));
  for (Chart* c : {&matches_, &dv_, &motion_}) layout->addWidget(c->view);
  timer_->setInterval(kRepaintInterval_ms);
  connect(timer_, &QTimer::timeout, this, [this] {
    if (dirty_) refresh();
  });
  timer_->start();
  refresh();
}

TelemetryPlots::~TelemetryPlots() = default;

TelemetryPlots::Chart TelemetryPlots::makeChart(const QString& name, const QString& title,
                                                const QString& yTitle) {
  Chart c;
  c.chart = new QChart;
  c.chart->setObjectName(name);
  c.chart->setTitle(title);
  c.chart->setMargins(QMargins(2, 2, 2, 2));
  c.chart->legend()->setAlignment(Qt::AlignRight);
  c.chart->setAnimationOptions(QChart::NoAnimation);
  c.x = makeAxis(QStringLiteral("timeAxis"), tr("t (s)"));
  c.y = makeAxis(QStringLiteral("valueAxis"), yTitle);
  c.chart->addAxis(c.x, Qt::AlignBottom);
  c.chart->addAxis(c.y, Qt::AlignLeft);
  c.view = new QChartView(c.chart);
  c.view->setObjectName(name + QStringLiteral("View"));
  c.view->setRenderHint(QPainter::Antialiasing, false);
  c.view->setMinimumHeight(160);  // the vertical axis titles fit
  return c;
}

std::unique_ptr<SegmentedLineSeries> TelemetryPlots::addLine(Chart& chart, QValueAxis* y,
                                                             const QString& name,
                                                             const QColor& colour) {
  return std::make_unique<SegmentedLineSeries>(chart.chart, chart.x, y, name, QPen(colour, 2));
}

void TelemetryPlots::append(const homing::TelemetryRecord& record) {
  samples_.push(record);
  dirty_ = true;
}

void TelemetryPlots::clear() {
  samples_.clear();
  dirty_ = true;
  refresh();
}

void TelemetryPlots::setArrivalThreshold(double threshold_px) {
  threshold_px_ = threshold_px;
  dirty_ = true;
}

void TelemetryPlots::setWindow(double window_s) {
  window_s_ = std::max(5.0, window_s);
  dirty_ = true;
}

void TelemetryPlots::setShownFields(bool inliers, bool phi, bool arrivalThreshold) {
  showInliers_ = inliers;
  showPhi_ = phi;
  showThreshold_ = arrivalThreshold;
  phiAxis_->setVisible(phi);
  dirty_ = true;
}

void TelemetryPlots::refresh() {
  dirty_ = false;
  const double tEnd = samples_.empty() ? window_s_ : std::max(window_s_, samples_.back().t_s);
  const double tStart = tEnd - window_s_;
  std::vector<const homing::TelemetryRecord*> shown;
  std::vector<double> times;
  std::vector<bool> ends;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const homing::TelemetryRecord& r = samples_.at(i);
    if (r.t_s < tStart) continue;
    shown.push_back(&r);
    times.push_back(r.t_s);
    ends.push_back(endsRun(r.state));
  }
  const auto runs = continuousRuns(times, ends);
  const auto runsOf = [&](auto value) {
    std::vector<QList<QPointF>> lines;
    for (const auto& [first, last] : runs) {
      QList<QPointF> line;
      for (std::size_t i = first; i < last; ++i) line << QPointF(times[i], value(*shown[i]));
      lines.push_back(std::move(line));
    }
    return lines;
  };
  using Record = homing::TelemetryRecord;
  matchSeries_->setRuns(runsOf([](const Record& r) { return double(r.matches); }));
  inlierSeries_->setRuns(showInliers_ ? runsOf([](const Record& r) { return double(r.inliers); })
                                      : std::vector<QList<QPointF>>{});
  dvSeries_->setRuns(runsOf([](const Record& r) { return r.mean_dv_px; }));
  phiSeries_->setRuns(showPhi_ ? runsOf([](const Record& r) { return r.phi_deg; })
                               : std::vector<QList<QPointF>>{});
  speedSeries_->setRuns(runsOf([](const Record& r) { return r.v_mps * 100.0; }));
  turnSeries_->setRuns(runsOf([](const Record& r) { return r.w_dps; }));

  QList<QPointF> arrivals;
  double maxCount = 10.0, maxDv = 2.0, maxMotion = 2.0, minPhi = 0.0, maxPhi = 0.0;
  for (const Record* r : shown) {
    if (r->arrived) arrivals << QPointF(r->t_s, r->mean_dv_px);
    maxCount = std::max({maxCount, double(r->matches), showInliers_ ? double(r->inliers) : 0.0});
    maxDv = std::max(maxDv, r->mean_dv_px);
    maxMotion = std::max({maxMotion, std::abs(r->v_mps * 100.0), std::abs(r->w_dps)});
    minPhi = std::min(minPhi, r->phi_deg);
    maxPhi = std::max(maxPhi, r->phi_deg);
  }
  arrivalSeries_->replace(arrivals);
  if (showThreshold_) {
    maxDv = std::max(maxDv, threshold_px_ * 1.5);
    thresholdSeries_->replace({QPointF(tStart, threshold_px_), QPointF(tEnd, threshold_px_)});
  } else {
    thresholdSeries_->clear();
  }
  const double timeStep = roundTickStep(window_s_, kMaxTicks + 2);
  for (Chart* c : {&matches_, &dv_, &motion_}) {
    c->x->setRange(tStart, tEnd);  // scrolls smoothly; the ticks stay on round times
    c->x->setTickAnchor(0.0);
    c->x->setTickInterval(timeStep);
  }
  applyRange(matches_.y, roundAxisRange(0.0, maxCount, kMaxTicks));
  applyRange(dv_.y, roundAxisRange(0.0, std::min(60.0, maxDv), kMaxTicks));
  applyRange(motion_.y, roundAxisRange(-maxMotion, maxMotion, kMaxTicks + 1));
  applyRange(phiAxis_,
             roundAxisRange(minPhi, maxPhi, kMaxTicks + 1, PlotQuantity::Angle, -180.0, 180.0));
}

}  // namespace retrace::ui
