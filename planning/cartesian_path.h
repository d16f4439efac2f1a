// Straight-line tool motions (approach, lift, pull, push strokes): the tool pose
// is interpolated linearly in position and by slerp in orientation, and each
// point is solved by IK seeded from the previous solution.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "planning/ik.h"
#include "planning/kinematics.h"
#include "world/rng.h"

namespace skillseq {
class ConfigMap;
}

namespace skillseq::planning {

/// Settings of a Cartesian line. Field names are the config-file keys.
struct CartesianConfig {
  double step{0.005};            ///< Max TCP translation between points [m]; > 0.
  double rotation_step{0.05};    ///< Max TCP rotation between points [rad]; > 0.
  double max_joint_jump{0.3};    ///< Max |Δq|∞ between consecutive waypoints [rad]; > 0.

  /// @throws ConfigError naming the first bad field and its value.
  void validate() const;
  /// Reads the keys of `map` over `defaults`, then validates. @throws ConfigError.
  static CartesianConfig read(ConfigMap& map, const CartesianConfig& defaults);
  static CartesianConfig read(ConfigMap& map);  ///< Over the built-in defaults.
};

struct CartesianPath {
  /// kOk: every point solved. kIkFailed: a point's IK did not converge (or only
  /// with a joint pinned at a limit). kJointJump: consecutive solutions differ by
  /// more than max_joint_jump. kInvalid: `valid(q)` rejected a point.
  enum class Status { kOk, kIkFailed, kJointJump, kInvalid };
  Status status{Status::kOk};
  /// q_start, then one configuration per point reached (the valid prefix when
  /// the line fails part-way); the last one is at the goal when status is kOk.
  std::vector<Vector7d> waypoints;
  double fraction{0.0};  ///< Part of the line covered by `waypoints`, in [0, 1].
  std::string detail;    ///< Why and where it failed; empty when kOk.

  bool ok() const { return status == Status::kOk; }
};

/// "ok", "ik_failed", "joint_jump", "invalid".
std::string_view toString(CartesianPath::Status status);

/// Moves the tool on a straight line from tcpPose(q_start) to X_WT_goal. Points
/// are spaced so that no step exceeds config.step or config.rotation_step; each
/// point is solved by one IK attempt (ik.restarts is ignored; no random restart,
/// so the path stays on one continuous branch) seeded from the previous solution.
/// `valid` (empty = always valid) is checked on every new point, not on q_start.
/// `rng` is passed to solveIk, which draws nothing without restarts.
/// Precondition: both configs are valid.
CartesianPath planCartesianLine(const Kinematics& kinematics, const Vector7d& q_start,
                                const Eigen::Isometry3d& X_WT_goal, const CartesianConfig& config,
                                const IkConfig& ik_config, Rng& rng,
                                const std::function<bool(const Vector7d&)>& valid = {});

}  // namespace skillseq::planning
