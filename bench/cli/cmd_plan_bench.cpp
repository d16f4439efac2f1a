// `skillseq plan-bench`: every planner of the registry on one fixed, seeded set
// of queries from the real drawer scene (see bench/plan_bench.h).
#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/cli/commands.h"
#include "bench/record/json_writer.h"
#include "bench/experiment/plan_bench.h"
#include "planning/motion_planner.h"
#include "planning/planner_registry.h"
#include "skills/task_config.h"
#include "world/error.h"

namespace skillseq::bench {
namespace {

struct PlanBenchOptions {
  std::string task = skills::defaultTaskPath();
  std::string planners = "all";
  int queries = 100;
  std::uint64_t seed = 1;
  bool json = false;
  bool list = false;
  bool verbose = false;
  bool no_direct = false;
  std::uint64_t max_checks = 0;
  std::string ompl_log;
  double ompl_time_limit = 0.5;
};

/// "all" or a comma-separated list of registry names (checked, in the given order).
std::vector<std::string> parsePlanners(const std::string& spec, const planning::PlannerRegistry& registry) {
  if (spec == "all") return allBenchPlanners(registry);
  std::vector<std::string> out;
  std::stringstream items(spec);
  std::string name;
  while (std::getline(items, name, ',')) {
    if (name.empty()) continue;
    registry.entry(name);  // throws "unknown planner 'X'; known: ..."
    out.push_back(name);
  }
  if (out.empty()) throw ConfigError("plan-bench: --planners names no planner (got '" + spec + "')");
  return out;
}

void listPlanners(const planning::PlannerRegistry& registry) {
  for (const std::string& name : registry.names()) {
    std::string excluded;
    for (const Exclusion& e : excludedFromAll())
      if (e.name == name) excluded = e.reason;
    if (excluded.empty())
      std::printf("%s\n", name.c_str());
    else
      std::printf("%s  (not in 'all': %s)\n", name.c_str(), excluded.c_str());
  }
}

void runPlanBench(const PlanBenchOptions& o) {
  planning::silenceOmplLogs();
  const planning::PlannerRegistry registry = planning::defaultPlannerRegistry();
  if (o.list) {
    listPlanners(registry);
    return;
  }
  const skills::TaskConfig config = skills::TaskConfig::load(o.task);
  const std::vector<std::string> planners = parsePlanners(o.planners, registry);
  planning::PlannerConfig base = config.planner;
  if (o.no_direct) base.try_direct = false;
  if (o.max_checks > 0) base.max_checks = o.max_checks;

  const auto t0 = std::chrono::steady_clock::now();
  const QuerySet set(config, o.queries, o.seed);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Timings check_us = timeValidityChecks(set);

  std::vector<PlannerStats> stats;
  std::vector<std::string> notes;
  for (const std::string& name : planners) {
    std::vector<std::string> dropped;
    const planning::PlannerConfig c = plannerConfigFor(base, name, registry, &dropped);
    for (const std::string& p : dropped) notes.push_back(name + ": task param '" + p + "' does not apply, dropped");
    const auto t1 = std::chrono::steady_clock::now();
    const auto report = [&](const PlanQuery& q, const planning::PlanResult& r) {
      if (!o.verbose) return;
      std::fprintf(stderr, "  %s query %d (drawer %s) %s -> %s: %s%s, %llu checks, %.2f + %.2f ms, length %.3f\n",
                   name.c_str(), q.index, q.drawer_open ? "open" : "closed", std::string(toString(q.start_kind)).c_str(),
                   std::string(toString(q.goal_kind)).c_str(), std::string(planning::toString(r.status)).c_str(),
                   r.direct ? " (direct)" : "", static_cast<unsigned long long>(r.checks), r.plan_ms, r.simplify_ms,
                   r.length);
    };
    std::vector<double> cpu_ms;
    const std::vector<planning::PlanResult> results = runPlanner(set, c, report, &cpu_ms);
    stats.push_back(summarize(name, results, cpu_ms));
    if (!o.json)
      std::fprintf(stderr, "plan-bench: %-16s %d/%d solved in %.1f s\n", name.c_str(), stats.back().solved,
                   stats.back().queries,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
  }
  if (!o.ompl_log.empty()) writeOmplBenchmarkLog(set, base, planners, o.ompl_time_limit, o.ompl_log);

  int open = 0, redraws = 0;
  for (const PlanQuery& q : set.queries()) {
    open += q.drawer_open ? 1 : 0;
    redraws += q.redraws;
  }
  if (o.json) {
    Json list = Json::array();
    for (const PlannerStats& s : stats)
      list.push(Json::object()
                    .set("name", s.name)
                    .set("success_rate", s.success_rate)
                    .set("median_ms", s.median_ms)
                    .set("p95_ms", s.p95_ms)
                    .set("median_path_length", s.median_path_length)
                    .set("median_checks", s.median_checks)
                    .set("path_hash", hex64(s.path_hash))
                    .set("median_cpu_ms", s.median_cpu_ms)
                    .set("p95_cpu_ms", s.p95_cpu_ms)
                    .set("median_planned_ms", s.median_planned_ms)
                    .set("median_simplify_ms", s.median_simplify_ms));
    Json out = Json::object();
    out.set("planners", list)
        .set("queries", static_cast<int>(set.size()))
        .set("seed", o.seed)
        .set("query_hash", hex64(set.hash()))
        .set("task", o.task)
        .set("max_checks", base.max_checks)
        .set("try_direct", base.try_direct)
        .set("median_ik_cpu_us", median(set.ikMicros().cpu))
        .set("median_check_cpu_us", median(check_us.cpu));
    std::printf("%s\n", out.dump().c_str());
    for (const std::string& n : notes) std::fprintf(stderr, "plan-bench: %s\n", n.c_str());
    return;
  }

  const planning::PlannerConfig& pc = base;
  std::printf("plan-bench: %zu queries from seed %llu (%s), query hash %s\n", set.size(),
              static_cast<unsigned long long>(o.seed), o.task.c_str(), hex64(set.hash()).c_str());
  std::printf("  scenes: %zu drawer closed, %d open; %d pose redraws; built in %.2f s\n", set.size() - open, open,
              redraws, build_s);
  std::printf("  budget: max_checks %llu, check_resolution %g, padding %g m, simplify %s, try_direct %s\n",
              static_cast<unsigned long long>(pc.max_checks), pc.check_resolution, config.collision.padding,
              pc.simplify ? "yes" : "no", pc.try_direct ? "yes" : "no");
  std::printf("  IK per task pose (%zu solves): median %.1f us CPU (%.1f wall) with collision checks, %.1f us CPU "
              "without\n",
              set.ikMicros().cpu.size(), median(set.ikMicros().cpu), median(set.ikMicros().wall),
              median(set.ikMicrosNoCollision().cpu));
  std::printf("  validity check (CollisionModel::isValid on query states): median %.2f us CPU (%.2f wall)\n",
              median(check_us.cpu), median(check_us.wall));
  if (!stats.empty())
    std::printf("  straight line valid (no planner run): %d of %zu queries\n", stats.front().direct, set.size());
  std::printf("\n%-16s %7s %8s %8s %8s %8s %8s %8s %9s %7s\n", "planner", "success", "median", "p95", "CPU med",
              "CPU p95", "planned", "simplify", "path", "checks");
  std::printf("%-16s %7s %8s %8s %8s %8s %8s %8s %9s %7s\n", "", "", "[ms]", "[ms]", "[ms]", "[ms]", "med [ms]",
              "med [ms]", "med [rad]", "median");
  for (const PlannerStats& s : stats)
    std::printf("%-16s %7.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %9.3f %7.0f\n", s.name.c_str(), s.success_rate,
                s.median_ms, s.p95_ms, s.median_cpu_ms, s.p95_cpu_ms, s.median_planned_ms, s.median_simplify_ms,
                s.median_path_length, s.median_checks);
  std::printf("\nmedian, p95: plan + simplify per query over all queries (wall clock; CPU: this thread's time);\n"
              "planned: over the %d queries the planner ran on (no straight line, or --no-direct), simplify: over\n"
              "those solved; path: over solved queries. Times are measured, never decisive: the budget is max_checks.\n",
              stats.empty() ? 0 : stats.front().planned);
  for (const std::string& n : notes) std::printf("note: %s\n", n.c_str());
  if (o.planners == "all")
    for (const Exclusion& e : excludedFromAll()) std::printf("not in 'all': %s (%s)\n", e.name.c_str(), e.reason.c_str());
  if (!o.ompl_log.empty())
    std::printf("OMPL benchmark log: %s (wall-clock limit %g s per run; for ompl_benchmark_statistics)\n",
                o.ompl_log.c_str(), o.ompl_time_limit);
}

}  // namespace

void addPlanBenchCommands(CLI::App& app) {
  auto o = std::make_shared<PlanBenchOptions>();
  CLI::App* cmd = app.add_subcommand("plan-bench", "Benchmark the OMPL planners on seeded queries from the real scene");
  cmd->add_option("--planners", o->planners, "'all' or a comma-separated list of planner names (see --list)");
  cmd->add_option("--queries", o->queries, "Number of queries")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "Bench seed: query i uses scene seed (seed + i)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--task", o->task, "Task config (YAML): planner, ik and collision settings");
  cmd->add_flag("--json", o->json, "One JSON object on stdout");
  cmd->add_flag("--list", o->list, "Print the registry's planner names and exit");
  cmd->add_flag("-v,--verbose", o->verbose, "A line per query on stderr");
  cmd->add_option("--max-checks", o->max_checks, "Check budget per query (default: the task's planner.max_checks)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-direct", o->no_direct,
                "Run the planner on every query (try_direct = false), not only where the straight line collides");
  cmd->add_option("--ompl-log", o->ompl_log,
                  "Also write OMPL's benchmark log (ompl::tools::Benchmark, wall-clock bounded) to FILE");
  cmd->add_option("--ompl-time-limit", o->ompl_time_limit, "Per-run wall-clock limit of the OMPL log [s]")
      ->check(CLI::PositiveNumber);
  cmd->callback([o] { runPlanBench(*o); });
}

}  // namespace skillseq::bench
