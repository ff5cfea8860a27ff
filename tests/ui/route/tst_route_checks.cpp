// The route checks that warn before a replay, on a route the scripted operator taught in the
// simulator (real rendered images): a good route gives no warning; each way of breaking it
// (no final waypoint, an image that shares too few matches with its neighbours, missing camera
// intrinsics) gives its warning, naming the waypoint, and only that one.
#include <QTest>

#include <QSignalSpy>
#include "hardware/sim/MvhTeachRun.h"
#include "hardware/sim/WorldLoader.h"

#include "ui/route/RouteCheckRunner.h"
#include "ui/route/RouteChecks.h"

using namespace retrace;
using Kind = ui::RouteWarning::Kind;

namespace {
int countOf(const std::vector<ui::RouteWarning>& warnings, Kind kind) {
  return int(std::count_if(warnings.begin(), warnings.end(),
                           [kind](const ui::RouteWarning& w) { return w.kind == kind; }));
}

QByteArray describe(const std::vector<ui::RouteWarning>& warnings) {
  QStringList lines;
  for (const auto& w : warnings) lines << QStringLiteral("[%1] %2").arg(w.waypoint).arg(w.message);
  return lines.join(QLatin1Char('\n')).toUtf8();
}
}  // namespace

class TestRouteChecks : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void aGoodRouteGivesNoWarning();
  void noFinalWaypointWarns();
  void anImageWithTooFewMatchesWarnsAtBothPairs();
  void aViewLikeADistantWaypointsWarns();
  void theMatchThresholdIsMvhsSearchMinimum();
  void missingIntrinsicsWarn_data();
  void missingIntrinsicsWarn();
  void theMemoSavesWorkAcrossChecks();
  void backgroundChecksKeepTheLatestRequest();

 private:
  route::Route good_;
  std::vector<ui::ConsecutiveMatches> goodMatches_;
};

void TestRouteChecks::initTestCase() {
  auto world = sim::loadWorld(QStringLiteral("builtin:homing-arena"));
  QVERIFY(world && world->route);
  // Four legs in the arena: nearly straight ones, then a wide turn before the final.
  world->route->waypoints = {{3.2, 3.6}, {3.0, 4.5}, {2.91, 5.0}, {3.3, 5.4}};
  QString error;
  const auto route = sim::runMvhTeach(*world, {}, QStringLiteral("arena"), &error);
  QVERIFY2(route, qPrintable(error));
  good_ = *route;
  QVERIFY2(good_.waypoints.size() >= 3, QByteArray::number(int(good_.waypoints.size())));
  QCOMPARE(good_.waypoints.back().kind, route::WaypointKind::Final);
}

void TestRouteChecks::aGoodRouteGivesNoWarning() {
  const auto warnings = ui::checkRoute(good_, {}, nullptr, &goodMatches_);
  QVERIFY2(warnings.empty(), describe(warnings).constData());
  QCOMPARE(int(goodMatches_.size()), int(good_.waypoints.size()) - 1);
  int compared = 0;
  for (const auto& m : goodMatches_) {
    qInfo("waypoints %d-%d: turn %.1f deg, %d matches", m.waypoint + 1, m.waypoint + 2, m.turn_deg,
          m.matches);
    if (m.matches < 0) {
      // Across the wide turn at the stop: the replay searches by turning, not compared.
      QVERIFY(std::abs(m.turn_deg) >= 0.5 * 62.2);
      continue;
    }
    ++compared;
    QVERIFY(m.matches >= homing::MvhParameters{}.search_min_matches);
  }
  QVERIFY(compared >= 1);
}

void TestRouteChecks::noFinalWaypointWarns() {
  route::Route r = good_;
  r.waypoints.back().kind = route::WaypointKind::Stop;
  const auto warnings = ui::checkRoute(r);
  QCOMPARE(int(warnings.size()), 1);
  QCOMPARE(warnings[0].kind, Kind::NoFinalWaypoint);
  QCOMPARE(warnings[0].waypoint, int(r.waypoints.size()) - 1);
  QVERIFY(!warnings[0].message.isEmpty());
}

void TestRouteChecks::anImageWithTooFewMatchesWarnsAtBothPairs() {
  route::Route r = good_;
  // Waypoint 2's image replaced by a view of nothing: the camera covered.
  cv::Mat& image = r.waypoints[1].image;
  image = cv::Mat(image.size(), image.type(), cv::Scalar::all(40));
  const auto warnings = ui::checkRoute(r);
  QCOMPARE(countOf(warnings, Kind::FewMatches), 2);
  // And the view itself has no features, as teaching flags it (issue 17).
  QCOMPARE(countOf(warnings, Kind::FewFeatures), 1);
  QCOMPARE(int(warnings.size()), 3);
  QCOMPARE(warnings[0].waypoint, 1);  // between 1 and 2
  QCOMPARE(warnings[1].waypoint, 2);  // between 2 and 3
  QVERIFY(warnings[0].message.contains(QStringLiteral("only 0")));
  QCOMPARE(warnings[2].kind, Kind::FewFeatures);
  QCOMPARE(warnings[2].waypoint, 1);
  QVERIFY2(warnings[2].message.contains(QStringLiteral("Stop earlier")),
           qPrintable(warnings[2].message));
}

