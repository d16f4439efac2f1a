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
  int object{-1};    ///< Index of the drawer (cabinet, drawer, handle) or block, else -1.
  /// URDF link name, "table", "floor", the drawer's or block's name, or the
  /// drawer's "cabinet" / "handle" (with several drawers: the drawer's name +
  /// "_cabinet" / "_handle").
  std::string name;
};

/// Part indices of one drawer (see World::parts()).
struct DrawerParts {
  int cabinet{-1}, drawer{-1}, handle{-1};
};

/// Part indices the predicates and skills need (see World::parts()).
struct PartIds {
  int finger_left{-1}, finger_right{-1}, table{-1}, floor{-1};
  std::vector<DrawerParts> drawers;  ///< In SceneObjects::drawers order.
  std::vector<int> blocks;           ///< In SceneObjects::blocks order.
};

/// One block's state.
struct BlockState {
  Eigen::Isometry3d X_WB{Eigen::Isometry3d::Identity()};  ///< Block centre.
  Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};      ///< Of the centre [m/s].
};

/// One drawer's state.
struct DrawerState {
  Eigen::Isometry3d X_WCabinet{Eigen::Isometry3d::Identity()};  ///< Case centre at the table top.
  Eigen::Isometry3d X_WDrawer{Eigen::Isometry3d::Identity()};   ///< Drawer box centre.
  Eigen::Vector3d handle{Eigen::Vector3d::Zero()};              ///< Handle bar centre.
  double opening{0.0};  ///< Slider position [m], 0 = closed.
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
  Eigen::Isometry3d X_WT{Eigen::Isometry3d::Identity()};  ///< Tool (TCP) frame.
  std::vector<BlockState> blocks;    ///< In SceneObjects::blocks order.
  std::vector<DrawerState> drawers;  ///< In SceneObjects::drawers order.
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
  /// Steps on which a held block rode the hand (physics.carry rigid), ODE not stepped.
  std::uint64_t carry_steps{0};
  /// The block riding the hand now (SceneObjects::blocks index), or -1.
  int carried_block{-1};
};

/// Gripper opening: distance the fingers' pads are apart beyond the closed gap [m].
inline double gripperOpening(const WorldState& s) { return s.finger_left + s.finger_right; }

}  // namespace skillseq::world
