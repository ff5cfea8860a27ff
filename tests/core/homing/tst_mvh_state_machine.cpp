// The MVH state machine on synthetic motion estimates: search, approach, arrival, alignment, loss.
#include <QTest>
#include <cmath>
#include <optional>

#include "core/homing/MvhStateMachine.h"

using namespace retrace::homing;
using retrace::vision::MotionEstimate;

namespace {
constexpr double kDt = 0.1;

MotionEstimate seen(double dv_px, double phi_deg = 0.0, double du_px = 0.0, int matches = 120) {
  MotionEstimate e;
  e.matches = matches;
  e.inliers = matches * 3 / 4;
  e.geometryValid = matches >= 8;
  e.mean_dv_px = dv_px;
  e.mean_du_px = std::abs(du_px);
  e.mean_duv_px = std::hypot(du_px, dv_px);
  e.phi_deg = phi_deg;
  e.median_du_px = du_px;
  return e;
}

MotionEstimate unseen() { return seen(0.0, 0.0, 0.0, 3); }

/// A unicycle driven by the machine's commands; its odometry is exact.
struct Unicycle {
  retrace::Pose2D pose;
  void apply(const DriveCommand& c) {
    pose.heading_deg += c.w_dps * kDt;
    const double h = pose.heading_deg * M_PI / 180.0;
    pose.x_m += c.v_mps * kDt * std::sin(h);
    pose.z_m += c.v_mps * kDt * std::cos(h);
  }
};

/// The view of a target's reference from `robot`: φ its bearing, Δv proportional to its
/// distance, the yaw its heading less the robot's; nothing outside a 60° field of view.
MotionEstimate viewOf(const retrace::Pose2D& robot, const retrace::Pose2D& target) {
  const retrace::Pose2D rel = retrace::poseInFrameOf({target.x_m, target.z_m, 0.0}, robot);
  const double phi = std::atan2(rel.x_m, rel.z_m) * 180.0 / M_PI;
  if (std::abs(phi) > 30.0 && std::hypot(rel.x_m, rel.z_m) > 0.3) return unseen();
  MotionEstimate e = seen(40.0 * std::hypot(rel.x_m, rel.z_m), phi);
  e.yaw_deg = retrace::wrapDeg(target.heading_deg - robot.heading_deg);
  return e;
}

/// Hints for a route taught from (0, 0) heading 0 through `poses`.
MvhRouteHints taughtRoute(const std::vector<retrace::Pose2D>& poses, std::vector<bool> poor,
                          std::vector<bool> stops) {
  MvhRouteHints h;
  h.taughtStart = retrace::Pose2D{0.0, 0.0, 0.0};
  h.taughtPoses = poses;
  h.poorViews = std::move(poor);
  h.stops = std::move(stops);
  retrace::Pose2D previous = *h.taughtStart;
  for (const retrace::Pose2D& p : poses) {
    h.legLengths_m.push_back(std::hypot(p.x_m - previous.x_m, p.z_m - previous.z_m));
    h.searchDirections.push_back(retrace::wrapDeg(p.heading_deg - previous.heading_deg) < 0 ? -1
                                                                                            : 1);
    previous = p;
  }
  return h;
}
}  // namespace

class TestMvhStateMachine : public QObject {
  Q_OBJECT

 private slots:
  void searchRotatesInStepsAndGivesUpAfterAFullTurn() {
    MvhParameters p;
    MvhStateMachine m(p, 1.0, 3, MvhRouteHints{{-1}, {}, {}});
    double turned = 0.0;
    double t = 0.0;
    HomingDecision d;
    for (; t < 60.0; t += kDt) {
      d = m.step(t, unseen());
      QCOMPARE(d.command.v_mps, 0.0);
      QVERIFY(d.command.w_dps <= 0.0);  // searching to the left, as asked
      turned += -d.command.w_dps * kDt;
      if (d.state == HomingState::Lost) break;
    }
    QCOMPARE(d.state, HomingState::Lost);
    QVERIFY(QByteArray(d.reason).contains("full turn"));
    QVERIFY2(turned >= 360.0 && turned < 360.0 + 2 * p.search_step_deg,
             qPrintable(QString::number(turned)));
  }

