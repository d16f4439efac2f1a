// The long-horizon task: scene, objects, goal, skills, planning, skill
// geometry, parameter bounds and rewards. Field names are the keys of
// data/task.yaml and data/tasks/*.yaml (docs/tasks.md).
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "planning/cartesian_path.h"
#include "planning/collision_model.h"
#include "planning/ik.h"
#include "planning/planner_config.h"
#include "skills/skill.h"
#include "skills/task_definition.h"
#include "world/scene_config.h"

namespace skillseq::skills {

/// Region a skill's (x, y) parameter is drawn from when exploring [m].
struct ParamBounds {
  std::array<double, 2> x{0.0, 1.0};
  std::array<double, 2> y{-1.0, 0.0};
};

/// How skills move the arm. The defaults are data/task.yaml's (config_test
/// checks that every built-in default equals the shipped file).
struct MotionConfig {
  double velocity_scale{0.85};      ///< Fraction of the URDF joint velocity limits; in (0, 1].
  double acceleration{12.0};        ///< Joint acceleration limit [rad/s^2].
  double line_speed{0.4};           ///< Cartesian segment top speed [m/s].
  double line_acceleration{2.0};    ///< [m/s^2]
  double contact_speed{0.2};        ///< Top speed of strokes in contact (pull, push) [m/s].
  double settle_time{0.02};         ///< Wait after each segment [s].
  double tracking_limit{0.08};      ///< Max |q_ref - q| (inf-norm) before a segment fails [rad].
  double guard_limit{0.03};         ///< Tracking error that ends a guarded push stroke [rad].
  double gripper_close_time{0.4};   ///< [s]
  double gripper_open_time{0.3};    ///< [s]
  /// A gripper action ends early once both fingers have moved slower than
  /// `gripper_still_speed` for this long (stalled on what they hold, or at
  /// their target); the times above are then the maxima [s]. 0 = always wait them out.
  double gripper_settle{0.04};
  double gripper_still_speed{0.002};  ///< [m/s]
  /// Pull, Push and Put end with a planned move back to the home posture
  /// (slower; every skill then starts from the same posture). Off: each skill
  /// ends at its retreat pose and the next one plans from there.
  bool return_home{false};
};

struct PullConfig {
  double approach{0.10};  ///< Pre-grasp distance in front of (x, y) along -x [m].
  double stroke{0.19};    ///< Pull length along -x [m] (below the drawer travel).
  double back_off{0.04};  ///< Retreat along -x after opening, enough to clear the bar [m].
  double lift{0.10};      ///< Rise after the back-off, before going home [m].
  /// The stroke steps the physics at this multiple of physics.dt, a coarser
  /// control rate the pull tolerates (tolerance curves within 0.03 of the base
  /// rate's at 2, 0.10 at 3; docs/performance.md); 1: every physics.dt. In [1, 8].
  int stroke_step_multiple{2};
};

struct GraspConfig {
  /// "friction": the block is held by finger friction alone (default; reliable
  /// with the measured contact settings). "attach": additionally a fixed joint
  /// while both fingers touch the block.
  std::string mode{"friction"};
  double pregrasp_height{0.12};   ///< TCP above the table before descending [m].
  double grasp_height{0.02};      ///< TCP above the table when closing [m].
  double lift_height{0.15};       ///< TCP above the table after lifting [m].
  double yaw_search_radius{0.06};  ///< Align to a block within this distance of (x, y) [m].
  /// The lift (the block in the fingers) steps the physics at this multiple of
  /// physics.dt (grasp and put tolerance curves equal to every-dt's at 2, within
  /// 0.03 at 4); 1: every dt. In [1, 8].
  int lift_step_multiple{2};
  /// The heights above are measured from "table" (the table top: the paper's
  /// Grasp, which reaches a block in a drawer or on a block only as far as
  /// the fingers go) or "support" (what the target block rests on: the table,
  /// a drawer's floor or the block below; world::supportHeight).
  std::string height_from{"table"};
  /// When no pre-grasp posture over the aligned yaw is free (a finger would
  /// touch a neighbouring block or a cabinet), try the block's other grasp
  /// axis, a quarter turn away, before failing. Off: the paper's Grasp.
  bool other_axis{false};
};

struct PushConfig {
  double approach{0.06};  ///< Start this far in front of (x, y) along -x [m].
  double stroke{0.22};    ///< Push length along +x [m]; a guard stops it at the stop.
  double back_off{0.08};  ///< Retreat along -x [m].
  /// As pull.stroke_step_multiple, for the guarded stroke (curves equal to the
  /// base rate's at 2, 3 and 4). In [1, 8].
  int stroke_step_multiple{4};
};

struct PutConfig {
  double carry_height{0.2875};    ///< TCP above the table while carrying [m].
  double release_height{0.2175};  ///< TCP above the table when opening [m].
  /// The carry to above (x, y) steps at this multiple of physics.dt; 1 (every
  /// dt) by default: at 3 put's tolerance curve was unchanged, but the oracle's
  /// stage 4 over 300 scenes fell from 0.993 to 0.980 (the block slipped onto the
  /// gripper base in 2 of them). In [1, 8].
  int carry_step_multiple{1};
  /// Put onto a block or a region: the held block's bottom is released this
  /// far above the face it goes on [m] (a drawer: release_height above the table).
  double place_clearance{0.005};
};

struct RewardConfig {
  /// The paper's task's stage rewards, paid once when a stage is first
  /// reached; a task file's goal: gives each stage's reward instead.
  std::array<double, 4> stage{60.0, 70.0, 80.0, 100.0};
  double invalid{-2.0};    ///< A step that reaches no new stage.
  double collision{-8.0};  ///< A step with a collision (replaces `invalid`).
};

struct EnvConfig {
  int max_steps{10};  ///< Skill calls per episode; in [1, 1000].
  RewardConfig rewards;
  /// The learner's observation also carries the block's yaw (learning::TaskEnvironment),
  /// folded into [-pi/4, pi/4): the cube looks the same every quarter turn. The
  /// paper observes positions only (false).
  bool observe_block_yaw{false};
};

/// Index of a task's skill instance (its place in `skills:`).
using SkillIndex = int;

/// The task's planner settings where they differ from the planning library's
/// generic defaults: finer motion checks (check_resolution 0.001).
planning::PlannerConfig defaultTaskPlanner();
/// The task's collision settings: 1 cm padding (tracking deviates a little).
planning::CollisionConfig defaultTaskCollision();
/// Default exploration regions: a margin around where each skill can succeed
/// over the scene's randomization (docs/skills.md, "Parameter bounds").
std::array<ParamBounds, kNumSkills> defaultTaskBounds();
/// The shipped object-frame regions (task.yaml relative_bounds).
std::array<ParamBounds, kNumSkills> defaultRelativeBounds();

/// Every default equals data/task.yaml's value (config_test checks it), so an
/// empty task file and the shipped one run the same task. ik.preferred is not a
/// default of its own: unless the file sets it, it is the scene's control.home.
struct TaskConfig {
  std::string source;  ///< The file this came from.
  world::SceneConfig scene;
  planning::PlannerConfig planner{defaultTaskPlanner()};
  planning::IkConfig ik;
  planning::CollisionConfig collision{defaultTaskCollision()};
  planning::CartesianConfig cartesian;
  MotionConfig motion;
  PullConfig pull;
  GraspConfig grasp;
  PushConfig push;
  PutConfig put;
  /// Each skill's (x, y) exploration region in the world frame, indexed by
  /// SkillId: the paper's task's boxes, used by files without objects:.
  std::array<ParamBounds, kNumSkills> bounds{defaultTaskBounds()};
  /// Each skill's (x, y) region relative to its reference point (the learner's
  /// low_level.parameter_frame: object; unused in the world frame). Reference
  /// points: Grasp and Put on a block the block's centre, Pull and Push the
  /// handle bar centre, Put into a drawer the drawer box centre (the handle +
  /// handle.offset + drawer.depth / 2 along x), Put on a region its centre.
  std::array<ParamBounds, kNumSkills> relative_bounds{defaultRelativeBounds()};
  /// bounds: and relative_bounds: entries keyed by a skill instance's name.
  std::map<std::string, ParamBounds> instance_bounds, instance_relative_bounds;
  /// With objects: in the file, instances without an instance_bounds entry get
  /// a world box derived from where their target is sampled (derivedBounds);
  /// without, the skill's `bounds` box.
  bool derive_bounds{false};
  EnvConfig env;
  /// The objects' goal and skills (the objects themselves: scene.objects).
  TaskDefinition task{defaultTaskDefinition()};

