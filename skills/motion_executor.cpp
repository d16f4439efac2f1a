#include "skills/motion_executor.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "planning/cartesian_path.h"
#include "planning/ik.h"
#include "planning/trajectory.h"
#include "world/error.h"

namespace skillseq::skills {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Arc-length position s(t) of a trapezoidal (or triangular) speed profile.
struct SpeedProfile {
  double length, v, a, t_acc, t_total;
  SpeedProfile(double L, double v_max, double a_max) : length(L), v(v_max), a(a_max) {
    if (L <= 0.0) {
      t_acc = t_total = 0.0;
      return;
    }
    if (v * v / a > L) v = std::sqrt(L * a);  // triangular
    t_acc = v / a;
    t_total = 2.0 * t_acc + (L - v * v / a) / v;
  }
  void at(double t, double& s, double& sd) const {
    if (t <= 0.0) { s = 0.0; sd = 0.0; return; }
    if (t >= t_total) { s = length; sd = 0.0; return; }
    if (t < t_acc) { s = 0.5 * a * t * t; sd = a * t; return; }
    const double t_dec = t_total - t_acc;
    if (t <= t_dec) { s = 0.5 * a * t_acc * t_acc + v * (t - t_acc); sd = v; return; }
    const double r = t_total - t;
    s = length - 0.5 * a * r * r;
    sd = a * r;
  }
};

}  // namespace

MotionExecutor::MotionExecutor(world::World& world, const TaskConfig& config,
                               std::shared_ptr<const planning::Kinematics> kinematics)
    : world_(world),
      config_(config),
      kinematics_(std::move(kinematics)),
      collision_(world.robotPtr(), config.collision) {
  const char* trace = std::getenv("SKILLSEQ_TRACE");  // diagnostics only: prints, never changes results
  trace_ = trace && *trace && *trace != '0';
  planner_ = std::make_unique<planning::MotionPlanner>(
      kinematics_->lower(), kinematics_->upper(), [this](const Vector7d& q) { return valid(q); },
      config.planner);
  robot_part_.assign(world_.parts().size(), 0);
  for (std::size_t i = 0; i < world_.parts().size(); ++i)
    robot_part_[i] = world_.isRobotPart(static_cast<int>(i)) ? 1 : 0;
}

Vector7d MotionExecutor::home() const {
  Vector7d q;
  for (int j = 0; j < 7; ++j) q[j] = config_.scene.control.home[static_cast<std::size_t>(j)];
  return q;
}

Eigen::Isometry3d MotionExecutor::toolPose() const {
  return kinematics_->tcpPose(world_.jointPositions());
}

bool MotionExecutor::valid(const Vector7d& q) const {
  if (collision_.isValid(q, finger_q_)) return true;
  last_invalid_ = q;
  return false;
}

std::string MotionExecutor::describeCollision(const Vector7d& q) const {
  std::string out;
  for (const planning::CollisionPair& p : collision_.check(q, finger_q_).pairs)
    out += (out.empty() ? "" : ", ") + p.a + "|" + p.b;
  return out.empty() ? "none" : out;
}

void MotionExecutor::begin(Rng rng) {
  rng_ = rng;
  outcome_ = SkillOutcome{};
  failed_ = false;
  allowed_.clear();
  planner_allowed_.clear();
  const auto t0 = Clock::now();
  collision_.syncScene(world_);
  collision_.clearAllowedContacts();
  collision_.detachObject();
  attachHeldBlock();
  outcome_.sync_ms += msSince(t0);
  outcome_.plan_ms += msSince(t0);
  hold_q_ = world_.jointPositions();
  finger_q_ = world_.fingerPositions()[0];
  world_.clearContactLog();
}

