// `skillseq oracle` and `skillseq tolerance`: the skills and the task on their own.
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

void runOracle(const OracleOptions& o) {
  planning::silenceOmplLogs();
  const skills::TaskConfig config = skills::TaskConfig::load(skills::resolveTaskPath(o.task));
  skills::TaskEnv env(config);
  const int stages = env.numStages();
  std::vector<int> reached(static_cast<std::size_t>(stages), 0);
  double total_return = 0.0;
  std::vector<double> skill_ms, ik_ms, plan_ms, physics_ms;
  std::map<std::string, int> failures;
  const auto t0 = std::chrono::steady_clock::now();
  int skill_count = 0;
  for (int e = 0; e < o.episodes; ++e) {
    const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(e);
    env.reset(seed);
    double ret = 0.0;
    while (!env.done()) {
      const skills::Action a = skills::oracleAction(env);
      const skills::StepResult r = env.step(a.skill, a.x, a.y);
      ret += r.reward;
      ++skill_count;
      skill_ms.push_back(r.outcome.totalMs());
      ik_ms.push_back(r.outcome.ik_ms);
      plan_ms.push_back(r.outcome.plan_ms);
      physics_ms.push_back(r.outcome.physics_ms);
      if (r.invalid || r.collision) {
        const std::string key = config.task.skills[static_cast<std::size_t>(a.skill)].name + ": " +
                                (r.outcome.completed() ? (r.collision ? "collision " + r.outcome.collision_pair
                                                                      : std::string("no stage"))
                                                       : r.outcome.reason);
        ++failures[key];
      }
      if (o.verbose)
        std::fprintf(stderr, "seed %llu step %d %s(%.3f, %.3f): reward %g stage %d %s %s\n",
                     static_cast<unsigned long long>(seed), env.steps(), config.task.skills[static_cast<std::size_t>(a.skill)].name.c_str(),
                     a.x, a.y, r.reward, r.stage, std::string(skills::toString(r.outcome.status)).c_str(),
                     (r.outcome.reason + (r.collision ? " collision " + r.outcome.collision_pair : "")).c_str());
    }
    for (int s = 0; s < env.stage(); ++s) ++reached[static_cast<std::size_t>(s)];
    total_return += ret;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<double> success;
  for (int s = 0; s < stages; ++s) success.push_back(static_cast<double>(reached[static_cast<std::size_t>(s)]) / o.episodes);
  double best = 0.0;
  for (const skills::GoalStage& g : config.task.stages) best += g.reward;
  const double skills_per_s = wall > 0 ? skill_count / wall : 0.0;
  if (o.json) {
    Json fails = Json::object();
    for (const auto& [k, n] : failures) fails.set(k, n);
    Json out = Json::object();
    out.set("episodes", o.episodes)
        .set("seed", o.seed)
        .set("stage_success", success)
        .set("mean_return", total_return / o.episodes)
        .set("median_skill_ms", median(skill_ms))
        .set("median_ik_ms", median(ik_ms))
        .set("median_plan_ms", median(plan_ms))
        .set("median_physics_ms", median(physics_ms))
        .set("skills_per_s", skills_per_s)
        .set("skill_executions", skill_count)
        .set("failures", fails);
    std::printf("%s\n", out.dump().c_str());
    return;
  }
  std::printf("oracle: %d episodes from seed %llu (%s)\n", o.episodes, static_cast<unsigned long long>(o.seed),
              o.task.c_str());
  std::printf("  stage success  ");
  for (int s = 0; s < stages; ++s) std::printf(" %d: %.3f ", s + 1, success[static_cast<std::size_t>(s)]);
  std::printf("\n  mean return     %.2f (best %g)\n", total_return / o.episodes, best);
  std::printf("  median skill    %.1f ms = IK %.2f + planning %.1f + physics %.1f (medians of each part)\n",
              median(skill_ms), median(ik_ms), median(plan_ms), median(physics_ms));
  std::printf("  skill executions %d, %.1f per second\n", skill_count, skills_per_s);
  for (const auto& [k, n] : failures) std::printf("  failure  %4d x  %s\n", n, k.c_str());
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
