#include "hardware/sim/SimRobot.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Clock.h"
#include "hardware/Logging.h"
#include "hardware/sim/Collision.h"

namespace retrace::sim {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr int kBisectionSteps = 40;

double clampMagnitude(double value, double limit, bool* clamped) {
  if (limit <= 0.0 || std::abs(value) <= limit) return value;
  *clamped = true;
  return std::copysign(limit, value);
}

}  // namespace

SimRobot::SimRobot(const World& world, const Clock& clock, SimRobotSettings settings,
                   QObject* parent)
    : hw::Robot(parent),
      world_(world),
      clock_(clock),
      settings_(std::move(settings)),
      t_s_(clock.now_s()),
      noise_(settings_.odometry_seed) {
  if (!(settings_.max_substep_s > 0.0)) settings_.max_substep_s = SimRobotSettings{}.max_substep_s;
  if (world_.route) truth_ = odom_ = world_.route->start;
}

SimRobot::~SimRobot() = default;

bool SimRobot::open(QString* /*error*/) {
  if (!open_) {
    open_ = true;
    statusDirty_ = true;
    flushSignals();
  }
  return true;
}

void SimRobot::close() {
  if (!open_) return;
  open_ = false;
  stopNow();
  statusDirty_ = true;
  flushSignals();
}

void SimRobot::command(double v_mps, double w_dps) {
  if (!open_) {
    if (!loggedNotOpen_) qCWarning(lcSim) << "command ignored: the simulated robot is not open";
    loggedNotOpen_ = true;
    return;
  }
  if (linkLost_) return;  // the bytes never arrive
  if (estop_) {
    if (!loggedEstopIgnore_) qCInfo(lcSim) << "command ignored: emergency stop is active";
    loggedEstopIgnore_ = true;
    return;
  }
  if (!std::isfinite(v_mps) || !std::isfinite(w_dps)) {
    qCWarning(lcSim) << "non-finite command" << v_mps << w_dps << "taken as stop";
    v_mps = w_dps = 0.0;
  }
  const RobotSpec& spec = world_.robot;
  bool speedClamped = false;
  bool turnClamped = false;
  v_mps = clampMagnitude(v_mps, spec.max_speed_mps, &speedClamped);
  w_dps = clampMagnitude(w_dps, spec.max_turn_dps, &turnClamped);
  if (speedClamped && !loggedSpeedClamp_) {
    qCInfo(lcSim) << "speed command clamped to the limit of" << spec.max_speed_mps
                  << "m/s (logged once)";
    loggedSpeedClamp_ = true;
  }
  if (turnClamped && !loggedTurnClamp_) {
    qCInfo(lcSim) << "turn command clamped to the limit of" << spec.max_turn_dps
                  << "deg/s (logged once)";
    loggedTurnClamp_ = true;
  }
  queue_.push_back({clock_.now_s() + std::max(0.0, spec.latency_s), Twist{v_mps, w_dps}});
}

void SimRobot::emergencyStop() {
  stopNow();
  if (!estop_) {
    estop_ = true;
    loggedEstopIgnore_ = false;
    statusDirty_ = true;
  }
  flushSignals();
}

void SimRobot::clearEmergencyStop() {
  if (!estop_) return;
  estop_ = false;
  statusDirty_ = true;
  flushSignals();
}

hw::OdometrySample SimRobot::odometry() const {
  return hw::OdometrySample{t_s_, odom_, lastMotion_.v_mps, lastMotion_.w_dps};
}

hw::RobotStatus SimRobot::status() const {
  hw::RobotStatus s;
  s.connected = open_ && !linkLost_;
  s.protocol = QStringLiteral("sim");
  s.emergencyStopped = estop_;
  s.fault = fault_;
  s.faultMessage = faultMessage_;
  return s;
}

void SimRobot::advance() { advanceTo(clock_.now_s()); }

void SimRobot::advanceTo(double t_target_s) {
  const double start_s = t_s_;
  const RobotSpec& spec = world_.robot;
  while (t_s_ < t_target_s) {
    applyDueEvents();
    const double t1 = substepEnd(t_target_s);
    const double dt = t1 - t_s_;
    const Twist next{rampToward(current_.v_mps, target_.v_mps, spec.max_accel_mps2, dt),
                     rampToward(current_.w_dps, target_.w_dps, spec.max_turn_accel_dps2, dt)};
    // Speeds are linear over the sub-step, so their means give its exact distance and turn.
    const Twist mean = stalledWheelMotion(
        {(current_.v_mps + next.v_mps) / 2.0, (current_.w_dps + next.w_dps) / 2.0}, stalled_,
        settings_.wheel_base_m);
    current_ = next;
    lastMotion_ = mean;
    moveBy(mean.v_mps * dt, mean.w_dps * dt, t1);
    t_s_ = t1;
  }
  if (t_s_ != start_s) emit odometryChanged(odometry());
  flushSignals();
}

