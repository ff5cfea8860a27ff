// QVN's funnel-lane vote and milestone switching on synthetic feature coordinates.
#include <QTest>

#include "core/baselines/QvnFunnelLane.h"
#include "core/baselines/QvnMilestones.h"

using namespace retrace::baselines;

class TestQvnFunnelLane : public QObject {
  Q_OBJECT

 private slots:
  void votesByLane_data() {
    QTest::addColumn<float>("uC");
    QTest::addColumn<float>("uD");
    QTest::addColumn<int>("vote");  // +1 right, -1 left, 0 straight
    QTest::addColumn<double>("violation");
    // Relative to the centre 160: u_D = +40 (feature right of centre at the milestone).
    QTest::newRow("right of its milestone coordinate") << 210.f << 200.f << 1 << 10.0;
    QTest::newRow("inside the lane, right side") << 180.f << 200.f << 0 << 0.0;
    QTest::newRow("left of the centre, right lane") << 150.f << 200.f << -1 << -10.0;
    // u_D = -40: the lane is [-40, 0].
    QTest::newRow("inside the lane, left side") << 140.f << 120.f << 0 << 0.0;
    QTest::newRow("beyond its milestone, left") << 100.f << 120.f << -1 << -20.0;
    QTest::newRow("right of the centre, left lane") << 165.f << 120.f << 1 << 5.0;
  }

  void votesByLane() {
    QFETCH(float, uC);
    QFETCH(float, uD);
    QFETCH(int, vote);
    QFETCH(double, violation);
    const FunnelVote v = funnelLaneVote({{uC, 100.f}}, {{uD, 100.f}}, 160.f);
    QCOMPARE(v.right, vote == 1 ? 1 : 0);
    QCOMPARE(v.left, vote == -1 ? 1 : 0);
    QCOMPARE(v.straight, vote == 0 ? 1 : 0);
    QCOMPARE(v.mean_violation_px, violation);
  }

  void scenePushedRightMeansTurnRight() {
    // The robot's heading is turned left of the taught one: every feature sits 15 px further
    // right than at the milestone, so the majority and the mean both say "turn right".
    std::vector<cv::Point2f> milestone, current;
    for (int i = 0; i < 20; ++i) {
      milestone.emplace_back(20.f + 14.f * i, 60.f + 5.f * i);
      current.emplace_back(milestone.back().x + 15.f, milestone.back().y);
    }
    const FunnelVote v = funnelLaneVote(current, milestone, 160.f);
    QVERIFY(v.right > v.left + v.straight);
    QVERIFY(v.mean_violation_px > 5.0);
  }

  void reachedWhenFeaturesPassTheirMilestoneRows() {
    const std::vector<cv::Point2f> milestone = {{100, 40}, {200, 200}, {150, 30}, {250, 215}};
    // Halfway: every feature between the centre row (120) and its milestone row.
    const std::vector<cv::Point2f> halfway = {{100, 80}, {200, 160}, {150, 75}, {250, 170}};
    QCOMPARE(reachedFraction(halfway, milestone, 120.f, 10.f), 0.0);
    const std::vector<cv::Point2f> passed = {{100, 35}, {200, 205}, {150, 75}, {250, 217}};
    QCOMPARE(reachedFraction(passed, milestone, 120.f, 10.f), 0.75);
    // Features on the centre row say nothing.
    QCOMPARE(reachedFraction({{10, 121}}, {{10, 119}}, 120.f, 10.f), 0.0);
  }

  void switchesOnReachedFeatures() {
    QvnMilestoneSwitch s({0.5, 0.5, 3, 2, 10.f});
    const std::vector<cv::Point2f> milestone = {{100, 40}, {200, 200}, {150, 30}};
    QVERIFY(!s.add({{100, 80}, {200, 160}, {150, 75}}, milestone, {160, 120}));
    QVERIFY(s.add({{100, 38}, {200, 203}, {150, 75}}, milestone, {160, 120}));
    QCOMPARE(QByteArray(s.reason()), QByteArray("reached"));
  }

  void switchesWhenTheErrorStopsDecreasing() {
    QvnMilestoneSwitch s({0.9, 0.5, 3, 1, 10.f});
    const std::vector<cv::Point2f> milestone = {{100, 40}};
    // The feature approaches its milestone sideways, never reaching its row, then moves away.
    const float xs[] = {140, 130, 120, 112, 110, 111, 113, 116, 120};
    bool switched = false;
    int at = -1;
    for (int i = 0; i < 9 && !switched; ++i) {
      switched = s.add({{xs[i], 60}}, milestone, {160, 120});
      at = i;
    }
    QVERIFY(switched);
    QCOMPARE(at, 8);  // the third frame risen by more than 0.5 px above the minimum
    QCOMPARE(QByteArray(s.reason()), QByteArray("error-minimum"));
  }

  void switchesWhenFeaturesAreLost() {
    QvnMilestoneSwitch s({0.5, 0.5, 3, 6, 10.f});
    QVERIFY(s.add({{1, 1}, {2, 2}}, {{1, 1}, {2, 2}}, {160, 120}));
    QCOMPARE(QByteArray(s.reason()), QByteArray("few-features"));
  }

  void milestonesRoundTrip() {
    QvnMilestones m;
    m.segments.push_back({{{10.5f, 20.25f}}, {{11.f, 22.f}}, 0.25, 0.8});
    m.segments.push_back({{}, {}, -1.5, 0.8});
    QString error;
    const auto back = QvnMilestones::fromJsonText(m.toJsonText(), &error);
    QVERIFY2(back, qPrintable(error));
    QCOMPARE(back->segments.size(), size_t(2));
    QCOMPARE(back->segments[0].start_px[0].y, 20.25f);
    QCOMPARE(back->segments[0].end_px[0].y, 22.f);
    QCOMPARE(back->segments[1].curvature_per_m, -1.5);
    QVERIFY(!QvnMilestones::fromJsonText("{\"segments\": [{\"features\": [[1, 2]]}]}", &error));
    QVERIFY2(error.contains("qvn_segments"), qPrintable(error));
  }
};

QTEST_GUILESS_MAIN(TestQvnFunnelLane)
#include "tst_qvn_funnel_lane.moc"
