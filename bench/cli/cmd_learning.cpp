// `skillseq train`, `skillseq eval` and `skillseq inspect`: the learning library's runs.
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/cli/commands.h"
#include "bench/record/json_writer.h"
#include "learning/agent.h"
#include "learning/evaluation.h"
#include "learning/run_lock.h"
#include "learning/run_request.h"
#include "learning/trainer.h"
#include "planning/motion_planner.h"
#include "skills/task_config.h"
#include "world/error.h"

namespace skillseq::bench {
namespace {

using learning::AgentRegistry;

AgentRegistry makeRegistry() {
  AgentRegistry registry;
  learning::addDefaultAgents(registry);
  return registry;
}

struct TrainCli {
  std::string config = learning::defaultLearnerConfigPath();
  std::string method;
  std::uint64_t seed = 1;
  std::uint64_t steps = 10000;
  std::string out;
  bool resume = false;
  bool overwrite = false;
  bool rerun_stale = false;
  bool quiet = false;
  bool wait = false;
  std::uint64_t stop_after = 0;
  CLI::Option* config_opt = nullptr;
  CLI::Option* method_opt = nullptr;
  CLI::Option* seed_opt = nullptr;
  CLI::Option* steps_opt = nullptr;
};

void runTrain(const TrainCli& c) {
  planning::silenceOmplLogs();
  const AgentRegistry registry = makeRegistry();
  // One run, one process: the directory is read only once its lock is held
  // (a RunTakenError reaches main(), which prints it and exits 75).
  const learning::DirLock lock(c.out, learning::kRunLockName, c.wait, &std::cerr);
  learning::RunRequest q;
  q.out = c.out;
  q.config = c.config;
  q.config_given = c.config_opt->count() > 0;
  q.method = c.method;
  q.seed = c.seed;
  q.seed_given = c.seed_opt->count() > 0;
  q.steps = c.steps;
  q.steps_given = c.steps_opt->count() > 0;
  q.resume = c.resume;
  q.overwrite = c.overwrite;
  q.rerun_stale = c.rerun_stale;
  learning::ResolvedRun resolved = learning::resolveRun(q, registry, &std::cerr);
  const learning::LearnerConfig& config = resolved.config;
  learning::TrainOptions& o = resolved.options;
  o.progress = c.quiet ? nullptr : &std::cerr;
  o.stop_after_episodes = c.stop_after;
  if (resolved.already_finished) {
    // Another process (or an earlier call) finished it: nothing to train.
    std::printf("train %s: seed %llu, already finished (%llu steps) -> %s\n", config.method.c_str(),
                static_cast<unsigned long long>(o.seed), static_cast<unsigned long long>(o.steps), c.out.c_str());
    return;
  }
  std::unique_ptr<learning::Environment> env = learning::makeEnvironment(config);
  const learning::TrainResult r = learning::train(config, o, *env, registry);
  std::printf("train %s: seed %llu, %llu episodes, %llu steps in %.1f s (%.2f steps/s) -> %s\n",
              config.method.c_str(), static_cast<unsigned long long>(o.seed),
              static_cast<unsigned long long>(r.episodes), static_cast<unsigned long long>(r.steps), r.wall_seconds,
              r.wall_seconds > 0 ? static_cast<double>(r.steps) / r.wall_seconds : 0.0, c.out.c_str());
  if (r.last_eval) {
    std::string stages;
    for (const double s : r.last_eval->stage_success) {
      char cell[16];
      std::snprintf(cell, sizeof cell, " %.3f", s);
      stages += cell;
    }
    std::printf("  last eval (%d scenes): stage success%s, mean return %.2f, mean steps %.2f\n", r.last_eval->episodes,
                stages.c_str(), r.last_eval->mean_return, r.last_eval->mean_steps);
  }
}

struct EvalCli {
  std::string run;
  int episodes = 0;
  std::uint64_t seed_base = 0;
  bool json = false;
  CLI::Option* seed_opt = nullptr;
};

void runEval(const EvalCli& c) {
  planning::silenceOmplLogs();
  const AgentRegistry registry = makeRegistry();
  const learning::RunInfo info = learning::readRunInfo(c.run, registry.names());
  std::unique_ptr<learning::Environment> env = learning::makeEnvironment(info.config);
  learning::LoadedRun run = learning::loadRun(c.run, env->spec(), registry);
  const int episodes = c.episodes > 0 ? c.episodes : info.config.eval.episodes;
  const std::uint64_t base = c.seed_opt->count() ? c.seed_base : info.config.eval.seed_base;
  const std::unique_ptr<learning::Policy> policy = run.agent->greedyPolicy();
  const learning::EvalResult e = learning::evaluate(*policy, *env, learning::evalSeeds(base, episodes));
  const std::vector<double> success(e.stage_success.begin(), e.stage_success.end());
  if (c.json) {
    Json out = Json::object();
    out.set("run", c.run)
        .set("method", info.config.method)
        .set("checkpoint_episodes", run.episodes)
        .set("checkpoint_steps", run.steps)
        .set("episodes", e.episodes)
        .set("seed_base", base)
        .set("stage_success", success)
        .set("mean_return", e.mean_return)
        .set("mean_steps", e.mean_steps);
    std::printf("%s\n", out.dump().c_str());
    return;
  }
  std::printf("eval %s (%s, checkpoint at episode %llu, %llu steps): %d scenes from seed %llu\n", c.run.c_str(),
              info.config.method.c_str(), static_cast<unsigned long long>(run.episodes),
              static_cast<unsigned long long>(run.steps), e.episodes, static_cast<unsigned long long>(base));
  std::printf("  stage success  ");
  for (std::size_t k = 0; k < success.size(); ++k) std::printf(" %s%zu: %.3f", k ? " " : "", k + 1, success[k]);
  std::printf("\n");
  if (info.config.environment.kind == "task") {  // the best return: every stage's reward, from the task file
    double best = 0.0;
    for (const skills::GoalStage& g : skills::TaskConfig::load(info.config.taskPath()).task.stages) best += g.reward;
    std::printf("  mean return     %.2f (best %g)\n", e.mean_return, best);
  } else {
    std::printf("  mean return     %.2f\n", e.mean_return);
  }
  std::printf("  mean steps      %.2f per episode\n", e.mean_steps);
}

struct InspectCli {
  std::string run;
  int episodes = 0;
  std::uint64_t seed_base = 0;
  CLI::Option* seed_opt = nullptr;
};

void runInspect(const InspectCli& c) {
  planning::silenceOmplLogs();
  const AgentRegistry registry = makeRegistry();
  const learning::RunInfo info = learning::readRunInfo(c.run, registry.names());
  std::unique_ptr<learning::Environment> env = learning::makeEnvironment(info.config);
  learning::LoadedRun run = learning::loadRun(c.run, env->spec(), registry);
  std::printf("inspect %s: %s, seed %llu, checkpoint at episode %llu, %llu steps, git %s\n", c.run.c_str(),
              info.config.method.c_str(), static_cast<unsigned long long>(info.seed),
              static_cast<unsigned long long>(run.episodes), static_cast<unsigned long long>(run.steps),
              info.git_revision.c_str());
  std::ostringstream dump;
  run.agent->describe(dump);
  std::fputs(dump.str().c_str(), stdout);

  // The low level on the evaluation scenes: walk each scene with the expert and
  // compare the network's (x, y) with the expert's at every stage.
  const int episodes = c.episodes > 0 ? c.episodes : info.config.eval.episodes;
  const std::uint64_t base = c.seed_opt->count() ? c.seed_base : info.config.eval.seed_base;
  std::printf("\nlow level vs the oracle on %d evaluation scenes from seed %llu (walked with the oracle's actions):\n",
              episodes, static_cast<unsigned long long>(base));
  const learning::EnvSpec& spec = env->spec();
  std::vector<double> err_sum(static_cast<std::size_t>(spec.num_skills), 0.0);
  std::vector<int> err_n(static_cast<std::size_t>(spec.num_skills), 0);
  for (std::uint64_t seed : learning::evalSeeds(base, episodes)) {
    learning::Observation obs = env->reset(seed);
    for (int step = 0; step < spec.max_steps && env->stage() < spec.num_stages; ++step) {
      const std::optional<learning::Action> expert = env->expertAction();
      if (!expert) break;
      const auto mine = run.agent->parameters(obs, expert->skill);
      const std::string& skill = spec.skillName(expert->skill);
      if (mine) {
        const double err = std::hypot((*mine)[0] - expert->x, (*mine)[1] - expert->y);
        err_sum[static_cast<std::size_t>(expert->skill)] += err;
        ++err_n[static_cast<std::size_t>(expert->skill)];
        std::printf("  seed %llu stage %d %-6s net (%.4f, %.4f)  oracle (%.4f, %.4f)  error %.4f m\n",
                    static_cast<unsigned long long>(seed), env->stage(), skill.c_str(), (*mine)[0], (*mine)[1],
                    expert->x, expert->y, err);
      } else {
        std::printf("  seed %llu stage %d %-6s (no parameter network)  oracle (%.4f, %.4f)\n",
                    static_cast<unsigned long long>(seed), env->stage(), skill.c_str(), expert->x, expert->y);
      }
      const learning::EnvStep s = env->step(expert->skill, expert->x, expert->y);
      obs = s.observation;
      if (s.done) break;
    }
  }
  std::printf("mean error per skill:");
  for (int k = 0; k < spec.num_skills; ++k)
    if (err_n[static_cast<std::size_t>(k)] > 0)
      std::printf("  %s %.4f m (%d)", spec.skillName(k).c_str(),
                  err_sum[static_cast<std::size_t>(k)] / err_n[static_cast<std::size_t>(k)],
                  err_n[static_cast<std::size_t>(k)]);
  std::printf("\n");
}

}  // namespace

void addLearningCommands(CLI::App& app) {
  auto t = std::make_shared<TrainCli>();
  CLI::App* train = app.add_subcommand("train", "Train an agent (the paper's learner or a baseline) on the task");
  t->config_opt = train->add_option("--config", t->config, "Learner config (YAML)");
  t->method_opt = train->add_option("--method", t->method,
                                    "traditional | improved | improved-literal | random (default: the config's)");
  t->seed_opt = train->add_option("--seed", t->seed, "Run seed")->check(CLI::NonNegativeNumber);
  t->steps_opt = train->add_option("--steps", t->steps, "Budget of environment steps (skill executions)")
                     ->check(CLI::PositiveNumber);
  train->add_option("--out", t->out, "Run directory")->required();
  train->add_flag("--resume", t->resume,
                  "Continue the run in --out from its latest checkpoint (with --config/--method/--seed/--steps: "
                  "start it if --out holds no run yet)");
  train->add_flag("--overwrite", t->overwrite, "Start over even if --out holds a run");
  train->add_flag("--rerun-stale", t->rerun_stale,
                  "With --resume: start the run over if its revision or input files differ from now");
  train->add_flag("-q,--quiet", t->quiet, "No progress lines on stderr");
  train->add_flag("--wait", t->wait,
                  "If another process holds --out's run.lock, wait for it (default: skip the run, exit code 75)");
  train->add_option("--stop-after-episodes", t->stop_after, "Stop as if killed after N episodes (for tests)")
      ->check(CLI::NonNegativeNumber)
      ->group("");  // hidden
  train->callback([t] { runTrain(*t); });

  auto e = std::make_shared<EvalCli>();
  CLI::App* eval = app.add_subcommand("eval", "Run a trained agent's greedy policy on fixed scenes");
  eval->add_option("run", e->run, "Run directory")->required();
  eval->add_option("--episodes", e->episodes, "Scenes (default: the run's eval.episodes)")->check(CLI::PositiveNumber);
  e->seed_opt = eval->add_option("--seed-base", e->seed_base, "First scene seed (default: the run's eval.seed_base)")->check(CLI::NonNegativeNumber);
  eval->add_flag("--json", e->json, "One JSON object on stdout");
  eval->callback([e] { runEval(*e); });

  auto i = std::make_shared<InspectCli>();
  CLI::App* inspect = app.add_subcommand("inspect", "Dump a trained agent: Q table, network vs oracle parameters");
  inspect->add_option("run", i->run, "Run directory")->required();
  inspect->add_option("--episodes", i->episodes, "Scenes (default: the run's eval.episodes)")
      ->check(CLI::PositiveNumber);
  i->seed_opt = inspect->add_option("--seed-base", i->seed_base, "First scene seed (default: the run's eval.seed_base)")->check(CLI::NonNegativeNumber);
  inspect->callback([i] { runInspect(*i); });
}

}  // namespace skillseq::bench