void MotionExecutor::attachHeldBlock() {
  const world::PartIds& p = world_.partIds();
  const auto& touching = world_.touching();
  auto touches = [&](int a, int b) {
    return std::binary_search(touching.begin(), touching.end(), std::make_pair(std::min(a, b), std::max(a, b)));
  };
  for (std::size_t i = 0; i < p.blocks.size(); ++i) {
    if (!touches(p.blocks[i], p.finger_left) || !touches(p.blocks[i], p.finger_right)) continue;
    const world::WorldState s = world_.state();
    collision_.attachObject(p.blocks[i], s.X_WT.inverse() * s.blocks[i].X_WB);
    return;
  }
  collision_.detachObject();
}

void MotionExecutor::syncScene() {
  const auto t0 = Clock::now();
  collision_.syncScene(world_);
  attachHeldBlock();
  outcome_.sync_ms += msSince(t0);
  outcome_.plan_ms += msSince(t0);
}

void MotionExecutor::allow(const std::vector<ContactAllowance>& allowed) { allowed_ = allowed; }

void MotionExecutor::plannerAllow(const std::vector<ContactAllowance>& allowed) {
  std::vector<planning::AllowedContact> fcl;
  for (const ContactAllowance& a : allowed) {
    planning::AllowedContact c;
    for (int link : a.links) c.links.push_back(world_.robot().link(link).name);
    if (a.attached) c.links.emplace_back(planning::kAttachedName);
    c.part = a.part;
    fcl.push_back(std::move(c));
  }
  collision_.setAllowedContacts(std::move(fcl));
  planner_allowed_ = allowed;
}

SkillOutcome MotionExecutor::finish() {
  checkContacts();
  return outcome_;
}

bool MotionExecutor::fail(SkillStatus status, const std::string& reason) {
  if (!failed_) {
    failed_ = true;
    outcome_.status = status;
    outcome_.reason = reason;
  }
  return false;
}

void MotionExecutor::stepWorld(int n) {
  const auto t0 = Clock::now();
  world_.step(n);
  outcome_.physics_ms += msSince(t0);
  outcome_.sim_steps += static_cast<std::uint64_t>(n);
}

void MotionExecutor::checkContacts() {
  if (outcome_.collision) return;
  const auto t0 = Clock::now();
  checkContactsImpl();
  outcome_.contact_ms += msSince(t0);
}

void MotionExecutor::checkContactsImpl() {
  for (const auto& [a, b] : world_.touching()) {
    const bool ra = robot_part_[static_cast<std::size_t>(a)] != 0;
    const bool rb = robot_part_[static_cast<std::size_t>(b)] != 0;
    if (ra == rb) continue;  // env-env contacts are physics, robot-robot are not simulated
    const int link = ra ? a : b;
    const int part = ra ? b : a;
    bool ok = false;
    for (const ContactAllowance& al : allowed_)
      if (al.part == part && std::find(al.links.begin(), al.links.end(), link) != al.links.end()) ok = true;
    if (!ok) {
      outcome_.collision = true;
      outcome_.collision_pair = world_.parts()[static_cast<std::size_t>(link)].name + "|" +
                                world_.parts()[static_cast<std::size_t>(part)].name;
      return;
    }
  }
}

bool MotionExecutor::track(const std::vector<double>& t, const std::vector<Vector7d>& q,
                           const std::vector<Vector7d>& qd, LineMode mode, const std::string& phase,
                           int step_multiple) {
  // A guard ends the line when the arm stalls: that takes every joint's force limit.
  world_.setWholeArmCompliance(mode == LineMode::kGuarded);
  const bool ok = trackImpl(t, q, qd, mode, phase, step_multiple);
  world_.setWholeArmCompliance(false);
  if (trace_) {
    const world::WorldState s = world_.state();
    std::string objects;
    char buf[96];
    for (const world::DrawerState& d : s.drawers) {
      std::snprintf(buf, sizeof buf, ", drawer %.4f", d.opening);
      objects += buf;
    }
    for (const world::BlockState& b : s.blocks) {
      std::snprintf(buf, sizeof buf, ", block (%.3f %.3f %.3f)", b.X_WB.translation().x(), b.X_WB.translation().y(),
                    b.X_WB.translation().z());
      objects += buf;
    }
    std::fprintf(stderr, "  [%s] %s  %.2f s, err %.4f rad%s, fingers %.4f%s\n", phase.c_str(),
                 ok ? "ok" : outcome_.reason.c_str(), t.back() - t.front(), (q.back() - s.q).cwiseAbs().maxCoeff(),
                 objects.c_str(), s.finger_left, outcome_.collision ? (" collision " + outcome_.collision_pair).c_str() : "");
  }
  return ok;
}

