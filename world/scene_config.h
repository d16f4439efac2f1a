// The drawer scene: geometry, contact and physics settings, randomization
// ranges and stage thresholds. Field names are the keys of data/scenes/*.yaml.
#pragma once

#include <array>
#include <string>

#include "world/scene_objects.h"

namespace skillseq {
class ConfigMap;
}

namespace skillseq::world {

/// World frame = Baxter base (torso) frame: +x ahead, +y left, z up; the floor
/// is at z = -0.93. All lengths [m], masses [kg], times [s].
struct TableConfig {
  double top_z{-0.155};                ///< Table surface height; in [-0.5, 0.2].
  double thickness{0.04};              ///< > 0.
  std::array<double, 2> x{0.35, 1.10};  ///< Extent along x (near, far edge).
  std::array<double, 2> y{-0.80, 0.10};  ///< Extent along y.
};

/// Cabinet: a static box case with an opening toward -x (the robot). Its
/// centre (x, y) is sampled per episode; its bottom stands on the table.
struct CabinetConfig {
  double width{0.295};     ///< Outer size along y.
  double depth{0.25};      ///< Outer size along x.
  double height{0.21};     ///< Outer size along z.
  double side_wall{0.02};  ///< Side and back wall thickness.
  double top{0.02};        ///< Top plate thickness.
  double bottom{0.035};    ///< Bottom plate thickness.
};

/// Drawer: a box open at the top sliding along -x out of the cabinet.
struct DrawerConfig {
  double width{0.25};       ///< Outer size along y.
  double depth{0.225};      ///< Outer size along x.
  double height{0.15};      ///< Outer size along z (bottom underside to wall tops).
  double wall{0.02};        ///< Wall thickness.
  double bottom{0.02};      ///< Bottom thickness.
  double centre_z{0.1125};  ///< Drawer centre above the table top.
  double back_gap{0.005};    ///< Closed drawer's back is this far in front of the case back wall.
  double travel{0.20};      ///< Slider range [0, travel].
  double mass{0.5};
  double damping{2.0};      ///< Slider viscous damping [N s/m].
  double friction{0.5};     ///< Slider Coulomb friction [N]; > 0 keeps Dantzig well posed.
};

/// U-handle on the drawer front, bar along y, at the drawer centre height.
struct HandleConfig {
  double radius{0.01125};  ///< Bar and standoff radius.
  double length{0.125};    ///< Bar length between the standoff axes.
  double offset{0.075};    ///< Bar axis distance in front of the drawer face.
  double mass{0.06};
};

struct BlockConfig {
  double size{0.04};  ///< Cube edge.
  double mass{0.1};
};

/// Contact model: spring-damper soft contacts, Coulomb friction (Approx1).
struct ContactConfig {
  double stiffness{2e4};     ///< Per contact point [N/m].
  double damping{50.0};      ///< Per contact point [N s/m].
  double mu_gripper{1.0};    ///< Finger against block or handle.
  double mu_default{0.5};    ///< Every other pair.
  int max_contacts{4};       ///< Contact points per geom pair; in [1, 16].
};

struct PhysicsConfig {
  double dt{0.004};                 ///< Step [s]; in [1e-4, 0.01].
  std::string stepper{"dantzig"};   ///< "dantzig" (dWorldStep) or "quickstep".
  int quickstep_iterations{50};
  double erp{0.2};
  double cfm{1e-5};
  double gravity{-9.81};            ///< Along z [m/s^2].
  /// The arm links ignore gravity, as Baxter's springs and controller cancel
  /// it; fingers, block and drawer stay under gravity.
  bool arm_gravity_compensation{true};
  double max_speed{20.0};           ///< Above this any body counts as diverged [m/s].
  /// An episode that reaches this many ODE solver messages (Dantzig's "LCP
  /// internal error" on a degenerate pivot) counts as diverged. Isolated ones with
  /// s ~ -1e-17 are round-off: of the claims study's 89 739 training episodes 125
  /// had one and 3 had two, none more; the oracle keeps 100/100 at any value
  /// (docs/scene-and-physics.md). 3 is the smallest that ends none of them.
  int max_solver_messages{3};
  /// Broad phase: "simple" (all pairs: at ~36 geoms cheaper than a grid that is
  /// rebuilt, with a malloc per cell, every step), "hash" or "sap" (sweep and prune).
  std::string broad_phase{"simple"};
  /// How the 7 arm links move. "dynamic": joint motors drive them every step;
  /// "hybrid": on steps where no robot part touches anything they are
  /// kinematic bodies that land exactly on FK of the servo law's next joint
  /// position (the hinges leave the LCP), else dynamic; "kinematic": always
  /// (never stalls, so guarded moves cannot end: diagnostics only). Fingers,
  /// block and drawer are always dynamic.
  std::string arm{"hybrid"};
  /// physics.arm "hybrid", on steps where a robot part touches something: how
  /// many arm links, counted from the hand, are dynamic (their motors and force
  /// limits act); the links nearer the base stay kinematic on the servo law.
  /// Guarded moves ask for the whole arm (World::setWholeArmCompliance).
  /// 3: the wrist; 7: the whole arm. In [1, 7].
  int contact_dynamic_links{3};
  /// Block and drawer fall asleep at rest (ODE auto-disable, default
  /// thresholds); a contact or an applied force wakes them.
  bool auto_disable{true};
  /// Steps on which no robot part touches anything and block and drawer
  /// sleep ("free" steps; physics.arm hybrid or kinematic). "skip": the arm
  /// and the fingers follow their servo laws kinematically and ODE is not
  /// stepped; while a bound on the bodies' motion keeps every robot geom's
  /// bounding box clear of the scene's, collision detection is skipped too and
  /// the bodies are placed only when something reads them. "step": the same
  /// motion with collision detection and placement every step (the reference
  /// "skip" equals bit for bit). "dynamic": the fingers stay dynamic and ODE
  /// steps every step, the physics before 2026-12-21.
  std::string free_motion{"skip"};
  /// A block both fingers hold in the air, touching nothing else, with the
  /// rest of the scene asleep (physics.arm hybrid). "rigid": once it has been
  /// still in the hand for carry_settle_steps steps it rides the hand
  /// kinematically, ODE not stepped, until a contact pass finds anything
  /// else touching the block or the robot, the gripper opens or a guarded
  /// move starts. "dynamic": ODE steps the fingers' friction grip throughout.
  std::string carry{"rigid"};
  int carry_settle_steps{20};       ///< Steps the block must be still in the hand, in [1, 10000].
  double carry_still_speed{0.002};  ///< Still: block speed relative to the hand below this, at its centre and (from its spin) at its faces [m/s].
};

/// Joint servos: velocity motors toward targets, force-limited by the URDF.
struct ControlConfig {
  double arm_gain{20.0};            ///< v = v_ref + gain (q_ref - q) [1/s].
  double finger_gain{20.0};         ///< Master finger P gain [1/s].
  double finger_max_speed{0.1};     ///< [m/s].
  double finger_force{20.0};        ///< Master force limit [N].
  double mimic_gain{50.0};          ///< Slave tracks the master [1/s].
  double mimic_max_speed{0.5};      ///< [m/s].
  double mimic_force{40.0};         ///< [N]; must exceed finger_force plus inertial loads.
  double finger_inset{0.0005};      ///< Targets stay this far inside the slider stops.
  /// Arm posture at reset (s0 s1 e0 e1 w0 w1 w2) [rad].
  std::array<double, 7> home{0.177, -1.441, 0.024, 1.849, -0.003, 1.162, 0.203};
};

/// Per-episode sampling ranges (uniform, from the episode seed) of the
/// default objects (defaultObjects(); a task file's objects carry their own).
struct RandomizationConfig {
  std::array<double, 2> cabinet_front_x{0.74, 0.80};  ///< Case front face x.
  std::array<double, 2> cabinet_y{-0.56, -0.48};      ///< Case centre y.
  std::array<double, 2> block_x{0.47, 0.65};          ///< Block centre.
  std::array<double, 2> block_y{-0.22, -0.02};
  std::array<double, 2> block_yaw{-0.7853981634, 0.7853981634};  ///< [rad]
};

/// Where the arm reaches a drawer (its handle line closed to open, the put
/// over it): the cabinet placements a task may use. Measured for this arm and
/// cabinet (shared/facts/workspace.md 6.2: every pull line passes for case fronts
/// 0.50..0.96 and centres -0.72..-0.26); a task's drawer range must lie inside.
struct ReachConfig {
  std::array<double, 2> cabinet_front_x{0.50, 0.96};  ///< Case front face x [m].
  std::array<double, 2> cabinet_y{-0.72, -0.26};      ///< Case centre y [m].
};

/// Thresholds of the stage predicates.
struct StageConfig {
  double drawer_open{0.15};      ///< Opening that counts as open [m].
  double drawer_closed{0.01};    ///< Opening that counts as closed [m].
  double lift_height{0.05};      ///< Block bottom above the table top when grasped.
  double inside_margin{0.002};   ///< Block must be this far inside the drawer's inner walls.
  double off_table_drop{0.05};   ///< Block below the table top by this much: off the table.
  /// The block counts as in the drawer (stages 3 and 4) only at rest: its
  /// speed below this [m/s]; in [0, 10].
  double rest_speed{0.05};
  /// on(b, b2) and at(b, region): the block's bottom within this of the face
  /// below [m]; also how far above a block's bottom a surface may be and still
  /// count as what it rests on (contacts sink a little); in [0, 0.05].
  double support_tolerance{0.01};
  /// holding(b) measures stages.lift_height from "table" (the table top: the
  /// paper's predicate, where a block resting in a drawer between touching
  /// fingers counts as lifted) or from "support" (what the block would rest
  /// on: the table, a drawer's floor or another block; world::supportHeight).
  std::string lift_from{"table"};
};

struct SceneConfig {
  std::string source;  ///< The file this came from ("" for defaults).
  std::string robot;   ///< URDF path (relative paths are relative to the scene file).
  TableConfig table;
  CabinetConfig cabinet;
  DrawerConfig drawer;
  HandleConfig handle;
  BlockConfig block;
  ContactConfig contact;
  PhysicsConfig physics;
  ControlConfig control;
  RandomizationConfig randomization;
  ReachConfig reach;
  StageConfig stages;
  /// The drawers, blocks and regions the world builds: a task file's
  /// `objects:`, else defaultObjects() (set by read(); these initializers equal
  /// defaultObjects of the default scene).
  SceneObjects objects{{DrawerObject{"drawer"}}, {BlockObject{"block"}}, {}};

  /// Reads and validates a scene file, with `overrides` (a task file's
  /// scene_overrides, if given) over its keys. @throws ConfigError with file:line.
  static SceneConfig load(const std::string& path, const ConfigMap* overrides = nullptr);
  /// Reads the keys of `map` (the top level of a scene file) over the defaults.
  static SceneConfig read(ConfigMap& map);
};

/// The default scene file: $SKILLSEQ_DATA (or the source tree's data/) + scenes/drawer.yaml.
std::string defaultScenePath();
/// The data directory: $SKILLSEQ_DATA if set, else the source tree's data/.
std::string dataDir();

}  // namespace skillseq::world