  void aMatchingViewEndsTheSearchAtOnce() {
    MvhStateMachine m(MvhParameters{}, 1.0, 2);
    HomingDecision d = m.step(0.0, seen(20.0, 2.0));
    QCOMPARE(d.state, HomingState::Approach);
    // It drives once three frames agree on the direction (a median of fewer rejects nothing).
    QCOMPARE(d.command.v_mps, 0.0);
    QCOMPARE(m.step(0.1, seen(20.0, 2.0)).command.v_mps, 0.0);
    d = m.step(0.2, seen(20.0, 2.0));
    QVERIFY(d.command.v_mps > 0.0);
  }

  void oneWildFrameAtTheStartIsNotDrivenAlong() {
    // The first frames after a search: one φ 40° off among good ones (a yaw 50° off did this in
    // office-u with a tilted camera). The robot turns, but drives only on their median.
    MvhStateMachine m(MvhParameters{}, 1.0, 2);
    HomingDecision d = m.step(0.0, seen(20.0, -8.0));
    QCOMPARE(d.command.v_mps, 0.0);
    d = m.step(0.1, seen(20.0, 30.0));
    QCOMPARE(d.command.v_mps, 0.0);
    d = m.step(0.2, seen(20.0, 2.0));
    QVERIFY(d.command.v_mps > 0.0);
    QCOMPARE(d.command.w_dps, 2.0 * MvhParameters{}.steer_gain_per_s);
  }

  void speedFollowsDvBetweenFloorAndCap() {
    MvhParameters p;
    p.max_speed_mps = 0.4;
    MvhStateMachine m(p, 1.0, 2);
    m.step(-0.2, seen(100.0));
    m.step(-0.1, seen(100.0));
    QCOMPARE(m.step(0.0, seen(100.0)).command.v_mps, 0.4);
    QCOMPARE(m.step(0.1, seen(99.0)).command.v_mps, 0.4);
    QVERIFY(qFuzzyCompare(m.step(0.2, seen(10.0)).command.v_mps, 10.0 * p.speed_gain_mps_per_px));
    QCOMPARE(m.step(0.3, seen(9.5)).command.v_mps, 9.5 * p.speed_gain_mps_per_px);
  }

  void steersTowardsPhiAndHoldsTheHeadingAtShortBaseline() {
    MvhStateMachine m(MvhParameters{}, 1.0, 2);
    QVERIFY(m.step(0.0, seen(30.0, 5.0)).command.w_dps > 0.0);
    double t = 0.1;
    HomingDecision d;
    for (int i = 0; i < 5; ++i, t += kDt) d = m.step(t, seen(29.0, -5.0));
    QVERIFY(d.command.w_dps < 0.0);  // a sustained bearing wins the median
    // One wild φ among good ones does not turn the robot the other way.
    d = m.step(t, seen(28.0, 45.0));
    QVERIFY(d.command.w_dps < 0.0);
    // Δv below the hold threshold: φ is unreliable and ignored; the held bearing (−5°) stays.
    t += kDt;
    d = m.step(t, seen(3.0, 25.0));
    QCOMPARE(d.command.w_dps, -5.0 * MvhParameters{}.steer_gain_per_s);
    // The held bearing is relative to the reference heading: when the robot has turned 5° left
    // (the reference now looks 5° further right), the waypoint lies straight ahead.
    MotionEstimate turned = seen(3.0, 25.0);
    turned.yaw_deg = 5.0;
    QCOMPARE(m.step(t + kDt, turned).command.w_dps, 0.0);
  }

  void rawPhiWithAMedianWindowOfOne() {
    MvhParameters p;
    p.steer_median_window = 1;
    MvhStateMachine m(p, 1.0, 2);
    QVERIFY(m.step(0.0, seen(30.0, 5.0)).command.w_dps > 0.0);
    QVERIFY(m.step(0.1, seen(29.0, -5.0)).command.w_dps < 0.0);
  }