void TestRouteChecks::aViewLikeADistantWaypointsWarns() {
  // The last waypoint's image replaced by the first's and its taught pose put 3 m away: the
  // replay may take one for the other.
  route::Route r = good_;
  r.waypoints.back().image = r.waypoints.front().image.clone();
  r.waypoints.back().odometry.z_m = r.waypoints.front().odometry.z_m + 3.0;
  const auto warnings = ui::checkRoute(r);
  QCOMPARE(countOf(warnings, Kind::LooksLike), 1);
  const auto alike = std::find_if(warnings.begin(), warnings.end(), [](const ui::RouteWarning& w) {
    return w.kind == Kind::LooksLike;
  });
  QCOMPARE(alike->waypoint, int(r.waypoints.size()) - 1);
  QVERIFY2(alike->message.contains(QStringLiteral("looks like waypoint 1")),
           qPrintable(alike->message));
}

void TestRouteChecks::theMatchThresholdIsMvhsSearchMinimum() {
  QCOMPARE(ui::RouteCheckSettings{}.minMatches, homing::MvhParameters{}.search_min_matches);
  QVERIFY(!goodMatches_.empty());
  int weakest = 1 << 30;
  int at = -1;
  for (const auto& m : goodMatches_) {
    if (m.matches >= 0 && m.matches < weakest)
      std::tie(weakest, at) = std::pair{m.matches, m.waypoint};
  }
  QVERIFY(at >= 0);
  ui::RouteCheckSettings settings;
  settings.minMatches = weakest;  // exactly enough: no warning
  QVERIFY(ui::checkRoute(good_, settings).empty());
  settings.minMatches = weakest + 1;  // one short: the weakest pair warns
  const auto warnings = ui::checkRoute(good_, settings);
  QVERIFY(countOf(warnings, Kind::FewMatches) >= 1);
  QVERIFY(std::any_of(warnings.begin(), warnings.end(),
                      [at](const ui::RouteWarning& w) { return w.waypoint == at + 1; }));
}

void TestRouteChecks::missingIntrinsicsWarn_data() {
  QTest::addColumn<QString>("field");
  QTest::addColumn<double>("value");
  QTest::newRow("fx 0") << "fx" << 0.0;
  QTest::newRow("fy negative") << "fy" << -1.0;
  QTest::newRow("fx NaN") << "fx" << std::nan("");
  QTest::newRow("cx 0 (not set)") << "cx" << 0.0;
  QTest::newRow("cy outside the image") << "cy" << 1e4;
}

void TestRouteChecks::missingIntrinsicsWarn() {
  QFETCH(QString, field);
  QFETCH(double, value);
  route::Route r = good_;
  if (field == QLatin1String("fx")) r.camera.fx_px = value;
  if (field == QLatin1String("fy")) r.camera.fy_px = value;
  if (field == QLatin1String("cx")) r.camera.cx_px = value;
  if (field == QLatin1String("cy")) r.camera.cy_px = value;
  const auto warnings = ui::checkRoute(r);
  QCOMPARE(int(warnings.size()), 1);
  QCOMPARE(warnings[0].kind, Kind::MissingIntrinsics);
  QCOMPARE(warnings[0].waypoint, -1);
}

void TestRouteChecks::theMemoSavesWorkAcrossChecks() {
  ui::RouteCheckMemo memo;
  ui::checkRoute(good_, {}, &memo);
  int comparedPairs = 0;
  for (const auto& m : goodMatches_) comparedPairs += m.matches >= 0 ? 1 : 0;
  const int images = int(memo.features.size());
  // Every image, for its feature count (the view warnings), not only the compared chain.
  QCOMPARE(images, int(good_.waypoints.size()));
  const int matched = int(memo.matches.size());
  QVERIFY(matched >= comparedPairs);
  route::Route r = good_;
  std::swap(r.waypoints[0], r.waypoints[1]);  // two new pairs (2-1, 1-3) of known images
  ui::checkRoute(r, {}, &memo);
  QCOMPARE(int(memo.features.size()), images);  // no image extracted again
  QVERIFY(int(memo.matches.size()) >= matched + 2);
  std::vector<ui::ConsecutiveMatches> counted;
  ui::checkRoute(r, {}, &memo, &counted);
  // The memo gives the same counts as checking from scratch.
  std::vector<ui::ConsecutiveMatches> fresh;
  ui::checkRoute(r, {}, nullptr, &fresh);
  QCOMPARE(counted.size(), fresh.size());
  for (size_t i = 0; i < fresh.size(); ++i) QCOMPARE(counted[i].matches, fresh[i].matches);
}

void TestRouteChecks::backgroundChecksKeepTheLatestRequest() {
  route::Route broken = good_;
  broken.waypoints.back().kind = route::WaypointKind::Stop;
  ui::RouteCheckRunner runner;
  QSignalSpy checked(&runner, &ui::RouteCheckRunner::checked);
  runner.request(good_, 1);
  runner.request(good_, 2);   // waits for the first
  runner.request(broken, 3);  // replaces the waiting one
  QVERIFY(runner.isBusy());
  runner.waitForIdle();
  QVERIFY(!runner.isBusy());
  // Revisions 1 and 3; 2 only if 1 was done before 2 was asked for (hundreds of ms of work).
  const int results = int(checked.count());
  QVERIFY2(results == 2 || results == 3, QByteArray::number(results));
  QCOMPARE(runner.revision(), 3);
  const auto expected = ui::checkRoute(broken);
  QCOMPARE(runner.warnings().size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    QCOMPARE(runner.warnings()[i].kind, expected[i].kind);
    QCOMPARE(runner.warnings()[i].message, expected[i].message);
  }
  // What the background checks extracted is there for the next one (and for drawing).
  QVERIFY(runner.memo().features.size() >= 2);
  QCoreApplication::processEvents();  // the watcher's late signal adds nothing
  QCOMPARE(int(checked.count()), results);
}

QTEST_MAIN(TestRouteChecks)
#include "tst_route_checks.moc"