  const ParamBounds& boundsOf(SkillId skill) const { return bounds[static_cast<std::size_t>(skill)]; }
  /// World-frame exploration box of skill instance `i`.
  ParamBounds instanceBounds(SkillIndex i) const;
  /// Object-frame box of skill instance `i`.
  ParamBounds instanceRelativeBounds(SkillIndex i) const;

  /// Reads a task file: its `base:` file's keys first (relative paths are
  /// relative to the file that names them), then its own; `overrides` (if
  /// given) over both. @throws ConfigError.
  static TaskConfig load(const std::string& path, const ConfigMap* overrides = nullptr);
  /// Reads the sections of `map` over the defaults; `dir` resolves relative
  /// paths of keys whose layer is not a file.
  static TaskConfig read(ConfigMap& map, const std::string& dir);
};

/// A rectangle of sampled points [m].
struct Span {
  double x0, x1, y0, y1;
};
/// Where block `block`'s centre is sampled (a drawer's block over both of the
/// drawer's positions, a stacked block over its base's span).
Span sampledBlockSpan(const world::SceneConfig& scene, int block);

/// The world-frame box of instance `i` derived from its target's sampled
/// reference points (both drawer positions for a drawer), widened by its
/// relative box: what a learner in the world frame may need to explore.
ParamBounds derivedBounds(const TaskConfig& config, SkillIndex i);

/// The file with its `base:` chain as one layered map (the base's keys below).
/// @throws ConfigError for a missing base or a cycle.
ConfigMap loadTaskMap(const std::string& path);

/// $SKILLSEQ_DATA/task.yaml (or the source tree's): the paper's task, whose
/// objects, goal and skills are the defaults; tasks/drawer_block.yaml writes
/// them out and loads to the same TaskConfig.
std::string defaultTaskPath();
/// $SKILLSEQ_DATA/tasks: the shipped task files.
std::string tasksDir();
/// The shipped tasks: the stems of tasksDir()/*.yaml, sorted.
std::vector<std::string> shippedTaskNames();
/// A task by file path, or by name (a file NAME.yaml in tasksDir()).
/// @throws ConfigError naming the shipped tasks when neither exists.
std::string resolveTaskPath(const std::string& path_or_name);
/// A config's task key: `text` relative to `dir`, or, when no such file is
/// there and `text` has no '/', a shipped task of that name; else dir/text
/// (whose loading then reports it missing). Lexically normal.
std::string taskPathFrom(const std::string& dir, const std::string& text);

}  // namespace skillseq::skills