bool MotionExecutor::trackImpl(const std::vector<double>& t, const std::vector<Vector7d>& q,
                               const std::vector<Vector7d>& qd, LineMode mode, const std::string& phase,
                               int step_multiple) {
  const double limit = mode == LineMode::kGuarded ? config_.motion.guard_limit : config_.motion.tracking_limit;
  const auto t0 = Clock::now();
  // The samples are step_multiple x physics.dt apart; the world steps as long.
  struct Rate {
    world::World& w;
    Rate(world::World& world, int m) : w(world) { w.setStepMultiple(m); }
    ~Rate() { w.setStepMultiple(1); }
  };
  std::optional<Rate> rate;
  if (step_multiple != 1) rate.emplace(world_, step_multiple);
  for (std::size_t i = 1; i < t.size(); ++i) {
    world_.setArmTarget(q[i], qd[i]);
    hold_q_ = q[i];
    world_.step();
    ++outcome_.sim_steps;
    checkContacts();
    if (world_.diverged()) {
      outcome_.physics_ms += msSince(t0);
      return fail(SkillStatus::kPhysicsDiverged, phase + ": physics diverged (" + world_.divergence() + ")");
    }
    if (outcome_.collision && mode != LineMode::kContact && mode != LineMode::kGuarded) {
      outcome_.physics_ms += msSince(t0);
      world_.setArmTarget(world_.jointPositions());
      hold_q_ = world_.jointPositions();
      return fail(SkillStatus::kCollision, phase + ": unexpected contact " + outcome_.collision_pair);
    }
    const double err = (q[i] - world_.jointPositions()).cwiseAbs().maxCoeff();
    if (err > limit) {
      // Hold where the arm is rather than where it was told to be.
      hold_q_ = world_.jointPositions();
      world_.setArmTarget(hold_q_);
      outcome_.physics_ms += msSince(t0);
      if (mode == LineMode::kGuarded) return true;
      return fail(SkillStatus::kTrackingError, phase + ": tracking error " + std::to_string(err) + " rad");
    }
  }
  outcome_.physics_ms += msSince(t0);
  rate.reset();
  hold(config_.motion.settle_time);
  return true;
}

void MotionExecutor::hold(double seconds) {
  world_.setArmTarget(hold_q_);
  const int n = static_cast<int>(std::lround(seconds / config_.scene.physics.dt));
  for (int i = 0; i < n; ++i) {
    stepWorld(1);
    checkContacts();
  }
}

bool MotionExecutor::solvePose(const Eigen::Isometry3d& X_WT, Vector7d& q, const std::string& phase,
                               const Acceptor& accept, bool record_failure) {
  if (failed_) return false;
  const auto t0 = Clock::now();
  const planning::IkResult ik = planning::solveIk(
      *kinematics_, X_WT, world_.jointPositions(), config_.ik, rng_,
      [&](const Vector7d& c) { return valid(c) && (!accept || accept(c)); });
  outcome_.ik_ms += msSince(t0);
  if (!ik.solved()) {
    if (!record_failure) return false;
    return fail(SkillStatus::kUnreachable,
                phase + ": IK " + std::string(planning::toString(ik.status)) + " (residual " +
                    std::to_string(ik.position_error) + " m" +
                    (ik.rejected > 0 ? ", " + std::to_string(ik.rejected) + " solutions in collision: " +
                                           describeCollision(last_invalid_)
                                     : "") +
                    ")");
  }
  q = ik.q;
  return true;
}

