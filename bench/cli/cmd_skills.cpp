// `skillseq oracle`, `skillseq tasks` and `skillseq tolerance`: the skills and the tasks on their own.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/cli/commands.h"
#include "bench/record/json_writer.h"
#include "planning/motion_planner.h"
#include "skills/oracle.h"
#include "skills/task_env.h"
#include "world/error.h"
#include "world/rng.h"

namespace skillseq::bench {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct OracleOptions {
  std::string task = skills::defaultTaskPath();
  int episodes = 100;
  std::uint64_t seed = 1;
  bool json = false;
  bool verbose = false;
};

// The expert's episodes on one task: per-stage success, returns, skill times.
struct ExpertSummary {
  std::vector<double> success;  ///< Per stage: the fraction of episodes that reached it.
  double mean_return{0.0};
  double best_return{0.0};
  int skill_count{0};
  double wall_s{0.0};
  std::vector<double> skill_ms, ik_ms, plan_ms, physics_ms;
  std::map<std::string, int> failures;  ///< "instance: reason" -> count (ordered: deterministic output).
};

ExpertSummary runExpert(const skills::TaskConfig& config, int episodes, std::uint64_t first_seed, bool verbose) {
  skills::TaskEnv env(config);
  const int stages = env.numStages();
  std::vector<int> reached(static_cast<std::size_t>(stages), 0);
  ExpertSummary sum;
  double total_return = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int e = 0; e < episodes; ++e) {
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(e);
    env.reset(seed);
    while (!env.done()) {
      const skills::Action a = skills::oracleAction(env);
      const skills::StepResult r = env.step(a.skill, a.x, a.y);
      total_return += r.reward;
      ++sum.skill_count;
      sum.skill_ms.push_back(r.outcome.totalMs());
      sum.ik_ms.push_back(r.outcome.ik_ms);
      sum.plan_ms.push_back(r.outcome.plan_ms);
      sum.physics_ms.push_back(r.outcome.physics_ms);
      if (r.invalid || r.collision) {
        const std::string key = config.task.skills[static_cast<std::size_t>(a.skill)].name + ": " +
                                (r.outcome.completed() ? (r.collision ? "collision " + r.outcome.collision_pair
                                                                      : std::string("no stage"))
                                                       : r.outcome.reason);
        ++sum.failures[key];
      }
      if (verbose)
        std::fprintf(stderr, "seed %llu step %d %s(%.3f, %.3f): reward %g stage %d %s %s\n",
                     static_cast<unsigned long long>(seed), env.steps(), config.task.skills[static_cast<std::size_t>(a.skill)].name.c_str(),
                     a.x, a.y, r.reward, r.stage, std::string(skills::toString(r.outcome.status)).c_str(),
                     (r.outcome.reason + (r.collision ? " collision " + r.outcome.collision_pair : "")).c_str());
    }
    for (int s = 0; s < env.stage(); ++s) ++reached[static_cast<std::size_t>(s)];
  }
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int s = 0; s < stages; ++s)
    sum.success.push_back(episodes > 0 ? static_cast<double>(reached[static_cast<std::size_t>(s)]) / episodes : 0.0);
  sum.mean_return = episodes > 0 ? total_return / episodes : 0.0;
  for (const skills::GoalStage& g : config.task.stages) sum.best_return += g.reward;
  return sum;
}

void runOracle(const OracleOptions& o) {
  planning::silenceOmplLogs();
  const skills::TaskConfig config = skills::TaskConfig::load(skills::resolveTaskPath(o.task));
  const ExpertSummary sum = runExpert(config, o.episodes, o.seed, o.verbose);
  const int stages = static_cast<int>(sum.success.size());
  const double skills_per_s = sum.wall_s > 0 ? sum.skill_count / sum.wall_s : 0.0;
  if (o.json) {
    Json fails = Json::object();
    for (const auto& [k, n] : sum.failures) fails.set(k, n);
    Json out = Json::object();
    out.set("episodes", o.episodes)
        .set("seed", o.seed)
        .set("stage_success", sum.success)
        .set("mean_return", sum.mean_return)
        .set("median_skill_ms", median(sum.skill_ms))
        .set("median_ik_ms", median(sum.ik_ms))
        .set("median_plan_ms", median(sum.plan_ms))
        .set("median_physics_ms", median(sum.physics_ms))
        .set("skills_per_s", skills_per_s)
        .set("skill_executions", sum.skill_count)
        .set("failures", fails);
    std::printf("%s\n", out.dump().c_str());
    return;
  }
  std::printf("oracle: %d episodes from seed %llu (%s)\n", o.episodes, static_cast<unsigned long long>(o.seed),
              o.task.c_str());
  std::printf("  stage success  ");
  for (int s = 0; s < stages; ++s) std::printf(" %d: %.3f ", s + 1, sum.success[static_cast<std::size_t>(s)]);
  std::printf("\n  mean return     %.2f (best %g)\n", sum.mean_return, sum.best_return);
  std::printf("  median skill    %.1f ms = IK %.2f + planning %.1f + physics %.1f (medians of each part)\n",
              median(sum.skill_ms), median(sum.ik_ms), median(sum.plan_ms), median(sum.physics_ms));
  std::printf("  skill executions %d, %.1f per second\n", sum.skill_count, skills_per_s);
  for (const auto& [k, n] : sum.failures) std::printf("  failure  %4d x  %s\n", n, k.c_str());
}

