#include "planning/ik.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "world/config_reader.h"
#include "world/error.h"

namespace skillseq::planning {
namespace {

// A joint this close to a limit after clamping counts as pinned [rad].
constexpr double kPinnedEps = 1e-9;
// An attempt whose clamped step is this small is stuck (e.g. pushing into a limit) [rad].
constexpr double kStuckStep = 1e-12;
// Floor of the null-space projector's damping, so that it stays defined at singularities.
constexpr double kMinNullspaceDamping = 1e-6;
// Task error |e| below which the posture pull fades linearly to zero [m, rad].
constexpr double kNullspaceFade = 0.01;

bool pinned(const Kinematics& kin, const Vector7d& q) {
  return ((q - kin.lower()).array() <= kPinnedEps).any() ||
         ((kin.upper() - q).array() <= kPinnedEps).any();
}

struct Attempt {
  Vector7d q;
  double position_error{0.0};
  double orientation_error{0.0};
  double cost{std::numeric_limits<double>::infinity()};  // |e|² of q.
  bool converged{false};
};

// One DLS descent from q0. `best` collects the lowest-cost iterate across attempts.
Attempt descend(const Kinematics& kin, const Eigen::Isometry3d& X_goal, const Vector7d& q0,
                const IkConfig& c, int& iterations, Attempt& best) {
  Attempt a;
  Vector7d q = q0;
  Eigen::Isometry3d X;
  Matrix67d J;
  for (int it = 0;; ++it) {
    kin.tcpPoseAndJacobian(q, X, J);
    const Vector6d e = poseError(X, X_goal);
    const double ep = e.head<3>().norm();
    const double eo = e.tail<3>().norm();
    const double cost = e.squaredNorm();
    if (cost < best.cost) best = Attempt{q, ep, eo, cost, false};
    a = Attempt{q, ep, eo, cost, ep < c.position_tolerance && eo < c.orientation_tolerance};
    if (a.converged || it == c.max_iterations) break;

    // LM step (JᵀJ + λI)⁻¹ Jᵀ e = Jᵀ (JJᵀ + λI)⁻¹ e, plus the posture pull
    // v = gain (preferred − q) projected by I − Jᵀ (JJᵀ + λ₀I)⁻¹ J. The projector
    // uses only the constant damping λ₀: with the error-scaled λ it would leak v
    // into the task far from the goal and stall convergence.
    const double lambda = 0.5 * cost + c.damping;
    const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
    Eigen::Matrix<double, 6, 6> A = JJt;
    A.diagonal().array() += lambda;
    Vector7d dq = J.transpose() * A.llt().solve(e);
    if (c.nullspace_gain > 0.0) {
      // Faded out near the goal: a finite null-space step moves the TCP at second
      // order, which would keep a posture far from `preferred` from converging.
      const double fade = std::min(1.0, std::sqrt(cost) / kNullspaceFade);
      const Vector7d v = (c.nullspace_gain * fade) * (c.preferred - q);
      Eigen::Matrix<double, 6, 6> A0 = JJt;
      A0.diagonal().array() += std::max(c.damping, kMinNullspaceDamping);
      dq += v - J.transpose() * A0.llt().solve(J * v);
    }
    const double inf = dq.lpNorm<Eigen::Infinity>();
    if (inf > c.max_step) dq *= c.max_step / inf;
    const Vector7d q_next = kin.clamp(q + dq);
    ++iterations;
    if ((q_next - q).lpNorm<Eigen::Infinity>() < kStuckStep) break;
    q = q_next;
  }
  return a;
}

}  // namespace

std::string_view toString(IkStatus status) {
  switch (status) {
    case IkStatus::kSolved: return "solved";
    case IkStatus::kUnreachable: return "unreachable";
    case IkStatus::kLimits: return "limits";
  }
  return "unknown";
}

void IkConfig::validate() const {
  requireThat(max_iterations >= 1 && max_iterations <= 100000, "ik.max_iterations", max_iterations,
              "must be in [1, 100000]");
  requireThat(restarts >= 0 && restarts <= 100000, "ik.restarts", restarts, "must be in [0, 100000]");
  requireThat(position_tolerance > 0.0, "ik.position_tolerance", position_tolerance, "must be > 0");
  requireThat(orientation_tolerance > 0.0, "ik.orientation_tolerance", orientation_tolerance,
              "must be > 0");
  requireThat(damping >= 0.0 && std::isfinite(damping), "ik.damping", damping, "must be >= 0");
  requireThat(max_step > 0.0 && std::isfinite(max_step), "ik.max_step", max_step, "must be > 0");
  requireThat(nullspace_gain >= 0.0 && nullspace_gain <= 1.0, "ik.nullspace_gain", nullspace_gain,
              "must be in [0, 1]");
  requireThat(preferred.allFinite(), "ik.preferred", preferred.transpose(), "must be finite");
}

IkConfig IkConfig::read(ConfigMap& map) { return read(map, IkConfig{}); }

IkConfig IkConfig::read(ConfigMap& map, const IkConfig& defaults) {
  IkConfig c = defaults;
  map.read("max_iterations", c.max_iterations, 1, 100000);
  map.read("restarts", c.restarts, 0, 100000);
  map.read("position_tolerance", c.position_tolerance, 1e-12, 1.0);
  map.read("orientation_tolerance", c.orientation_tolerance, 1e-12, 1.0);
  map.read("damping", c.damping, 0.0, 1e3);
  map.read("max_step", c.max_step, 1e-9, 10.0);
  map.read("nullspace_gain", c.nullspace_gain, 0.0, 1.0);
  std::array<double, 7> preferred{};
  for (int i = 0; i < 7; ++i) preferred[static_cast<std::size_t>(i)] = c.preferred[i];
  map.read("preferred", preferred);
  for (int i = 0; i < 7; ++i) c.preferred[i] = preferred[static_cast<std::size_t>(i)];
  c.validate();
  return c;
}

IkResult solveIk(const Kinematics& kin, const Eigen::Isometry3d& X_WT_goal, const Vector7d& seed,
                 const IkConfig& config, Rng& rng,
                 const std::function<bool(const Vector7d&)>& accept) {
  if (!X_WT_goal.matrix().allFinite() || !seed.allFinite())
    throw Error("solveIk: the goal pose and the seed must be finite");
  IkResult result;
  Attempt best;
  best.q = kin.clamp(seed);
  std::optional<Attempt> limits_solution;
  // A target beyond the reach bound cannot converge: one attempt fills the residuals.
  const bool beyond_reach =
      (X_WT_goal.translation() - kin.shoulderOrigin()).norm() >
      kin.reachBound() + config.position_tolerance;
  const int attempts = beyond_reach ? 1 : 1 + config.restarts;

  for (int k = 0; k < attempts; ++k) {
    Vector7d q0;
    if (k == 0) {
      q0 = kin.clamp(seed);
    } else {
      for (int i = 0; i < 7; ++i) q0[i] = rng.uniform(kin.lower()[i], kin.upper()[i]);
    }
    ++result.attempts;
    const Attempt a = descend(kin, X_WT_goal, q0, config, result.iterations, best);
    if (!a.converged) continue;
    const bool at_limit = pinned(kin, a.q);
    if (at_limit && limits_solution) continue;  // Already have a fallback; don't call accept.
    if (accept && !accept(a.q)) {
      ++result.rejected;
      continue;
    }
    if (at_limit) {
      limits_solution = a;
      continue;
    }
    result.status = IkStatus::kSolved;
    result.q = a.q;
    result.position_error = a.position_error;
    result.orientation_error = a.orientation_error;
    return result;
  }

  const Attempt& chosen = limits_solution ? *limits_solution : best;
  result.q = chosen.q;
  result.position_error = chosen.position_error;
  result.orientation_error = chosen.orientation_error;
  result.status = (limits_solution || (!beyond_reach && pinned(kin, best.q))) ? IkStatus::kLimits
                                                                              : IkStatus::kUnreachable;
  return result;
}

}  // namespace skillseq::planning