bool MotionExecutor::moveToPose(const Eigen::Isometry3d& X_WT, const std::string& phase,
                                const Acceptor& accept, int step_multiple) {
  if (failed_) return false;
  Vector7d q;
  if (!solvePose(X_WT, q, phase, accept)) return false;
  return moveTo(q, phase, step_multiple);
}

bool MotionExecutor::lineFeasible(const Vector7d& q, const Eigen::Isometry3d& X_WT,
                                  const std::vector<ContactAllowance>& allowed, Vector7d* q_end) {
  const std::vector<ContactAllowance> before = planner_allowed_;
  plannerAllow(allowed);
  Rng rng = rng_.fork("line check");  // lines draw nothing; keep rng_ untouched anyway
  const planning::CartesianPath line = planning::planCartesianLine(
      *kinematics_, q, X_WT, config_.cartesian, config_.ik, rng, [this](const Vector7d& c) { return valid(c); });
  plannerAllow(before);
  if (line.ok() && q_end) *q_end = line.waypoints.back();
  return line.ok();
}

bool MotionExecutor::moveTo(const Vector7d& goal, const std::string& phase, int step_multiple) {
  if (failed_) return false;
  finger_q_ = world_.fingerPositions()[0];
  Vector7d start = world_.jointPositions();
  auto t0 = Clock::now();
  std::vector<Vector7d> path;
  if (!valid(start)) {
    // Recovery: the arm ended a previous skill touching something. Back out
    // along the straight joint line toward home to the first free posture.
    const Vector7d h = home();
    bool found = false;
    for (int k = 1; k <= 20 && !found; ++k) {
      const Vector7d q = start + (static_cast<double>(k) / 20.0) * (h - start);
      if (valid(q)) {
        path = {start, q};
        start = q;
        found = true;
      }
    }
    if (!found) {
      outcome_.plan_ms += msSince(t0);
      return fail(SkillStatus::kNoPlan, phase + ": start in collision and no way out toward home");
    }
  }
  const planning::PlanResult plan = planner_->plan(start, goal, rng_.nextU64());
  outcome_.plan_ms += msSince(t0);
  outcome_.shortcut_ms += plan.simplify_ms;
  if (!plan.solved())
    return fail(SkillStatus::kNoPlan, phase + ": planner " + std::string(planning::toString(plan.status)));
  path.insert(path.end(), plan.path.begin() + (path.empty() ? 0 : 1), plan.path.end());
  Vector7d vmax = kinematics_->velocityLimits() * config_.motion.velocity_scale;
  Vector7d amax = Vector7d::Constant(config_.motion.acceleration);
  t0 = Clock::now();
  const planning::JointTrajectory traj =
      planning::timeParameterize(path, vmax, amax, config_.scene.physics.dt * step_multiple);
  outcome_.plan_ms += msSince(t0);
  return track(traj.t, traj.q, traj.qd, LineMode::kFree, phase, step_multiple);
}