  void turnsInPlaceBeforeDrivingWhenFarOffCourse() {
    MvhStateMachine m(MvhParameters{}, 1.0, 2);
    const HomingDecision d = m.step(0.0, seen(30.0, -30.0));
    QCOMPARE(d.command.v_mps, 0.0);
    QVERIFY(d.command.w_dps < 0.0);
  }

  void arrivesNearTheMinimumAndSwitchesToTheNextWaypoint() {
    // A 1-D approach: Δv = 12 px per metre of distance to the waypoint (features about 5 m
    // away, 1 m above or below the camera), 3 m away.
    MvhStateMachine m(MvhParameters{}, 1.0, 2);
    double distance_m = 3.0;
    HomingDecision d;
    double t = 0.0;
    for (; t < 200.0; t += kDt) {
      d = m.step(t, seen(12.0 * std::abs(distance_m)));
      if (d.arrived) break;
      distance_m -= d.command.v_mps * kDt;
    }
    QVERIFY(d.arrived);
    QCOMPARE(d.arrivedWaypoint, 0);
    QCOMPARE(d.state, HomingState::Search);
    QCOMPARE(d.waypoint, 1);
    QCOMPARE(d.command.v_mps, 0.0);
    QVERIFY2(distance_m < 0.0 && distance_m > -0.06, qPrintable(QString::number(distance_m)));
  }

  void passingTheWaypointIsAnArrival() {
    // Δv's minimum is confirmed late (here very late: 40 frames); φ turning to behind the robot
    // says at once that it has passed the waypoint. Without the rule it drives on until the
    // minimum is confirmed.
    for (const int frames : {3, 0}) {
      MvhParameters p;
      p.minimum_confirm_frames = 40;
      p.arrival_passed_frames = frames;
      MvhStateMachine m(p, 1.0, 2);
      double distance_m = 1.0;
      HomingDecision d;
      for (double t = 0.0; t < 100.0 && !d.arrived; t += kDt) {
        d = m.step(t, seen(12.0 * std::abs(distance_m), distance_m > 0.0 ? 0.0 : 178.0));
        distance_m -= d.command.v_mps * kDt;
      }
      QVERIFY(d.arrived);
      QCOMPARE(d.arrivedWaypoint, 0);
      if (frames) {
        QVERIFY2(distance_m > -0.02, qPrintable(QString::number(distance_m)));
      } else {
        QVERIFY2(distance_m < -0.05, qPrintable(QString::number(distance_m)));
      }
    }
  }

  void lastWaypointBacksUpThenAlignsTheHeadingThenFinishes() {
    MvhParameters p;
    MvhStateMachine m(p, 1.0, 1);
    double distance_m = 1.0;
    HomingDecision d;
    double t = 0.0;
    for (; t < 100.0 && !d.arrived; t += kDt) {
      d = m.step(t, seen(8.0 * std::abs(distance_m), 0.0, 30.0));
      distance_m -= d.command.v_mps * kDt;
    }
    QCOMPARE(d.state, HomingState::Align);
    const double overshoot_m = -distance_m;
    QVERIFY2(overshoot_m > 0.01, qPrintable(QString::number(overshoot_m)));
    // First it backs up by the distance driven since the minimum, straight.
    for (; t < 100.0; t += kDt) {
      d = m.step(t, seen(8.0 * std::abs(distance_m), 0.0, 30.0));
      if (d.command.v_mps >= 0.0) break;
      QCOMPARE(d.command.w_dps, 0.0);
      distance_m -= d.command.v_mps * kDt;
    }
    QVERIFY2(
        std::abs(distance_m) < 0.01 && std::abs(distance_m) < overshoot_m,
        qPrintable(
            QString("overshoot %1 m, after backing up %2 m").arg(overshoot_m).arg(distance_m)));
    // Then it aligns. Heading error of 6 degrees: Δu = 4.6 px per degree, scene to the right.
    double error_deg = 6.0;
    for (; t < 200.0 && d.state == HomingState::Align; t += kDt) {
      d = m.step(t, seen(0.3, 0.0, 4.6 * error_deg));
      QCOMPARE(d.command.v_mps, 0.0);
      error_deg -= d.command.w_dps * kDt;
      if (d.state == HomingState::Align) QCOMPARE(std::abs(d.command.w_dps), p.align_turn_dps);
    }
    QCOMPARE(d.state, HomingState::Finished);
    // It turned back by what it turned past the minimum: well within the 3° asked.
    QVERIFY2(std::abs(error_deg) < 1.0, qPrintable(QString::number(error_deg)));
    QCOMPARE(m.step(t, seen(0.3)).command.w_dps, 0.0);
  }

