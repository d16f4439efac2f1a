// The plan-bench numbers behind the planner ablation: each planner variant of
// an experiment on the standard query set, with its own task config, written
// to RESULTS/plan_bench.csv so the summary puts them beside what the variant
// learned (`skillseq aggregate` reads the file; see bench/aggregate.h).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace skillseq::bench {

/// The file's name under a results directory.
inline constexpr const char* kPlanBenchFile = "plan_bench.csv";

/// For each (variant, task config path): the task's planner on
/// QuerySet(task, queries, seed), summarized as `skillseq plan-bench` does.
/// Writes RESULTS/plan_bench.csv (header, then a row per variant in order):
/// variant,planner,queries,solved,success_rate,median_ms,p95_ms,median_cpu_ms,
/// median_planned_ms,median_path_length,median_checks,path_hash. Times are
/// measured, the rest is a function of the configs and the seed.
void writePlanBench(const std::string& results_dir, const std::vector<std::pair<std::string, std::string>>& variant_tasks,
                    int queries = 100, std::uint64_t seed = 1);

}  // namespace skillseq::bench
