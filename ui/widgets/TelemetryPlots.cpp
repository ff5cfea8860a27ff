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

namespace retrace::ui {

namespace {
constexpr std::size_t kCapacity = 6000;  // 10 minutes at 10 Hz
constexpr int kRepaintInterval_ms = 34;  // < 30 Hz
}  // namespace

TelemetryPlots::TelemetryPlots(QWidget* parent)
    : QWidget(parent), samples_(kCapacity), timer_(new QTimer(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  matches_ = makeChart(tr("Matches and inliers"), tr("count"));
  dv_ = makeChart(tr("Mean |Δv|"), tr("px"));
  motion_ = makeChart(tr("φ, speed and turn rate"), tr("deg, cm/s, deg/s"));
  matchSeries_ = addLine(matches_, tr("matches"), QColor(90, 150, 230));
  inlierSeries_ = addLine(matches_, tr("inliers"), QColor(40, 180, 90));
  dvSeries_ = addLine(dv_, tr("mean |Δv|"), QColor(230, 140, 40));
  thresholdSeries_ = addLine(dv_, tr("arrival threshold"), QColor(200, 60, 60));
  thresholdSeries_->setPen(QPen(QColor(200, 60, 60), 1, Qt::DashLine));
  arrivalSeries_ = new QScatterSeries;
  arrivalSeries_->setName(tr("arrival"));
  arrivalSeries_->setMarkerSize(9);
  arrivalSeries_->setColor(QColor(200, 40, 160));
  dv_.chart->addSeries(arrivalSeries_);
  arrivalSeries_->attachAxis(dv_.x);
  arrivalSeries_->attachAxis(dv_.y);
  phiSeries_ = addLine(motion_, tr("φ (deg)"), QColor(140, 90, 220));
  speedSeries_ = addLine(motion_, tr("speed (cm/s)"), QColor(40, 160, 200));
  turnSeries_ = addLine(motion_, tr("turn rate (deg/s)"), QColor(220, 90, 60));
  for (Chart* c : {&matches_, &dv_, &motion_}) layout->addWidget(c->view);
  timer_->setInterval(kRepaintInterval_ms);
  connect(timer_, &QTimer::timeout, this, [this] {
    if (dirty_) refresh();
  });
  timer_->start();
}

TelemetryPlots::~TelemetryPlots() = default;

TelemetryPlots::Chart TelemetryPlots::makeChart(const QString& title, const QString& yTitle) {
  Chart c;
  c.chart = new QChart;
  c.chart->setTitle(title);
  c.chart->setMargins(QMargins(2, 2, 2, 2));
  c.chart->legend()->setAlignment(Qt::AlignBottom);
  c.chart->setAnimationOptions(QChart::NoAnimation);
  c.x = new QValueAxis;
  c.x->setTitleText(tr("t (s)"));
  c.x->setLabelFormat(QStringLiteral("%.0f"));
  c.y = new QValueAxis;
  c.y->setTitleText(yTitle);
  c.chart->addAxis(c.x, Qt::AlignBottom);
  c.chart->addAxis(c.y, Qt::AlignLeft);
  c.view = new QChartView(c.chart);
  c.view->setRenderHint(QPainter::Antialiasing, false);
  c.view->setMinimumHeight(110);
  return c;
}

QLineSeries* TelemetryPlots::addLine(Chart& chart, const QString& name, const QColor& colour) {
  auto* series = new QLineSeries;
  series->setName(name);
  series->setColor(colour);
  series->setUseOpenGL(false);
  chart.chart->addSeries(series);
  series->attachAxis(chart.x);
  series->attachAxis(chart.y);
  return series;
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
  dirty_ = true;
}

void TelemetryPlots::refresh() {
  dirty_ = false;
  const double tEnd = samples_.empty() ? window_s_ : std::max(window_s_, samples_.back().t_s);
  const double tStart = tEnd - window_s_;
  QList<QPointF> matches, inliers, dv, phi, speed, turn, arrivals;
  double maxCount = 10, maxDv = showThreshold_ ? threshold_px_ * 2 : 10.0, maxMotion = 10;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const homing::TelemetryRecord& r = samples_.at(i);
    if (r.t_s < tStart) continue;
    matches << QPointF(r.t_s, r.matches);
    if (showInliers_) inliers << QPointF(r.t_s, r.inliers);
    dv << QPointF(r.t_s, r.mean_dv_px);
    if (showPhi_) phi << QPointF(r.t_s, r.phi_deg);
    speed << QPointF(r.t_s, r.v_mps * 100.0);
    turn << QPointF(r.t_s, r.w_dps);
    if (r.arrived) arrivals << QPointF(r.t_s, r.mean_dv_px);
    maxCount = std::max(maxCount, double(r.matches));
    maxDv = std::max(maxDv, r.mean_dv_px);
    maxMotion = std::max({maxMotion, showPhi_ ? std::abs(r.phi_deg) : 0.0,
                          std::abs(r.v_mps * 100.0), std::abs(r.w_dps)});
  }
  matchSeries_->replace(matches);
  inlierSeries_->replace(inliers);
  dvSeries_->replace(dv);
  phiSeries_->replace(phi);
  speedSeries_->replace(speed);
  turnSeries_->replace(turn);
  arrivalSeries_->replace(arrivals);
  if (showThreshold_) {
    thresholdSeries_->replace({QPointF(tStart, threshold_px_), QPointF(tEnd, threshold_px_)});
  } else {
    thresholdSeries_->clear();
  }
  for (Chart* c : {&matches_, &dv_, &motion_}) c->x->setRange(tStart, tEnd);
  matches_.y->setRange(0, std::ceil(maxCount * 1.1));
  dv_.y->setRange(0, std::min(60.0, maxDv * 1.1));
  motion_.y->setRange(-maxMotion * 1.1, maxMotion * 1.1);
}

}  // namespace retrace::ui