  void withoutBacktrackTheLastWaypointAlignsAtOnce() {
    MvhParameters p;
    p.final_backtrack = 0;
    MvhStateMachine m(p, 1.0, 1);
    double distance_m = 1.0;
    HomingDecision d;
    double t = 0.0;
    for (; t < 100.0 && !d.arrived; t += kDt) {
      d = m.step(t, seen(8.0 * std::abs(distance_m), 0.0, 30.0));
      distance_m -= d.command.v_mps * kDt;
    }
    QCOMPARE(d.state, HomingState::Align);
    d = m.step(t, seen(0.3, 0.0, 20.0));
    QCOMPARE(d.command.v_mps, 0.0);
    QCOMPARE(d.command.w_dps, p.align_turn_dps);
  }

  void aStopWaypointBacksUpItsOvershootBeforeTheNextSearch() {
    // Waypoint 0 is a stop (the taught route turns there). The late-confirmed minimum carried
    // the robot past it; it backs up straight by what it drove since the minimum, reports the
    // waypoint settled, then searches. Without stop_backtrack it searches where it stopped.
    for (const int backtrack : {1, 0}) {
      MvhParameters p;
      p.stop_backtrack = backtrack;
      MvhRouteHints hints;
      hints.stops = {true, false};
      MvhStateMachine m(p, 1.0, 2, hints);
      double distance_m = 1.0;
      HomingDecision d;
      double t = 0.0;
      for (; t < 100.0 && !d.arrived; t += kDt) {
        d = m.step(t, seen(8.0 * std::abs(distance_m)));
        distance_m -= d.command.v_mps * kDt;
      }
      QVERIFY(d.arrived);
      QCOMPARE(d.waypoint, 1);
      const double overshoot_m = -distance_m;
      QVERIFY2(overshoot_m > 0.01, qPrintable(QString::number(overshoot_m)));
      int settled = -1;
      for (int i = 0; i < 200 && settled < 0; ++i, t += kDt) {
        d = m.step(t, unseen());
        QCOMPARE(d.state, HomingState::Search);
        if (d.command.v_mps < 0.0) QCOMPARE(d.command.w_dps, 0.0);
        distance_m -= d.command.v_mps * kDt;
        settled = d.settledWaypoint;
        if (!backtrack) break;
      }
      if (backtrack) {
        QCOMPARE(settled, 0);
        QVERIFY2(
            std::abs(distance_m) < 0.01,
            qPrintable(
                QString("overshoot %1 m, after backing up %2 m").arg(overshoot_m).arg(distance_m)));
        QVERIFY(d.command.w_dps != 0.0);  // searching now
      } else {
        QCOMPARE(settled, -1);
        QCOMPARE(d.command.v_mps, 0.0);
        QCOMPARE(distance_m, -overshoot_m);
      }
    }
  }

