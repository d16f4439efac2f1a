// plan_bench.csv for an experiment's planner variants.
#include "bench/experiment/planner_ablation.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/record/json_writer.h"
#include "bench/experiment/plan_bench.h"
#include "planning/planner_registry.h"
#include "skills/task_config.h"
#include "world/error.h"

namespace skillseq::bench {

void writePlanBench(const std::string& results_dir, const std::vector<std::pair<std::string, std::string>>& variant_tasks,
                    int queries, std::uint64_t seed) {
  planning::silenceOmplLogs();
  const planning::PlannerRegistry registry = planning::defaultPlannerRegistry();
  std::ostringstream csv;
  csv << "variant,planner,queries,solved,success_rate,median_ms,p95_ms,median_cpu_ms,median_planned_ms,"
         "median_path_length,median_checks,path_hash\n";
  for (const auto& [variant, task] : variant_tasks) {
    const skills::TaskConfig config = skills::TaskConfig::load(task);
    const std::string& name = config.planner.planner;
    const QuerySet set(config, queries, seed);
    std::vector<double> cpu_ms;
    const std::vector<planning::PlanResult> results =
        runPlanner(set, plannerConfigFor(config.planner, name, registry), {}, &cpu_ms);
    const PlannerStats s = summarize(name, results, cpu_ms);
    std::fprintf(stderr, "plan-bench for %s (%s): %d/%d solved\n", variant.c_str(), name.c_str(), s.solved, s.queries);
    char row[512];
    std::snprintf(row, sizeof row, "%s,%s,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.1f,%s\n", variant.c_str(),
                  name.c_str(), s.queries, s.solved, s.success_rate, s.median_ms, s.p95_ms, s.median_cpu_ms,
                  s.median_planned_ms, s.median_path_length, s.median_checks, hex64(s.path_hash).c_str());
    csv << row;
  }
  const std::string path = (std::filesystem::path(results_dir) / kPlanBenchFile).string();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << csv.str();
    if (!out.flush()) throw Error(tmp + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace skillseq::bench
