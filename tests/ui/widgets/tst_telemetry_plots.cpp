// The replay's plots and map, rendered offscreen: no line bridges a pause or a stop (live and in
// the past-replay viewer), every axis has whole, even ticks and fits its data (φ at most ±180°),
// the axis titles fit their charts, and the hallway map's waypoint numbers do not overlap (the
// hidden ones are named on hover).
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QHelpEvent>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>
#include <QToolTip>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <cmath>

#include "core/homing/ReplayReport.h"
#include "core/homing/TelemetryCsv.h"
#include "core/route/Route.h"
#include "hardware/sim/WorldLoader.h"
#include "tests/support/EventPump.h"
#include "ui/widgets/PastReplayDialog.h"
#include "ui/widgets/SegmentedLineSeries.h"
#include "ui/widgets/SimMapView.h"
#include "ui/widgets/TelemetryPlots.h"

using namespace retrace;

namespace {

homing::TelemetryRecord record(double t_s, double phi_deg = 0.0, int matches = 120,
                               homing::HomingState state = homing::HomingState::Approach) {
  homing::TelemetryRecord r;
  r.t_s = t_s;
  r.state = state;
  r.matches = matches;
  r.inliers = matches * 2 / 3;
  r.mean_dv_px = 6.0;
  r.phi_deg = phi_deg;
  r.v_mps = 0.3;
  r.w_dps = 12.0;
  return r;
}

/// A replay at 10 Hz: 0–10 s, paused until 25 s, on to 35 s where the operator stops it.
std::vector<homing::TelemetryRecord> runWithPauseAndStop() {
  std::vector<homing::TelemetryRecord> rows;
  for (int i = 0; i < 100; ++i) rows.push_back(record(0.1 * i));
  for (int i = 0; i < 100; ++i) rows.push_back(record(25.0 + 0.1 * i));
  rows.back().state = homing::HomingState::Stopped;
  return rows;
}

/// The largest time step inside any run of `line`.
double largestStepWithin(const ui::SegmentedLineSeries& line) {
  double largest = 0.0;
  for (int i = 0; i < line.runCount(); ++i) {
    const QList<QPointF> points = line.series(i)->points();
    for (int k = 1; k < points.size(); ++k) {
      largest = std::max(largest, points[k].x() - points[k - 1].x());
    }
  }
  return largest;
}

QList<QChart*> chartsOf(QWidget* plots) {
  QList<QChart*> charts;
  for (QChartView* view : plots->findChildren<QChartView*>()) charts << view->chart();
  return charts;
}

QValueAxis* axisNamed(QWidget* plots, const QString& chart, const QString& axis) {
  for (QChart* c : chartsOf(plots)) {
    if (c->objectName() != chart) continue;
    for (QAbstractAxis* a : c->axes()) {
      if (a->objectName() == axis) return qobject_cast<QValueAxis*>(a);
    }
  }
  return nullptr;
}

/// Whole, even ticks: a dynamic tick interval that is an even whole number, anchored at 0, with
/// labels without decimals; the ends on ticks unless cut at `limit`.
void checkRoundTicks(QValueAxis* axis, double limit = 1e300) {
  QVERIFY(axis);
  const QString name = axis->objectName() + " " + axis->titleText();
  QCOMPARE(axis->tickType(), QValueAxis::TicksDynamic);
  QCOMPARE(axis->tickAnchor(), 0.0);
  QCOMPARE(axis->labelFormat(), QString("%.0f"));
  const double step = axis->tickInterval();
  QVERIFY2(step >= 2.0 && std::fmod(step, 2.0) == 0.0, qPrintable(name + QString::number(step)));
  QVERIFY2((axis->max() - axis->min()) / step <= 8.0 + 1e-9, qPrintable(name));
  if (axis->orientation() == Qt::Vertical) {
    for (double end : {axis->min(), axis->max()}) {
      QVERIFY2(std::abs(end) == limit || std::fmod(std::abs(end), step) == 0.0,
               qPrintable(name + QString(" ends at %1, step %2").arg(end).arg(step)));
    }
  }
}

}  // namespace

class TestTelemetryPlots : public QObject {
  Q_OBJECT

 private slots:
  void breaksTheLinesAtAPauseAndAStop();
  void thePastReplayViewerBreaksThemToo();
  void axesHaveRoundTicksAndFitTheData_data();
  void axesHaveRoundTicksAndFitTheData();
  void axisTitlesFitTheirCharts();
  void hallwayWaypointNumbersDoNotOverlap();
};

