// OMPL's own benchmark (ompl::tools::Benchmark) over a list of joint-space
// queries, written as OMPL's log for ompl_benchmark_statistics / Planner Arena.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "planning/motion_planner.h"
#include "planning/planner_config.h"

namespace skillseq::planning {

struct BenchmarkQuery {
  Vector7d start;  ///< [rad]
  Vector7d goal;   ///< [rad]
};

struct OmplBenchmarkRequest {
  std::string experiment = "skillseq_plan_bench";  ///< The log's experiment name.
  /// One entry per planner, built by the planner's registry: its config and the
  /// seed of its own random streams.
  std::vector<std::pair<PlannerConfig, std::uint64_t>> planners;
  double time_limit = 1.0;  ///< OMPL's wall-clock limit per run [s] (> 0).
  std::uint64_t setup_seed = 0;  ///< Seeds the setup's samplers and simplifier (makeSetup).
  /// Recorded as INTEGER experiment parameters (name, value).
  std::vector<std::pair<std::string, std::string>> parameters;
};

/// One experiment; each planner runs once per query: before run j of a
/// planner, `on_query(j)` is called (e.g. to point the validity function at
/// query j's scene) and query j's start and goal are swapped into the setup of
/// makeSetup(planner, ...). OMPL stops runs on its wall-clock limit and builds
/// each planner once per experiment, so the log is timing-dependent.
/// @throws skillseq::Error if there is no query or planner, time_limit is not
///   positive, or `file` cannot be written.
void writeOmplBenchmarkLog(const MotionPlanner& planner, const std::vector<BenchmarkQuery>& queries,
                           const OmplBenchmarkRequest& request, const std::function<void(std::size_t)>& on_query,
                           const std::string& file);

}  // namespace skillseq::planning
