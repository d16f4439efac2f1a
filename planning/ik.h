// Inverse kinematics of the TCP: damped least squares (Levenberg–Marquardt
// form) with joint clamping, a null-space pull toward a preferred posture, and
// seeded random restarts. Bounded by iterations, never by wall time.
#pragma once

#include <functional>
#include <string_view>

#include <Eigen/Geometry>

#include "planning/kinematics.h"
#include "world/rng.h"

namespace skillseq {
class ConfigMap;
}

namespace skillseq::planning {

/// IK settings. Field names are the config-file keys.
struct IkConfig {
  int max_iterations{100};           ///< DLS steps per attempt; in [1, 100000].
  int restarts{24};                  ///< Random restarts after the seeded attempt; in [0, 100000].
  double position_tolerance{1e-4};   ///< Converged when |p* − p| < this [m]; > 0.
  double orientation_tolerance{1e-3};  ///< ... and the rotation error angle < this [rad]; > 0.
  double damping{1e-4};              ///< λ = ½|e|² + damping in (JᵀJ + λI) dq = Jᵀe; >= 0.
  double max_step{0.4};              ///< Per-iteration step clip, ∞-norm [rad]; > 0.
  /// Fraction of (preferred − q) added per step, projected into the null space
  /// of the Jacobian and faded out linearly once the task error |e| < 0.01, so it
  /// picks the posture among the redundant solutions without stalling
  /// convergence; in [0, 1]. 0 disables the posture pull.
  double nullspace_gain{0.1};
  /// Posture the null-space term pulls toward (s0 s1 e0 e1 w0 w1 w2) [rad]; the
  /// default is the drawer scene's home posture (tool down above the table).
  /// skills::TaskConfig::read sets it from the scene's control.home unless the
  /// task file gives ik.preferred.
  Vector7d preferred{(Vector7d() << 0.177, -1.441, 0.024, 1.849, -0.003, 1.162, 0.203).finished()};

  /// @throws ConfigError naming the first bad field and its value.
  void validate() const;
  /// Reads the keys of `map` over `defaults`, then validates. @throws ConfigError.
  static IkConfig read(ConfigMap& map, const IkConfig& defaults);
  static IkConfig read(ConfigMap& map);  ///< Over the built-in defaults.
};

/// kSolved: converged, accepted, no joint pinned at a limit. kLimits: the only
/// converged (and accepted) solutions have a joint pinned at a limit, or no
/// attempt converged and the best one ended pinned at a limit (the limits
/// stopped it). kUnreachable: everything else, including targets beyond the
/// arm's reach bound and poses whose every converged solution `accept` rejected.
enum class IkStatus { kSolved, kUnreachable, kLimits };

/// "solved", "unreachable", "limits".
std::string_view toString(IkStatus status);

struct IkResult {
  IkStatus status{IkStatus::kUnreachable};
  /// The solution (kSolved; kLimits with a converged pinned solution), else the
  /// best configuration found (lowest |e|² over all iterates). Always within limits.
  Vector7d q{Vector7d::Zero()};
  double position_error{0.0};     ///< |p* − p(q)| of the returned q [m].
  double orientation_error{0.0};  ///< Rotation angle between R* and R(q) [rad].
  int iterations{0};              ///< DLS steps summed over all attempts.
  int attempts{0};                ///< Attempts run (1 seeded + restarts used).
  int rejected{0};                ///< Converged solutions that `accept` rejected.

  bool solved() const { return status == IkStatus::kSolved; }
};

/// Solves for q with tcpPose(q) = X_WT_goal. The first attempt starts at `seed`
/// (clamped to the limits); each restart starts at a configuration drawn
/// uniformly within the limits from `rng` (7 draws per restart, in joint order).
/// A converged solution is returned only if `accept(q)` is true (an empty
/// function accepts everything); otherwise the restarts continue. Unreachable
/// goals are an outcome, never an exception. Same inputs and rng state give a
/// bitwise-identical result; rng advances by 7 draws per restart used.
/// Precondition: `config` is valid (IkConfig::validate).
/// @throws skillseq::Error if the goal pose or the seed is not finite.
IkResult solveIk(const Kinematics& kinematics, const Eigen::Isometry3d& X_WT_goal,
                 const Vector7d& seed, const IkConfig& config, Rng& rng,
                 const std::function<bool(const Vector7d&)>& accept = {});

}  // namespace skillseq::planning