Json stringArray(const std::vector<std::string>& v) {
  Json a = Json::array();
  for (const std::string& x : v) a.push(x);
  return a;
}

struct TasksOptions {
  int episodes = 100;
  std::uint64_t seed = 1;
  bool json = false;
};

// Every shipped task: its stages, skill instances, the expert's skill sequence
// from the first scene's start (the symbolic plan) and its success on
// `episodes` scenes. The expert's success is the task family's must-hold
// (>= 0.99 on 100 scenes; tests/tasks_expert_check.py reads --json).
void runTasks(const TasksOptions& o) {
  planning::silenceOmplLogs();
  Json rows = Json::array();
  if (!o.json) {
    std::printf("%-22s %6s %6s %5s %5s  %-8s  %s\n", "task", "stages", "skills", "plan", "steps", "expert", "description");
  }
  for (const std::string& name : skills::shippedTaskNames()) {
    const skills::TaskConfig config = skills::TaskConfig::load(skills::resolveTaskPath(name));
    skills::TaskEnv env(config);
    env.reset(o.seed);
    const std::vector<skills::SkillIndex> plan = skills::oraclePlan(env);
    std::string plan_text;
    for (const skills::SkillIndex k : plan)
      plan_text += (plan_text.empty() ? "" : ", ") + config.task.skills[static_cast<std::size_t>(k)].name;
    const int plan_length = static_cast<int>(plan.size());
    const ExpertSummary sum = runExpert(config, o.episodes, o.seed, false);
    const double final_success = sum.success.empty() ? 0.0 : sum.success.back();
    std::vector<std::string> stage_names;
    for (const skills::GoalStage& g : config.task.stages) stage_names.push_back(g.name);
    std::vector<std::string> instance_names;
    for (const skills::SkillInstance& k : config.task.skills) instance_names.push_back(k.name);
    if (o.json) {
      rows.push(Json::object()
                    .set("task", name)
                    .set("description", config.task.description)
                    .set("stages", stringArray(stage_names))
                    .set("skills", stringArray(instance_names))
                    .set("expert_plan", plan_text)
                    .set("plan_length", plan_length)
                    .set("max_steps", config.env.max_steps)
                    .set("episodes", o.episodes)
                    .set("stage_success", sum.success)
                    .set("expert_success", final_success));
      continue;
    }
    char expert[32];
    std::snprintf(expert, sizeof expert, "%.3f", final_success);
    std::printf("%-22s %6zu %6zu %5d %5d  %-8s  %s\n", name.c_str(), stage_names.size(), instance_names.size(),
                plan_length, config.env.max_steps, o.episodes > 0 ? expert : "-", config.task.description.c_str());
    std::printf("%-22s   plan: %s\n", "", plan_text.c_str());
    std::fflush(stdout);
  }
  if (o.json) {
    std::printf("%s\n", Json::object().set("seed", o.seed).set("episodes", o.episodes).set("tasks", rows).dump().c_str());
    return;
  }
  std::printf("expert: the share of %d scenes from seed %llu in which the expert reaches the last stage; plan: its skill "
              "sequence from seed %llu's start\n",
              o.episodes, static_cast<unsigned long long>(o.seed), static_cast<unsigned long long>(o.seed));
}

struct ToleranceOptions {
  std::string task = skills::defaultTaskPath();
  std::string skill = "grasp";
  int episodes = 50;
  std::uint64_t seed = 1;
  std::vector<double> distances{0.0, 0.005, 0.01, 0.015, 0.02, 0.03, 0.04, 0.06, 0.08};
  bool json = false;
  bool verbose = false;
};