  void aDipRightAfterTheSwitchIsNotTheNextWaypoint() {
    // Waypoint 1 lies 1 m past waypoint 0. Right after the switch, the signal dips and rises
    // (a noisy view); the arrival waits until half the taught leg has been driven.
    MvhStateMachine m(MvhParameters{}, 1.0, 3, MvhRouteHints{{}, {0.0, 1.0, 1.0}, {}});
    double distance_m = 0.5;  // to waypoint 0
    double t = 0.0;
    HomingDecision d;
    for (; t < 100.0 && !d.arrived; t += kDt) {
      d = m.step(t, seen(12.0 * std::abs(distance_m)));
      distance_m -= d.command.v_mps * kDt;
    }
    QCOMPARE(d.waypoint, 1);
    distance_m += 1.0;  // now to waypoint 1
    const double startOfLeg_m = distance_m;
    int frame = 0;
    for (; t < 200.0; t += kDt, ++frame) {
      const double dip = frame < 12 ? 3.0 - 2.0 * std::abs(frame - 4) / 4.0 : 0.0;
      const double dv = frame < 12 ? std::max(0.5, dip) : 12.0 * std::abs(distance_m);
      d = m.step(t, seen(dv));
      if (d.arrived) break;
      distance_m -= d.command.v_mps * kDt;
    }
    QVERIFY(d.arrived);
    QCOMPARE(d.arrivedWaypoint, 1);
    QVERIFY2(startOfLeg_m - distance_m > 0.5,
             qPrintable(QString("driven %1 m").arg(startOfLeg_m - distance_m)));
  }

  void losingTheViewStopsAndSearchesAgain() {
    MvhParameters p;
    MvhStateMachine m(p, 1.0, 2);
    m.step(0.0, seen(20.0));
    double t = kDt;
    HomingDecision d = m.step(t, unseen());
    QCOMPARE(d.state, HomingState::Approach);
    QCOMPARE(d.command.v_mps, 0.0);  // never drive blind
    QCOMPARE(d.command.w_dps, 0.0);
    for (; t < p.lost_after_s + 0.5; t += kDt) d = m.step(t, unseen());
    QCOMPARE(d.state, HomingState::Search);
  }

  void aViewThatKeepsGettingLostEndsTheReplay() {
    // The target shows for one frame, then vanishes for longer than lost_after_s, over and
    // over: after max_searches_after_loss searches the replay ends as lost, it does not search
    // for ever.
    MvhParameters p;
    MvhStateMachine m(p, 1.0, 2);
    HomingDecision d;
    double t = 0.0;
    for (int cycle = 0; cycle < 50 && d.state != HomingState::Lost; ++cycle) {
      d = m.step(t, seen(20.0));
      t += kDt;
      for (double until = t + p.lost_after_s + 0.5; t < until && d.state != HomingState::Lost;
           t += kDt) {
        d = m.step(t, unseen());
      }
    }
    QCOMPARE(d.state, HomingState::Lost);
    QVERIFY(QByteArray(d.reason).contains("kept getting lost"));
    QCOMPARE(d.command.v_mps, 0.0);
  }

  void aPoorWaypointIsReachedOnTheTaughtOdometry() {
    // Waypoint 1, a stop before a right turn, and the final waypoint 3 show a blank wall: no
    // view of them ever matches. With the taught odometry the robot drives to them from the
    // waypoint before, turns to waypoint 2's taught heading and finds it there, and aligns at
    // the end on odometry. Without it (the paper), it is lost at waypoint 1.
    const std::vector<retrace::Pose2D> taught{
        {0.0, 1.0, 0.0}, {0.0, 1.6, 0.0}, {1.5, 1.6, 90.0}, {2.5, 1.6, 90.0}};
    for (const bool odometry : {true, false}) {
      MvhParameters p;
      if (!odometry) {
        p.odometry_poor_features = 0;
        p.odometry_finish = 0;
        p.search_taught_heading = 0;
        p.recover_last_match = 0;
      }
      MvhStateMachine m(
          p, 1.0, 4, taughtRoute(taught, {false, true, false, true}, {false, true, false, false}));
      Unicycle robot;
      HomingDecision d;
      std::vector<retrace::Pose2D> arrivals(4);
      bool drovePoor = false;
      double t = 0.0;
      for (; t < 400.0 && (d.state == HomingState::Search || d.state == HomingState::Approach ||
                           d.state == HomingState::Align || d.state == HomingState::Odometry);
           t += kDt) {
        const int target = m.target();
        const bool poor = target == 1 || target == 3;
        d = m.step(t, poor ? unseen() : viewOf(robot.pose, taught[size_t(target)]),
                   OdometryInput{robot.pose, std::nullopt});
        if (d.arrived) arrivals[size_t(d.arrivedWaypoint)] = robot.pose;
        drovePoor = drovePoor || d.state == HomingState::Odometry;
        robot.apply(d.command);
      }
      if (!odometry) {
        QCOMPARE(d.state, HomingState::Lost);
        QCOMPARE(m.target(), 1);
        QVERIFY(!drovePoor);
        continue;
      }
      QCOMPARE(d.state, HomingState::Finished);
      QVERIFY(drovePoor);
      const double off =
          std::hypot(arrivals[1].x_m - taught[1].x_m, arrivals[1].z_m - taught[1].z_m);
      QVERIFY2(off < 0.03, qPrintable(QString("waypoint 1 missed by %1 m").arg(off)));
      QVERIFY2(std::hypot(robot.pose.x_m - 2.5, robot.pose.z_m - 1.6) < 0.03,
               qPrintable(QString("ended at %1, %2").arg(robot.pose.x_m).arg(robot.pose.z_m)));
      QVERIFY2(std::abs(robot.pose.heading_deg - 90.0) < 0.5,
               qPrintable(QString::number(robot.pose.heading_deg)));
    }
  }

