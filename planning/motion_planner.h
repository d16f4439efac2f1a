// Joint-space motion planning with OMPL: one seeded, check-budgeted query at a time.
// No OMPL type appears here (planning/ompl_access.h has the OMPL side), so
// skills/ and bench/ compile without OMPL's headers.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "planning/planner_config.h"
#include "world/world_state.h"

namespace skillseq::planning {

using world::Vector7d;

class PlannerRegistry;  // planning/planner_registry.h

/// Outcome of one query. Timings are measured, never decisive.
struct PlanResult {
  enum class Status { kSolved, kApproximate, kNoPlan, kInvalidStart, kInvalidGoal };

  Status status{Status::kNoPlan};
  /// Waypoints [rad], start first; every straight segment between them passes
  /// the discrete motion check at MotionPlanner::motionCheckStep() (re-checked
  /// after simplification). For kApproximate the last one is the state closest
  /// to the goal; empty for kNoPlan and the invalid cases.
  std::vector<Vector7d> path;
  std::uint64_t checks{0};           ///< State-validity checks of the whole query.
  std::uint64_t simplify_checks{0};  ///< Of those, spent simplifying and re-checking the path.
  double plan_ms{0.0};               ///< Wall time up to the raw solution [ms].
  double simplify_ms{0.0};           ///< Wall time of simplification [ms].
  double length{0.0};                ///< Joint-space length of `path` [rad] (sum of 2-norms).
  bool direct{false};                ///< The straight line was valid; no planner ran.

  bool solved() const { return status == Status::kSolved; }
};

/// "solved", "approximate", "no_plan", "invalid_start", "invalid_goal".
std::string_view toString(PlanResult::Status status);
/// Inverse of toString. @throws skillseq::ConfigError listing the names.
PlanResult::Status planStatusFromString(std::string_view name);

/// Plans collision-free joint-space paths for a 7-joint arm.
///
/// Determinism: plan(start, goal, seed) returns the bitwise-identical path for
/// the same inputs whatever ran before it in the process (and in another
/// process), because every random stream of the query is seeded from `seed`:
/// state samplers (a counter of allocations on a fresh space per query, so
/// valid-state samplers built on them are seeded too), the planner's own RNGs
/// (see PlannerRegistry), the informed samplers of BIT*/AIT*/Informed RRT*, the
/// PathSimplifier, and the KPIECE/SBL/PDST projection (fixed, not OMPL's random
/// linear one). The budget is a number of validity checks; wall time only
/// stops a query when PlannerConfig::time_limit asks for it.
///
/// plan() is const and builds all OMPL objects per query, so concurrent calls
/// are safe if the validity function is.
class MotionPlanner {
 public:
  using ValidityFn = std::function<bool(const Vector7d&)>;

  /// Joints used by the default projection (s0, s1, e1: the ones that move the
  /// hand the most), with cells of 1/20 of each joint's range.
  static constexpr std::array<unsigned, 3> kProjectionJoints{0, 1, 3};

  /// `lower`/`upper` are the joint limits [rad] (lower < upper); `is_valid` says
  /// whether a configuration is collision-free (it is called only within the
  /// limits). Validates `config` and its planner name.
  /// Also makes sure OMPL does not log to stdout (see silenceOmplLogs()).
  /// Planner names resolve in defaultPlannerRegistry(), or in `registry`.
  /// @throws skillseq::ConfigError.
  MotionPlanner(const Vector7d& lower, const Vector7d& upper, ValidityFn is_valid, PlannerConfig config = {});
  MotionPlanner(const Vector7d& lower, const Vector7d& upper, ValidityFn is_valid, PlannerConfig config,
                PlannerRegistry registry);

  /// Plans from `start` to `goal`. Checks start and goal first; if
  /// config.try_direct and the straight line is valid, returns it without
  /// running a planner (`direct` = true). Otherwise runs config.planner until
  /// an exact solution, max_checks (or max_iterations / time_limit), then
  /// simplifies with simplifyMax when config.simplify, keeping the simplified
  /// path only if it passes the motion check whole (else the raw path with
  /// vertex-to-vertex shortcuts only).
  /// @throws skillseq::Error if OMPL throws (with planner and seed attached).
  PlanResult plan(const Vector7d& start, const Vector7d& goal, std::uint64_t seed) const;

  bool isValid(const Vector7d& q) const;  ///< Within the limits and valid.
  /// The straight line a->b checked as OMPL does, at motionCheckStep() (a included).
  bool isMotionValid(const Vector7d& a, const Vector7d& b) const;
  /// Distance between the checked states of a motion [rad]: check_resolution
  /// times the diagonal of the joint-limit box.
  double motionCheckStep() const { return check_step_; }

  const PlannerConfig& config() const { return config_; }
  const PlannerRegistry& registry() const { return *registry_; }
  /// The validity function as given (no limit check; see isValid()).
  const ValidityFn& validity() const { return is_valid_; }
  const Vector7d& lower() const { return lower_; }
  const Vector7d& upper() const { return upper_; }

 private:
  Vector7d lower_;
  Vector7d upper_;
  ValidityFn is_valid_;
  PlannerConfig config_;
  std::shared_ptr<const PlannerRegistry> registry_;  // immutable: shared by copies
  double check_step_{0.0};
};

/// Joint-space length of a path [rad] (sum of segment 2-norms).
double pathLength(const std::vector<Vector7d>& path);

/// Routes OMPL's log away from stdout, process-wide: Info and Debug are
/// dropped, warnings and errors go to stderr prefixed "ompl: ". Idempotent.
/// (OMPL's default handler prints Info to stdout, which would corrupt --json.)
void silenceOmplLogs();

namespace detail {
/// silenceOmplLogs() if OMPL still has its default (stdout) handler; called by
/// MotionPlanner and PlannerRegistry so library use never prints to stdout.
void ensureOmplQuiet();
}  // namespace detail

}  // namespace skillseq::planning