bool MotionExecutor::moveLine(const Eigen::Isometry3d& X_WT, double speed, LineMode mode,
                              const std::string& phase, int step_multiple) {
  if (failed_) return false;
  finger_q_ = world_.fingerPositions()[0];
  const Vector7d start = world_.jointPositions();
  auto t0 = Clock::now();
  const planning::CartesianPath line = planning::planCartesianLine(
      *kinematics_, start, X_WT, config_.cartesian, config_.ik, rng_,
      [this](const Vector7d& q) { return valid(q); });
  outcome_.plan_ms += msSince(t0);
  if (!line.ok()) {
    const SkillStatus s = line.status == planning::CartesianPath::Status::kInvalid ? SkillStatus::kNoPlan
                                                                                   : SkillStatus::kUnreachable;
    std::string why = line.detail;
    if (line.status == planning::CartesianPath::Status::kInvalid) why += ": " + describeCollision(last_invalid_);
    return fail(s, phase + ": line " + std::string(planning::toString(line.status)) + " at " +
                       std::to_string(line.fraction) + (why.empty() ? "" : " (" + why + ")"));
  }
  // Arc length along the tool path, then a trapezoidal speed profile along it.
  const std::vector<Vector7d>& w = line.waypoints;
  std::vector<double> s(w.size(), 0.0);
  double max_rate = 0.0;  // max |dq/ds| [rad/m]
  Eigen::Vector3d prev = kinematics_->tcpPose(w[0]).translation();
  for (std::size_t i = 1; i < w.size(); ++i) {
    const Eigen::Vector3d p = kinematics_->tcpPose(w[i]).translation();
    const double ds = std::max((p - prev).norm(), 1e-9);
    s[i] = s[i - 1] + ds;
    max_rate = std::max(max_rate, ((w[i] - w[i - 1]).cwiseAbs().cwiseQuotient(
                                       kinematics_->velocityLimits() * config_.motion.velocity_scale))
                                          .maxCoeff() / ds);
    prev = p;
  }
  double v = speed;
  if (max_rate * v > 1.0) v = 1.0 / max_rate;  // keep every joint within its speed limit
  const SpeedProfile profile(s.back(), v, config_.motion.line_acceleration);
  const double dt = config_.scene.physics.dt * step_multiple;
  const int n = static_cast<int>(std::ceil(profile.t_total / dt));
  std::vector<double> ts(static_cast<std::size_t>(n) + 1);
  std::vector<Vector7d> qs(ts.size()), qds(ts.size());
  std::size_t seg = 1;
  for (int k = 0; k <= n; ++k) {
    double sk = 0, sdk = 0;
    profile.at(k * dt, sk, sdk);
    while (seg + 1 < s.size() && s[seg] < sk) ++seg;
    const double span = s[seg] - s[seg - 1];
    const double f = span > 0 ? std::clamp((sk - s[seg - 1]) / span, 0.0, 1.0) : 1.0;
    ts[static_cast<std::size_t>(k)] = k * dt;
    qs[static_cast<std::size_t>(k)] = w[seg - 1] + f * (w[seg] - w[seg - 1]);
    qds[static_cast<std::size_t>(k)] = span > 0 ? Vector7d((w[seg] - w[seg - 1]) * (sdk / span)) : Vector7d::Zero();
  }
  if (n == 0) return true;
  return track(ts, qs, qds, mode, phase, step_multiple);
}

bool MotionExecutor::gripper(bool close, const std::string& phase) {
  if (failed_) return false;
  if (close) world_.closeGripper(); else world_.openGripper();
  const MotionConfig& m = config_.motion;
  const double dt = config_.scene.physics.dt;
  const int n_max = static_cast<int>(std::lround((close ? m.gripper_close_time : m.gripper_open_time) / dt));
  const int window = static_cast<int>(std::lround(m.gripper_settle / dt));
  world_.setArmTarget(hold_q_);
  std::array<double, 2> f = world_.fingerPositions();
  int still = 0;
  for (int i = 0; i < n_max && !(window > 0 && still >= window); ++i) {
    const std::array<double, 2> before = f;
    stepWorld(1);
    checkContacts();
    f = world_.fingerPositions();
    const double step = m.gripper_still_speed * dt;
    still = std::abs(f[0] - before[0]) < step && std::abs(f[1] - before[1]) < step ? still + 1 : 0;
  }
  finger_q_ = world_.fingerPositions()[0];
  syncScene();  // what the fingers hold (or dropped) has changed
  if (world_.diverged()) return fail(SkillStatus::kPhysicsDiverged, phase + ": physics diverged (" + world_.divergence() + ")");
  return true;
}

}  // namespace skillseq::skills