  void aLegWhoseViewRunsOutIsFinishedOnOdometry() {
    // The final waypoint faces a blank wall: its view matches until 1.2 m before it, then
    // nothing. The leg is finished on the taught odometry and the heading aligned on it; without
    // it the search finds nothing and the replay ends lost.
    const retrace::Pose2D goal{0.0, 3.0, 0.0};
    for (const bool odometry : {true, false}) {
      MvhParameters p;
      p.odometry_finish = odometry ? 1 : 0;
      MvhStateMachine m(p, 1.0, 1, taughtRoute({goal}, {false}, {false}));
      Unicycle robot;
      HomingDecision d;
      bool sawOdometry = false;
      for (double t = 0.0;
           t < 400.0 && (d.state != HomingState::Finished && d.state != HomingState::Lost);
           t += kDt) {
        const bool blank = std::hypot(robot.pose.x_m - goal.x_m, robot.pose.z_m - goal.z_m) < 1.2;
        d = m.step(t, blank ? unseen() : viewOf(robot.pose, goal),
                   OdometryInput{robot.pose, std::nullopt});
        sawOdometry = sawOdometry || d.state == HomingState::Odometry;
        robot.apply(d.command);
      }
      QCOMPARE(sawOdometry, odometry);
      if (!odometry) {
        QCOMPARE(d.state, HomingState::Lost);
        QCOMPARE(d.command.v_mps, 0.0);
        continue;
      }
      QCOMPARE(d.state, HomingState::Finished);
      QVERIFY2(std::hypot(robot.pose.x_m - goal.x_m, robot.pose.z_m - goal.z_m) < 0.02,
               qPrintable(QString("ended at %1, %2").arg(robot.pose.x_m).arg(robot.pose.z_m)));
      QVERIFY(std::abs(robot.pose.heading_deg) < 0.5);
    }
  }

  void aViewWithoutPhiAtTheDepartureSetsOffOnTheTaughtBearing() {
    // The target is 3 m ahead, beyond odometry_max_m, in front of a flat wall: its view matches
    // from the start but gives no φ until 1.5 m before it. At the departure the taught odometry
    // gives the bearing, and the robot sets off straight and arrives. Without the bearing check
    // (the paper) it turns at the search rate while the direction is unknown, away from the view.
    const retrace::Pose2D goal{0.0, 3.0, 0.0};
    for (const bool check : {true, false}) {
      MvhParameters p;
      if (!check) p.odometry_bearing_check_deg = 0.0;
      QVERIFY(p.odometry_max_m < 3.0);
      MvhStateMachine m(p, 1.0, 1, taughtRoute({goal}, {false}, {false}));
      Unicycle robot;
      HomingDecision d;
      double widest_deg = 0.0;
      std::optional<retrace::Pose2D> arrival;
      for (double t = 0.0; t < 60.0 && !arrival && d.state != HomingState::Lost; t += kDt) {
        MotionEstimate e = viewOf(robot.pose, goal);
        if (std::hypot(robot.pose.x_m - goal.x_m, robot.pose.z_m - goal.z_m) > 1.5) {
          e.phiUnknown = true;
          e.phi_deg = 0.0;
        }
        d = m.step(t, e, OdometryInput{robot.pose, std::nullopt});
        if (d.arrived) arrival = robot.pose;
        if (robot.pose.z_m < 0.5) {
          widest_deg = std::max(widest_deg, std::abs(retrace::wrapDeg(robot.pose.heading_deg)));
        }
        robot.apply(d.command);
      }
      if (!check) {
        QVERIFY2(widest_deg > 25.0, qPrintable(QString::number(widest_deg)));
        continue;
      }
      QVERIFY2(widest_deg < 2.0, qPrintable(QString::number(widest_deg)));
      QVERIFY(arrival);
      QVERIFY2(std::hypot(arrival->x_m - goal.x_m, arrival->z_m - goal.z_m) < 0.1,
               qPrintable(QString("arrived at %1, %2").arg(arrival->x_m).arg(arrival->z_m)));
    }
  }