void TestTelemetryPlots::breaksTheLinesAtAPauseAndAStop() {
  ui::TelemetryPlots plots;
  plots.setWindow(100.0);
  for (const auto& r : runWithPauseAndStop()) plots.append(r);
  // The next run starts right after the stop, without a gap in time.
  for (int i = 0; i < 50; ++i) plots.append(record(35.0 + 0.1 * i));
  plots.refresh();
  for (const ui::SegmentedLineSeries* line :
       {&plots.matchesLine(), &plots.dvLine(), &plots.phiLine()}) {
    QCOMPARE(line->runCount(), 3);
    QVERIFY(largestStepWithin(*line) < 0.1 + 1e-9);
    QCOMPARE(line->series(0)->points().last().x(), 9.9);
    QCOMPARE(line->series(1)->points().first().x(), 25.0);
    QCOMPARE(line->series(2)->points().first().x(), 35.0);
  }
  // One legend entry per quantity, however many pieces it is drawn in.
  for (QChart* chart : chartsOf(&plots)) {
    QStringList names;
    for (QLegendMarker* marker : chart->legend()->markers()) {
      if (marker->isVisible()) names << marker->label();
    }
    QCOMPARE(names.size(), QSet<QString>(names.begin(), names.end()).size());
  }
  // A replay without pauses is one line.
  plots.clear();
  for (int i = 0; i < 100; ++i) plots.append(record(0.1 * i));
  plots.refresh();
  QCOMPARE(plots.matchesLine().runCount(), 1);
  QCOMPARE(plots.matchesLine().series(1)->count(), 0);
}

void TestTelemetryPlots::thePastReplayViewerBreaksThemToo() {
  QTemporaryDir dir;
  homing::TelemetryCsvWriter csv;
  QString error;
  QVERIFY2(csv.open(dir.filePath("telemetry.csv"), &error), qPrintable(error));
  for (const auto& r : runWithPauseAndStop()) {
    homing::TelemetryRow row;
    row.record = r;
    csv.write(row);
  }
  QVERIFY2(csv.close(&error), qPrintable(error));
  homing::ReplayReport report;
  report.method = "mvh";
  report.route = "hall.retrace";
  report.failure = "stopped by the operator";
  report.duration_s = 35.0;
  QFile json(dir.filePath("report.json"));
  QVERIFY(json.open(QIODevice::WriteOnly));
  json.write(QJsonDocument(report.toJson()).toJson());
  json.close();
  const auto dialog = ui::PastReplayDialog::open(dir.path(), nullptr, &error);
  QVERIFY2(dialog, qPrintable(error));
  QCOMPARE(dialog->plots()->matchesLine().runCount(), 2);
  QVERIFY(largestStepWithin(dialog->plots()->matchesLine()) < 0.1 + 1e-9);
}

void TestTelemetryPlots::axesHaveRoundTicksAndFitTheData_data() {
  QTest::addColumn<double>("phiMin");
  QTest::addColumn<double>("phiMax");
  QTest::addColumn<int>("matches");
  QTest::newRow("small φ, few matches") << -8.0 << 6.5 << 7;
  QTest::newRow("one-sided φ") << 0.0 << 47.0 << 137;
  QTest::newRow("φ near ±180") << -171.0 << 176.0 << 483;
}

void TestTelemetryPlots::axesHaveRoundTicksAndFitTheData() {
  QFETCH(double, phiMin);
  QFETCH(double, phiMax);
  QFETCH(int, matches);
  ui::TelemetryPlots plots;
  plots.setWindow(10.0);
  for (int i = 0; i <= 200; ++i) {
    const double phi = phiMin + (phiMax - phiMin) * (i % 50) / 49.0;
    plots.append(record(13.37 + 0.1 * i, phi, (matches * (i % 20)) / 19));
  }
  plots.refresh();
  QValueAxis* phi = axisNamed(&plots, "motionChart", "phiAxis");
  QVERIFY(phi);
  checkRoundTicks(phi, 180.0);
  QVERIFY2(phi->min() <= phiMin && phi->max() >= phiMax, "φ is cut off");
  QVERIFY(phi->min() >= -180.0 && phi->max() <= 180.0);
  // Fits: no more than one tick of room beyond the data (and 0) at either end.
  QVERIFY2(phi->min() > std::min(phiMin, 0.0) - phi->tickInterval() - 1e-9,
           qPrintable(QString("φ axis from %1").arg(phi->min())));
  QVERIFY2(phi->max() < std::max(phiMax, 0.0) + phi->tickInterval() + 1e-9,
           qPrintable(QString("φ axis to %1").arg(phi->max())));
  QValueAxis* count = axisNamed(&plots, "matchesChart", "valueAxis");
  checkRoundTicks(count);
  QVERIFY(count->max() >= matches && count->max() < std::max(matches, 10) + count->tickInterval());
  for (const char* chart : {"matchesChart", "dvChart", "motionChart"}) {
    checkRoundTicks(axisNamed(&plots, chart, "valueAxis"));
    QValueAxis* time = axisNamed(&plots, chart, "timeAxis");
    checkRoundTicks(time);
    QCOMPARE(time->max(), 33.37);  // the window scrolls with the data; ticks stay on round times
  }
}