void SimRobot::applyDueEvents() {
  const RobotSpec& spec = world_.robot;
  while (!queue_.empty() && queue_.front().t_effective_s <= t_s_) {
    target_ = queue_.front().twist;
    queue_.pop_front();
    if (spec.watchdog_s > 0.0) {
      watchdogArmed_ = true;
      watchdogDeadline_s_ = t_s_ + spec.watchdog_s;
    }
  }
  if (watchdogArmed_ && watchdogDeadline_s_ <= t_s_) {
    watchdogArmed_ = false;
    if (target_ != Twist{}) qCDebug(lcSim) << "watchdog: no command for" << spec.watchdog_s << "s";
    target_ = {};
  }
  // A ramp whose end is below the time resolution is finished.
  if (t_s_ + rampDuration(current_.v_mps, target_.v_mps, spec.max_accel_mps2) <= t_s_)
    current_.v_mps = target_.v_mps;
  if (t_s_ + rampDuration(current_.w_dps, target_.w_dps, spec.max_turn_accel_dps2) <= t_s_)
    current_.w_dps = target_.w_dps;
}

double SimRobot::substepEnd(double t_target_s) const {
  const RobotSpec& spec = world_.robot;
  double t1 = std::min(t_target_s, t_s_ + settings_.max_substep_s);
  if (!queue_.empty()) t1 = std::min(t1, queue_.front().t_effective_s);
  if (watchdogArmed_) t1 = std::min(t1, watchdogDeadline_s_);
  if (current_.v_mps != target_.v_mps && spec.max_accel_mps2 > 0.0)
    t1 = std::min(t1, t_s_ + rampDuration(current_.v_mps, target_.v_mps, spec.max_accel_mps2));
  if (current_.w_dps != target_.w_dps && spec.max_turn_accel_dps2 > 0.0)
    t1 = std::min(t1, t_s_ + rampDuration(current_.w_dps, target_.w_dps, spec.max_turn_accel_dps2));
  return t1;
}

bool SimRobot::moveBy(double ds_m, double dh_deg, double t1_s) {
  const double radius = world_.robot.radius_m;
  const Pose2D candidate = integrateArc(truth_, ds_m, dh_deg);
  auto turnOnly = [&] {
    truth_ = integrateArc(truth_, 0.0, dh_deg);
    updateOdometry(0.0, dh_deg);
    current_.v_mps = 0.0;
    lastMotion_.v_mps = 0.0;
    return false;
  };
  std::optional<Contact> contact =
      deepestContact(world_, {candidate.x_m, candidate.z_m}, radius, t1_s);
  if (fault_ == hw::RobotFault::Collision) {
    const double away = (candidate.x_m - truth_.x_m) * contactNormalX_ +
                        (candidate.z_m - truth_.z_m) * contactNormalZ_;
    if (away <= 0.0) return turnOnly();
    if (!contact) {
      fault_ = linkLost_ ? hw::RobotFault::LinkLost : hw::RobotFault::None;
      faultMessage_.clear();
      statusDirty_ = true;
    } else if (int(contact->kind) == faultObstacleKind_ && contact->index == faultObstacleIndex_) {
      return turnOnly();
    }
  }
  if (!contact) {
    truth_ = candidate;
    updateOdometry(ds_m, dh_deg);
    return true;
  }
  // Contact: find the last collision-free point of this sub-step's arc.
  double lo = 0.0;
  std::optional<Contact> here = deepestContact(world_, {truth_.x_m, truth_.z_m}, radius, t1_s);
  if (here) {
    contact = here;  // the obstacle came to the robot (an actor)
  } else {
    double hi = 1.0;
    for (int i = 0; i < kBisectionSteps; ++i) {
      const double mid = (lo + hi) / 2.0;
      const Pose2D p = integrateArc(truth_, ds_m * mid, dh_deg * mid);
      if (auto c = deepestContact(world_, {p.x_m, p.z_m}, radius, t1_s)) {
        hi = mid;
        contact = c;
      } else {
        lo = mid;
      }
    }
  }
  const Pose2D previous = truth_;
  truth_ = integrateArc(truth_, ds_m * lo, dh_deg * lo);
  updateOdometry(ds_m * lo, dh_deg * lo);
  double nx = truth_.x_m - contact->point.x;
  double nz = truth_.z_m - contact->point.z;
  if (std::hypot(nx, nz) < 1e-9) {  // centre on the obstacle: push back against the motion
    nx = previous.x_m - candidate.x_m;
    nz = previous.z_m - candidate.z_m;
  }
  if (std::hypot(nx, nz) < 1e-12) {
    nx = -std::sin(truth_.heading_deg * kDegToRad);
    nz = -std::cos(truth_.heading_deg * kDegToRad);
  }
  const double n = std::hypot(nx, nz);
  contactNormalX_ = nx / n;
  contactNormalZ_ = nz / n;
  collide(*contact);
  return false;
}

