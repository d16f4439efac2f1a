// A snapshot of the world: everything the stage predicates, the planner's
// scene sync and the learners' observations read.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace skillseq::world {

using Vector7d = Eigen::Matrix<double, 7, 1>;

/// What a geom belongs to. Robot parts carry their URDF link index.
enum class PartKind { kRobotLink, kTable, kFloor, kCabinet, kDrawer, kHandle, kBlock };

struct Part {
  PartKind kind{PartKind::kRobotLink};
  int link{-1};      ///< URDF link index for robot parts, else -1.
  std::string name;  ///< URDF link name, or "table", "floor", "cabinet", "drawer", "handle", "block".
};

/// Contact between two parts (a < b) during the steps since the log was cleared.
struct ContactRecord {
  int a{0}, b{0};             ///< Part indices, a < b.
  int steps{0};               ///< Steps in which the pair touched.
  double max_depth{0.0};      ///< Deepest penetration [m].
  std::uint64_t first_step{0};
  std::uint64_t last_step{0};
};

struct WorldState {
  double time{0.0};           ///< Simulated time since reset [s].
  std::uint64_t step{0};      ///< Physics steps since reset.
  Vector7d q{Vector7d::Zero()};   ///< Arm joints s0..w2 [rad].
  Vector7d qd{Vector7d::Zero()};  ///< [rad/s]
  double finger_left{0.0};    ///< Left finger joint (opening per finger) [m].
  double finger_right{0.0};   ///< Right finger joint, mirrored sign (>= 0 when open) [m].
  Eigen::Isometry3d X_WT{Eigen::Isometry3d::Identity()};        ///< Tool (TCP) frame.
  Eigen::Isometry3d X_WBlock{Eigen::Isometry3d::Identity()};    ///< Block centre.
  Eigen::Vector3d block_velocity{Eigen::Vector3d::Zero()};
  Eigen::Isometry3d X_WCabinet{Eigen::Isometry3d::Identity()};  ///< Case centre at the table top.
  Eigen::Isometry3d X_WDrawer{Eigen::Isometry3d::Identity()};   ///< Drawer box centre.
  Eigen::Vector3d handle{Eigen::Vector3d::Zero()};              ///< Handle bar centre.
  double drawer_opening{0.0};  ///< Slider position [m], 0 = closed.
  /// Parts touching in the last step (pairs, a < b, sorted).
  std::vector<std::pair<int, int>> touching;
  bool diverged{false};        ///< NaN, runaway speed or an ODE solver error happened.
  int solver_messages{0};      ///< ODE messages (e.g. LCP errors) since reset.
  std::uint64_t kinematic_steps{0};  ///< Steps with a kinematic arm (physics.arm) since reset.
  /// Arm links that were kinematic on the last step, counted from the base
  /// (7: the whole arm; 7 - physics.contact_dynamic_links on a contact step).
  int kinematic_links{0};
  /// Free steps since reset (physics.free_motion skip or step): the arm and the
  /// fingers on their servo laws, ODE not stepped.
  std::uint64_t free_steps{0};
  /// Of those, steps advanced without a contact pass (physics.free_motion skip).
  std::uint64_t unchecked_steps{0};
};

/// Gripper opening: distance the fingers' pads are apart beyond the closed gap [m].
inline double gripperOpening(const WorldState& s) { return s.finger_left + s.finger_right; }

}  // namespace skillseq::world