// Success rate of `skill` against the distance of its parameter from the
// oracle's, in a seeded random direction, from the oracle's state before it.
void runTolerance(const ToleranceOptions& o) {
  planning::silenceOmplLogs();
  const skills::TaskConfig config = skills::TaskConfig::load(skills::resolveTaskPath(o.task));
  // A skill instance, or a skill the task has one instance of.
  int skill = config.task.skillIndex(o.skill);
  if (skill < 0 && o.skill.find(':') == std::string::npos) skill = config.task.uniqueInstanceOf(skills::skillFromString(o.skill));
  if (skill < 0) throw ConfigError("--skill " + o.skill + ": not a skill instance of task '" + config.task.name + "'");
  skills::TaskEnv env(config);
  std::vector<int> successes(o.distances.size(), 0), trials(o.distances.size(), 0);
  for (int e = 0; e < o.episodes; ++e) {
    const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(e);
    Rng dir_rng = Rng(seed).fork("tolerance");
    const double angle = dir_rng.uniform(0.0, 2.0 * M_PI);
    for (std::size_t d = 0; d < o.distances.size(); ++d) {
      // The expert's steps up to where it would call the skill.
      env.reset(seed);
      while (!env.done() && skills::oracleAction(env).skill != skill) {
        const skills::Action a = skills::oracleAction(env);
        env.step(a.skill, a.x, a.y);
      }
      if (env.done()) continue;  // the prefix failed: no trial
      const skills::Action a = skills::oracleParameters(env, skill);
      const skills::StepResult r = env.step(skill, a.x + o.distances[d] * std::cos(angle),
                                            a.y + o.distances[d] * std::sin(angle));
      ++trials[d];
      successes[d] += r.new_stage > 0 ? 1 : 0;
      if (o.verbose)
        std::fprintf(stderr, "seed %llu  distance %.3f  direction %+.0f deg  %s  %s%s%s\n",
                     static_cast<unsigned long long>(seed), o.distances[d], angle * 180.0 / M_PI,
                     r.new_stage > 0 ? "success" : "fail", r.outcome.completed() ? "completed" : r.outcome.reason.c_str(),
                     r.collision ? "  collision " : "", r.outcome.collision_pair.c_str());
    }
    if (!o.verbose) std::fprintf(stderr, "\rtolerance %s: episode %d/%d", o.skill.c_str(), e + 1, o.episodes);
  }
  std::fprintf(stderr, "\n");
  if (o.json) {
    Json curve = Json::array();
    for (std::size_t d = 0; d < o.distances.size(); ++d)
      curve.push(Json::object()
                     .set("distance", o.distances[d])
                     .set("trials", trials[d])
                     .set("success_rate", trials[d] ? static_cast<double>(successes[d]) / trials[d] : 0.0));
    Json out = Json::object();
    out.set("skill", o.skill).set("episodes", o.episodes).set("seed", o.seed).set("curve", curve);
    std::printf("%s\n", out.dump().c_str());
    return;
  }
  std::printf("tolerance of %s: success against |param - oracle| (%d episodes from seed %llu)\n", o.skill.c_str(),
              o.episodes, static_cast<unsigned long long>(o.seed));
  std::printf("  distance [m]  trials  success\n");
  for (std::size_t d = 0; d < o.distances.size(); ++d)
    std::printf("  %12.3f  %6d  %7.3f\n", o.distances[d], trials[d],
                trials[d] ? static_cast<double>(successes[d]) / trials[d] : 0.0);
}

}  // namespace

void addSkillCommands(CLI::App& app) {
  auto o = std::make_shared<OracleOptions>();
  CLI::App* oracle = app.add_subcommand("oracle", "Run the scripted expert and report per-stage success");
  oracle->add_option("--task", o->task, "Task file or shipped task name (`skillseq tasks`)");
  oracle->add_option("--episodes", o->episodes, "Episodes")->check(CLI::PositiveNumber);
  oracle->add_option("--seed", o->seed, "First episode seed")->check(CLI::NonNegativeNumber);
  oracle->add_flag("--json", o->json, "One JSON object on stdout");
  oracle->add_flag("-v,--verbose", o->verbose, "A line per step on stderr");
  oracle->callback([o] { runOracle(*o); });

  auto k = std::make_shared<TasksOptions>();
  CLI::App* tasks = app.add_subcommand("tasks", "Every shipped task: stages, skills, the expert's plan and its success");
  tasks->add_option("--episodes", k->episodes, "Expert episodes per task (0: list only)")->check(CLI::NonNegativeNumber);
  tasks->add_option("--seed", k->seed, "First scene seed")->check(CLI::NonNegativeNumber);
  tasks->add_flag("--json", k->json, "One JSON object on stdout");
  tasks->callback([k] { runTasks(*k); });

  auto t = std::make_shared<ToleranceOptions>();
  CLI::App* tol = app.add_subcommand("tolerance", "A skill's success rate against its parameter error");
  tol->add_option("--task", t->task, "Task file or shipped task name (`skillseq tasks`)");
  tol->add_option("--skill", t->skill, "A skill instance of the task (pull:drawer), or pull, grasp, push or put");
  tol->add_option("--episodes", t->episodes, "Scenes per distance")->check(CLI::PositiveNumber);
  tol->add_option("--seed", t->seed, "First scene seed")->check(CLI::NonNegativeNumber);
  tol->add_option("--distances", t->distances, "Parameter errors to test [m]");
  tol->add_flag("--json", t->json, "One JSON object on stdout");
  tol->add_flag("-v,--verbose", t->verbose, "A line per trial on stderr (direction, outcome, failure reason)");
  tol->callback([t] { runTolerance(*t); });
}

}  // namespace skillseq::bench
