// The planner benchmark behind `skillseq plan-bench`: a fixed, seeded set of
// joint-space queries on the real drawer scene, every planner run on the same
// set under the task's check budget, and the statistics of each run. Kept out
// of cmd_plan_bench.cpp so tests/planning_bench_test.cpp can build it too.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "planning/collision_model.h"
#include "planning/kinematics.h"
#include "planning/motion_planner.h"
#include "planning/planner_registry.h"
#include "skills/task_config.h"

namespace skillseq::world {
class World;
}

namespace skillseq::bench {

using world::Vector7d;

/// What a query's start or goal posture is for (the skills' key poses).
/// kBlockPregrasp: top-down, grasp.pregrasp_height above the table over the
/// block, yaw aligned with it; kHandlePrepose: forwardToolPose(kHandleRoll),
/// pull.approach in front of the handle bar; kDrawerPut: top-down,
/// put.carry_height above the table over the open drawer's centre; kDrawerInto:
/// top-down over the open drawer's interior, with the open fingertips just above
/// (put.release_height) or below the rim.
enum class PoseKind { kHome, kBlockPregrasp, kHandlePrepose, kDrawerPut, kDrawerInto };

/// "home", "block_pregrasp", "handle_prepose", "drawer_put", "drawer_into".
std::string_view toString(PoseKind kind);

/// Wall-clock and thread-CPU samples of one measurement (the CPU time is what
/// a shared machine does not inflate). Measured, never decisive.
struct Timings {
  std::vector<double> wall;
  std::vector<double> cpu;
};

/// CPU time of the calling thread [ms] (CLOCK_THREAD_CPUTIME_ID).
double threadCpuMs();

/// One planning query: a scene and two collision-free postures in it.
struct PlanQuery {
  int index{0};
  std::uint64_t scene_seed{0};  ///< World::reset seed of the scene (bench seed + index).
  bool drawer_open{false};      ///< Drawer at its full travel, else closed.
  PoseKind start_kind{PoseKind::kHome};
  PoseKind goal_kind{PoseKind::kHome};
  Vector7d start{Vector7d::Zero()};
  Vector7d goal{Vector7d::Zero()};
  std::uint64_t plan_seed{0};   ///< Seed every planner gets for this query.
  int redraws{0};               ///< Pose draws rejected (no collision-free IK) before this one.
};

/// The fixed query set of a bench seed, with one synced collision model per
/// query (the drawer scene of that query: table, cabinet, drawer, handle and
/// block as obstacles; empty hand, fingers open).
///
/// Query i: the scene of seed (seed + i), the drawer closed for even i and open
/// (layout drawer_opening = drawer.travel) for odd i. Goal kinds cycle with
/// period 8: handle, block, handle, put, block, put, handle, into (put and into
/// only with the drawer open). The start is home if i = 0, if the previous
/// query's goal kind needs an open drawer this query lacks, or if it equals this
/// goal kind; else it is that previous goal kind, solved in this query's scene.
/// Postures are collision-checked IK solutions (planning::solveIk seeded from
/// home, accept = CollisionModel::isValid, restarts from the query's stream).
/// A pose without one is redrawn from the same stream (a small jitter of
/// position and the equivalent grasp variant), so the set depends on the seed
/// only; after 32 redraws the start falls back to home, after 64 the goal to
/// the block pre-grasp.
class QuerySet {
 public:
  /// @throws skillseq::Error if a query finds no posture after 128 redraws.
  QuerySet(const skills::TaskConfig& config, int queries, std::uint64_t seed);
  ~QuerySet();
  QuerySet(QuerySet&&) noexcept;
  QuerySet& operator=(QuerySet&&) noexcept;

  const std::vector<PlanQuery>& queries() const { return queries_; }
  std::size_t size() const { return queries_.size(); }
  std::uint64_t seed() const { return seed_; }
  /// The collision model of query i, synced to its scene (not thread-safe).
  const planning::CollisionModel& collision(std::size_t i) const { return *collision_[i]; }
  const planning::Kinematics& kinematics() const { return *kinematics_; }
  const skills::TaskConfig& config() const { return config_; }
  /// Per-finger opening every check uses (fully open) [m].
  double fingerQ() const { return finger_q_; }
  /// FNV-1a over every query's seeds, kinds and postures.
  std::uint64_t hash() const;

  /// Time of each solveIk call that built the set (collision-checked, as the
  /// skills call it), and of the same poses solved without the collision
  /// acceptor [µs per solve].
  const Timings& ikMicros() const { return ik_us_; }
  const Timings& ikMicrosNoCollision() const { return ik_free_us_; }