  void aFailedSearchGoesBackToWhereTheViewLastMatched() {
    // Past z = 1.8 m nothing of waypoint 1 can be seen, from any heading. The search there
    // fails; the robot goes back along the odometry to where the view last matched, faces as it
    // did there, sees the target and approaches again. It cannot get through, so in the end it
    // is lost, standing still. Without recover_last_match it is lost at the first failed search.
    const std::vector<retrace::Pose2D> taught{{0.0, 1.0, 0.0}, {0.0, 3.5, 0.0}};
    for (const bool recover : {true, false}) {
      MvhParameters p;
      p.odometry_finish = 0;
      p.recover_last_match = recover ? 1 : 0;
      MvhStateMachine m(p, 1.0, 2, taughtRoute(taught, {false, false}, {false, false}));
      Unicycle robot;
      HomingDecision d;
      bool recovered = false, approachedAgain = false;
      double backAt_z = 0.0;
      for (double t = 0.0; t < 600.0 && d.state != HomingState::Lost; t += kDt) {
        const bool hidden = m.target() == 1 && robot.pose.z_m > 1.8;
        d = m.step(t, hidden ? unseen() : viewOf(robot.pose, taught[size_t(m.target())]),
                   OdometryInput{robot.pose, std::nullopt});
        if (d.state == HomingState::Recover) {
          recovered = true;
          backAt_z = robot.pose.z_m;
        }
        if (recovered && d.state == HomingState::Approach && d.command.v_mps > 0.0) {
          approachedAgain = true;
        }
        robot.apply(d.command);
      }
      QCOMPARE(d.state, HomingState::Lost);
      QCOMPARE(d.command.v_mps, 0.0);
      QCOMPARE(m.target(), 1);
      QCOMPARE(recovered, recover);
      QCOMPARE(approachedAgain, recover);
      if (recover) QVERIFY2(backAt_z < 1.8, qPrintable(QString::number(backAt_z)));
    }
  }

  void pixelThresholdsScaleWithTheFocalLength() {
    // At twice the focal length, Δv doubles for the same geometry: speed and arrival agree.
    MvhStateMachine a(MvhParameters{}, 1.0, 2);
    MvhStateMachine b(MvhParameters{}, 2.0, 2);
    for (double t : {0.0, 0.1}) QCOMPARE(a.step(t, seen(10.0)).state, b.step(t, seen(20.0)).state);
    const double v = a.step(0.2, seen(10.0)).command.v_mps;
    QVERIFY(v > 0.0);
    QCOMPARE(v, b.step(0.2, seen(20.0)).command.v_mps);
  }

  void operatorStopCommandsZero() {
    MvhStateMachine m(MvhParameters{}, 1.0, 2);
    m.step(0.0, seen(20.0));
    m.stop();
    const HomingDecision d = m.step(0.1, seen(20.0));
    QCOMPARE(d.state, HomingState::Stopped);
    QCOMPARE(d.command.v_mps, 0.0);
  }
};

QTEST_GUILESS_MAIN(TestMvhStateMachine)
#include "tst_mvh_state_machine.moc"