void SimRobot::collide(const Contact& contact) {
  ++collisions_;
  fault_ = hw::RobotFault::Collision;
  faultObstacleKind_ = int(contact.kind);
  faultObstacleIndex_ = contact.index;
  faultMessage_ = tr("collision with %1 at (%2, %3)")
                      .arg(contact.name(world_))
                      .arg(truth_.x_m, 0, 'f', 3)
                      .arg(truth_.z_m, 0, 'f', 3);
  current_ = target_ = lastMotion_ = {};
  statusDirty_ = true;
  raise(hw::RobotFault::Collision, faultMessage_);
}

void SimRobot::updateOdometry(double ds_m, double dh_deg) {
  double n1 = 0.0;
  double n2 = 0.0;
  noise_.pair(&n1, &n2);
  const double sigma = std::max(0.0, world_.robot.odometry_noise);
  // Variance proportional to the increment (1 m and 1 rad references): independent of sub-steps.
  const double ds = ds_m + sigma * std::sqrt(std::abs(ds_m)) * n1;
  const double dh = dh_deg + sigma * std::sqrt(std::abs(dh_deg * kDegToRad)) * n2 / kDegToRad;
  odom_ = integrateArc(odom_, ds, dh);
}

void SimRobot::stopNow() {
  queue_.clear();
  current_ = target_ = lastMotion_ = {};
  watchdogArmed_ = false;
}

Twist SimRobot::actualTwist() const {
  return stalledWheelMotion(current_, stalled_, settings_.wheel_base_m);
}

void SimRobot::clearFault() {
  if (fault_ != hw::RobotFault::Collision) return;
  fault_ = linkLost_ ? hw::RobotFault::LinkLost : hw::RobotFault::None;
  faultMessage_.clear();
  statusDirty_ = true;
  flushSignals();
}

void SimRobot::setPose(const Pose2D& pose) {
  truth_ = odom_ = pose;
  stopNow();
  if (fault_ == hw::RobotFault::Collision) {
    fault_ = linkLost_ ? hw::RobotFault::LinkLost : hw::RobotFault::None;
    faultMessage_.clear();
    statusDirty_ = true;
  }
  emit odometryChanged(odometry());
  flushSignals();
}

void SimRobot::resetOdometry(const Pose2D& pose) {
  odom_ = pose;
  emit odometryChanged(odometry());
}

void SimRobot::setStalledWheel(Wheel wheel) {
  if (wheel == stalled_) return;
  stalled_ = wheel;
  qCInfo(lcSim) << "stalled wheel:"
                << (wheel == Wheel::Left    ? "left"
                    : wheel == Wheel::Right ? "right"
                                            : "none");
}

void SimRobot::setLinkLost(bool lost) {
  if (lost == linkLost_) return;
  linkLost_ = lost;
  if (lost) {
    queue_.clear();  // commands in flight are lost with the link
    if (fault_ == hw::RobotFault::None) {
      fault_ = hw::RobotFault::LinkLost;
      faultMessage_ = tr("link to the simulated robot lost");
    }
    raise(hw::RobotFault::LinkLost, tr("link to the simulated robot lost"));
  } else if (fault_ == hw::RobotFault::LinkLost) {
    fault_ = hw::RobotFault::None;
    faultMessage_.clear();
  }
  statusDirty_ = true;
  flushSignals();
}

void SimRobot::setOdometrySeed(std::uint64_t seed) {
  settings_.odometry_seed = seed;
  noise_.reseed(seed);
}

void SimRobot::raise(hw::RobotFault fault, const QString& message) {
  qCWarning(lcSim).noquote() << message;
  pendingFaults_.push_back({fault, message});
}

void SimRobot::flushSignals() {
  // Signals go out after the state is consistent, so slots may call back into the robot.
  std::vector<PendingFault> faults;
  faults.swap(pendingFaults_);
  const bool dirty = statusDirty_;
  statusDirty_ = false;
  for (const PendingFault& f : faults) emit faultRaised(f.fault, f.message);
  if (dirty) emit statusChanged(status());
}

}  // namespace retrace::sim