void TestTelemetryPlots::axisTitlesFitTheirCharts() {
  ui::TelemetryPlots plots;
  for (int i = 0; i < 100; ++i) plots.append(record(0.1 * i, 20.0));
  plots.refresh();
  // As small as the layout lets the plots get (three charts at their minimum height).
  plots.resize(560, plots.minimumSizeHint().height());
  plots.show();
  QVERIFY(QTest::qWaitForWindowExposed(&plots));
  QVERIFY(test::pumpUntil([&] {
    for (QChart* chart : chartsOf(&plots)) {
      if (chart->plotArea().height() <= 0) return false;
    }
    return true;
  }));
  const QList<QChart*> charts = chartsOf(&plots);
  QCOMPARE(charts.size(), 3);
  for (QChart* chart : charts) {
    for (QAbstractAxis* axis : chart->axes()) {
      if (!axis->isVisible() || axis->titleText().isEmpty()) continue;
      const double needed = QFontMetricsF(axis->titleFont()).horizontalAdvance(axis->titleText());
      const double room = axis->orientation() == Qt::Vertical ? chart->plotArea().height()
                                                              : chart->plotArea().width();
      QVERIFY2(needed <= room, qPrintable(QString("%1: '%2' needs %3 px, has %4")
                                              .arg(chart->objectName(), axis->titleText())
                                              .arg(needed)
                                              .arg(room)));
    }
  }
}

void TestTelemetryPlots::hallwayWaypointNumbersDoNotOverlap() {
  const auto world = sim::loadWorld("builtin:hallway-l35-similar");
  QVERIFY(world && world->route);
  // Waypoints every 0.5 m along the hallway's route, as a careful teacher captures them.
  route::Route route;
  Pose2D previous = world->route->start;
  std::vector<Pose2D> poses{previous};
  for (const auto& w : world->route->waypoints) {
    const double dx = w.x - previous.x_m, dz = w.z - previous.z_m;
    const int n = std::max(1, int(std::hypot(dx, dz) / 0.5));
    for (int k = 1; k <= n; ++k) {
      Pose2D p;
      p.x_m = previous.x_m + dx * k / n;
      p.z_m = previous.z_m + dz * k / n;
      poses.push_back(p);
    }
    previous.x_m = w.x;
    previous.z_m = w.z;
  }
  for (const Pose2D& p : poses) {
    route::Waypoint w;
    w.groundTruth = p;
    w.odometry = p;
    route.waypoints.push_back(w);
  }
  const int n = int(route.waypoints.size());
  QVERIFY(n > 30);
  ui::SimMapView map;
  map.setWorld(*world);
  map.setRoute(route);
  map.setTarget(n / 2);
  map.resize(420, 300);
  map.show();
  QVERIFY(QTest::qWaitForWindowExposed(&map));
  const auto labels = map.waypointLabels();
  QVERIFY(labels.size() >= 3);
  QVERIFY2(int(labels.size()) < n, "every number drawn: they cannot all fit");
  for (size_t i = 0; i < labels.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      QVERIFY2(!labels[i].second.intersects(labels[j].second),
               qPrintable(QString("labels %1 and %2 overlap")
                              .arg(labels[i].first + 1)
                              .arg(labels[j].first + 1)));
    }
  }
  QCOMPARE(labels.front().first, n / 2);  // the target is always named
  // A wider map has room for more of them.
  map.resize(1300, 500);
  QVERIFY(map.waypointLabels().size() > labels.size());

  // A waypoint without its number is named on hover.
  map.resize(420, 300);
  int hidden = -1;
  for (int i = 0; i < n && hidden < 0; ++i) {
    if (std::none_of(labels.begin(), labels.end(), [i](const auto& l) { return l.first == i; }))
      hidden = i;
  }
  QVERIFY(hidden >= 0);
  QPointF where;
  for (int x = 0; x < map.width() && where.isNull(); ++x) {
    for (int y = 0; y < map.height(); ++y) {
      if (map.waypointAt(QPointF(x, y)) == hidden) {
        where = QPointF(x, y);
        break;
      }
    }
  }
  QVERIFY(!where.isNull());
  QHelpEvent help(QEvent::ToolTip, where.toPoint(), map.mapToGlobal(where.toPoint()));
  QApplication::sendEvent(&map, &help);
  QCOMPARE(QToolTip::text(), QString("Waypoint %1 of %2").arg(hidden + 1).arg(n));
}

QTEST_MAIN(TestTelemetryPlots)
#include "tst_telemetry_plots.moc"