 private:
  skills::TaskConfig config_;
  std::uint64_t seed_{0};
  std::shared_ptr<const planning::Kinematics> kinematics_;
  std::vector<std::unique_ptr<planning::CollisionModel>> collision_;
  std::vector<PlanQuery> queries_;
  double finger_q_{0.0};
  Timings ik_us_, ik_free_us_;
};

/// Resets `world` to the scene of `query` (its seed's layout, the drawer at
/// drawer.travel if open, the arm at control.home), as QuerySet built it.
void resetToScene(world::World& world, const PlanQuery& query);

/// Planners `all` leaves out (they stay runnable by name), with the reason.
struct Exclusion {
  std::string name;
  std::string reason;
};
const std::vector<Exclusion>& excludedFromAll();

/// Every registry name except excludedFromAll(), in registry order.
std::vector<std::string> allBenchPlanners(const planning::PlannerRegistry& registry);

/// `base` (the task's planner section) with planner = name and only the
/// `params` planner `name` has; the names of dropped params go to `dropped`.
planning::PlannerConfig plannerConfigFor(const planning::PlannerConfig& base, const std::string& name,
                                         const planning::PlannerRegistry& registry,
                                         std::vector<std::string>* dropped = nullptr);

/// A MotionPlanner whose validity function checks query `*current`'s
/// collision model (set `*current` before each plan()).
planning::MotionPlanner makeBenchPlanner(const QuerySet& set, const planning::PlannerConfig& config,
                                         const std::size_t* current);

/// Plans every query of `set` with `config` (its check budget and seeds:
/// deterministic). One result per query, in order; `on_result` (if given)
/// sees each as it is done; `cpu_ms` (if given) receives each query's
/// thread-CPU time of plan() [ms].
std::vector<planning::PlanResult> runPlanner(
    const QuerySet& set, const planning::PlannerConfig& config,
    const std::function<void(const PlanQuery&, const planning::PlanResult&)>& on_result = {},
    std::vector<double>* cpu_ms = nullptr);

struct PlannerStats {
  std::string name;
  int queries{0};
  int solved{0};
  int direct{0};                     ///< Solved by the straight line (try_direct).
  double success_rate{0.0};          ///< solved / queries (exact solutions only).
  double median_ms{0.0};             ///< Of plan_ms + simplify_ms (wall) over all queries [ms].
  double p95_ms{0.0};                ///< Nearest-rank 95th percentile of the same [ms].
  int planned{0};                    ///< Queries a planner ran on (valid start and goal, not direct).
  double median_planned_ms{0.0};     ///< Of plan_ms + simplify_ms over those [ms].
  double median_simplify_ms{0.0};    ///< Of simplify_ms over those solved [ms].
  double median_cpu_ms{0.0};         ///< Thread-CPU time of plan(), over all queries [ms]; 0 if not given.
  double p95_cpu_ms{0.0};
  double median_path_length{0.0};    ///< Joint-space length over solved queries [rad]; 0 if none.
  double median_checks{0.0};         ///< Validity checks per query, over all queries.
  std::uint64_t path_hash{0};        ///< FNV-1a over every query's status and path.
};

/// `cpu_ms` (one per result, or empty) fills the CPU fields.
PlannerStats summarize(const std::string& name, const std::vector<planning::PlanResult>& results,
                       const std::vector<double>& cpu_ms = {});

/// FNV-1a of a path's waypoints (bit patterns) and length.
std::uint64_t pathHash(const std::vector<Vector7d>& path);

/// Time of CollisionModel::isValid on query states: each query's start, goal
/// and `per_query` points evenly spaced on the straight joint line between them
/// (free and colliding ones alike), in its own scene, timed as one batch per
/// query [µs per call, one sample per query].
Timings timeValidityChecks(const QuerySet& set, int per_query = 16);

double median(std::vector<double> v);
/// Nearest-rank percentile, p in (0, 100]; 0 for an empty vector.
double percentile(std::vector<double> v, double p);

/// Runs ompl::tools::Benchmark on the query set and writes OMPL's benchmark
/// log to `file` (for ompl_benchmark_statistics / Planner Arena). One
/// experiment; each planner runs once per query (run j = query j, swapped in by
/// a pre-run event; planning/ompl_benchmark.h). OMPL's runs stop
/// on its wall-clock limit `time_limit` [s] (no check budget), and each planner
/// is built once per experiment, so this log is timing-dependent; the table of
/// runPlanner() is the deterministic result. @throws skillseq::Error if the
/// file cannot be written.
void writeOmplBenchmarkLog(const QuerySet& set, const planning::PlannerConfig& base,
                           const std::vector<std::string>& planners, double time_limit, const std::string& file);

}  // namespace skillseq::bench
