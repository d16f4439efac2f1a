// Executes the motions skills are made of (planned free-space moves, Cartesian
// lines, gripper actions) in the ODE world, tracking time-parameterized joint
// trajectories with the joint servos and watching every contact.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "planning/collision_model.h"
#include "planning/kinematics.h"
#include "planning/motion_planner.h"
#include "skills/skill.h"
#include "skills/task_config.h"
#include "world/rng.h"
#include "world/world.h"

namespace skillseq::skills {

using world::Vector7d;

/// How a Cartesian line ends. kGuarded: a tracking error above
/// motion.guard_limit (the arm pressing on something that stopped moving, such
/// as a drawer at its stop) ends the line early and counts as done.
enum class LineMode { kFree, kContact, kGuarded };

/// Contacts that are part of a skill: robot `links` touching world part `part`.
struct ContactAllowance {
  std::vector<int> links;  ///< URDF link indices.
  int part{-1};
  bool attached{false};    ///< Also the held object (planner only: held-block contacts are physics).
};

/// One per environment; not thread-safe.
class MotionExecutor {
 public:
  MotionExecutor(world::World& world, const TaskConfig& config,
                 std::shared_ptr<const planning::Kinematics> kinematics);

  /// Starts a skill: fresh outcome, scene synced into the collision model, a
  /// held block attached to the tool, `rng` for IK restarts and planner seeds.
  void begin(Rng rng);
  /// Contacts that are not collisions (for the contact monitor) from now on.
  void allow(const std::vector<ContactAllowance>& allowed);
  /// Contacts the planner and the line checks ignore from now on: the phase's
  /// intended contacts, and parts the phase itself moves (their synced pose
  /// goes stale). Empty for free moves.
  void plannerAllow(const std::vector<ContactAllowance>& allowed);
  /// Ends the skill and returns what happened.
  SkillOutcome finish();

  /// Plans (OMPL) and executes a free-space move to `goal`.
  /// With `step_multiple` > 1 the path is timed and tracked at that multiple
  /// of physics.dt (as moveLine).
  bool moveTo(const Vector7d& goal, const std::string& phase, int step_multiple = 1);
  /// Extra acceptance test for IK solutions, e.g. "the next Cartesian line
  /// from here is feasible".
  using Acceptor = std::function<bool(const Vector7d&)>;

  /// IK for a tool pose (collision-checked, seeded from the current posture,
  /// and accepted by `accept` if given), then moveTo.
  bool moveToPose(const Eigen::Isometry3d& X_WT, const std::string& phase, const Acceptor& accept = {},
                  int step_multiple = 1);
  /// Whether a straight tool line from posture q to X_WT is feasible (no
  /// motion) with the planner ignoring `allowed`; `q_end` (if given) receives
  /// the posture at its end.
  bool lineFeasible(const Vector7d& q, const Eigen::Isometry3d& X_WT,
                    const std::vector<ContactAllowance>& allowed, Vector7d* q_end = nullptr);
  /// Straight tool line from the current pose to X_WT at `speed` [m/s]. With
  /// `step_multiple` > 1 the line is tracked at that multiple of physics.dt
  /// (World::setStepMultiple; the settle hold after it at the base rate).
  bool moveLine(const Eigen::Isometry3d& X_WT, double speed, LineMode mode, const std::string& phase,
                int step_multiple = 1);
  /// Opens or closes the fingers and waits (arm holding still).
  bool gripper(bool close, const std::string& phase);
  /// Holds the arm still for `seconds`.
  void hold(double seconds);

  /// Collision-free IK for a tool pose; false (with the outcome filled) if none.
  /// `record_failure` false: false without failing the skill (the caller has
  /// another pose to try).
  bool solvePose(const Eigen::Isometry3d& X_WT, Vector7d& q, const std::string& phase,
                 const Acceptor& accept = {}, bool record_failure = true);

  /// Attaches the (first) block both fingers touch to the tool in the
  /// collision model, else detaches.
  void attachHeldBlock();
  /// Re-reads the scene (after the drawer or block moved), keeping the
  /// allowed contacts; re-attaches a held block.
  void syncScene();

  world::World& world() { return world_; }
  const world::World& world() const { return world_; }
  const planning::Kinematics& kinematics() const { return *kinematics_; }
  const TaskConfig& config() const { return config_; }
  Eigen::Isometry3d toolPose() const;
  bool failed() const { return failed_; }
  Vector7d home() const;

 private:
  bool fail(SkillStatus status, const std::string& reason);
  bool track(const std::vector<double>& t, const std::vector<Vector7d>& q,
             const std::vector<Vector7d>& qd, LineMode mode, const std::string& phase, int step_multiple = 1);
  bool trackImpl(const std::vector<double>& t, const std::vector<Vector7d>& q,
                 const std::vector<Vector7d>& qd, LineMode mode, const std::string& phase, int step_multiple);
  void stepWorld(int n);
  void checkContacts();
  void checkContactsImpl();
  bool valid(const Vector7d& q) const;
  /// "a|b, c|d" for the colliding pairs at q (diagnostics in failure reasons).
  std::string describeCollision(const Vector7d& q) const;

  world::World& world_;
  const TaskConfig& config_;
  std::shared_ptr<const planning::Kinematics> kinematics_;
  planning::CollisionModel collision_;
  std::unique_ptr<planning::MotionPlanner> planner_;
  Rng rng_{0};
  SkillOutcome outcome_;
  bool failed_{false};
  std::vector<ContactAllowance> allowed_;
  std::vector<ContactAllowance> planner_allowed_;
  std::vector<char> robot_part_;  // per world part: robot link?
  mutable Vector7d last_invalid_{Vector7d::Zero()};  // for failure reasons
  Vector7d hold_q_{Vector7d::Zero()};
  double finger_q_{0.0};
  bool trace_{false};  // SKILLSEQ_TRACE=1: a line per motion on stderr
};

}  // namespace skillseq::skills
