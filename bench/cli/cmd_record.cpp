// `skillseq record`: runs a policy for one episode and writes the episode file
// that `skillseq viewer` turns into a replay page.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/cli/commands.h"
#include "bench/record/episode_recorder.h"
#include "bench/record/json_writer.h"
#include "bench/record/sweep_script.h"
#include "learning/agent.h"
#include "learning/task_environment.h"
#include "learning/trainer.h"
#include "planning/motion_planner.h"
#include "skills/oracle.h"
#include "skills/task_env.h"
#include "world/error.h"
#include "world/world.h"

namespace skillseq::bench {
namespace {

using world::Vector7d;

struct RecordOptions {
  std::string scene_path = world::defaultScenePath();
  std::string task_path = skills::defaultTaskPath();  ///< For task policies (oracle, trained runs).
  std::uint64_t seed = 1;
  int steps = 5000;  ///< Physics steps; the sim policy's budget (the same default as `sim`).
  std::string policy = "sim";
  std::string out = "episode.json";
  double rate_hz = EpisodeRecorder::kDefaultRateHz;
};

/// The paper's stages for a scene with a drawer and a block, else none.
StageFunction defaultStages(const world::World& w) {
  if (w.partIds().drawers.empty() || w.partIds().blocks.empty()) return {};
  return stageOf(skills::defaultTaskDefinition().conjunctions());
}

/// Drives `world` (already reset, recorder attached) through one episode and
/// marks its skill segments on `recorder`.
using Policy = std::function<void(world::World& world, EpisodeRecorder& recorder,
                                  const RecordOptions& options)>;

// The scripted sweep of `skillseq sim`, step for step (same targets, same
// hash), with each waypoint as a pseudo-skill whose target is the tool's
// (x, y) at that waypoint. Pseudo-skills have no reward: 0.
void runSweep(world::World& w, EpisodeRecorder& rec, const RecordOptions& o) {
  const double dt = w.config().physics.dt;
  const Vector7d start = w.state().q;
  const std::vector<SweepWaypoint> script = sweepScript(w);
  const world::RobotModel& robot = w.robot();
  const auto toolXy = [&](const Vector7d& q) {
    const Eigen::Vector3d p = robot.linkPoses(q, 0.0).at(static_cast<std::size_t>(robot.arm().tcp)).translation();
    return std::pair{p.x(), p.y()};
  };
  // Segment i covers [ends[i-1], ends[i]) of script time; the last one holds at the end.
  std::vector<double> ends;
  double t_end = 0.0;
  for (const SweepWaypoint& wp : script) ends.push_back(t_end += wp.duration);
  const auto segmentAt = [&](double t) {
    std::size_t i = 0;
    while (i < ends.size() && t >= ends[i]) ++i;
    return i;  // == script.size(): holding after the last waypoint
  };
  const auto begin = [&](std::size_t seg) {
    const bool hold = seg == script.size();
    const Vector7d& q = hold ? script.back().q : script[seg].q;
    const auto [x, y] = toolXy(q);
    std::string name = hold ? "hold" : "sweep " + std::to_string(seg + 1);
    if (!hold && script[seg].close_gripper) name += " (closed)";
    rec.beginSkill(name, x, y);
  };
  const auto end = [&] {
    const world::WorldState s = w.state();
    const StageFunction stage = defaultStages(w);
    rec.endSkill(0.0, stage ? stage(w) : 0, s.diverged ? "diverged" : "completed",
                 s.diverged ? "physics diverged" : "");
  };

  Vector7d q, qd;
  bool close = false;
  std::size_t seg = segmentAt(0.0);
  begin(seg);
  for (int i = 0; i < o.steps; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (const std::size_t now = segmentAt(t); now != seg) {
      end();
      begin(seg = now);
    }
    sweepTarget(script, start, t, q, qd, close);
    w.setArmTarget(q, qd);
    if (close) w.closeGripper(); else w.openGripper();
    w.step();
  }
  end();
}

/// A policy over the task: picks each action and sees what followed.
struct TaskPolicy {
  std::function<skills::Action(learning::TaskEnvironment& env, const learning::Observation& obs)> act;
  std::function<void(const skills::Action& a, const learning::EnvStep& step)> observe;  ///< May be empty.
};

// One task episode (skills planned and executed in the world), each skill call
// a segment with its (x, y), reward, stage and failure reason.
void recordTaskEpisode(const RecordOptions& o, learning::TaskEnvironment& env, const std::string& task_path,
                       const TaskPolicy& policy) {
  learning::Observation obs = env.reset(o.seed);
  EpisodeRecorder rec(o.rate_hz);
  rec.setMeta("policy", o.policy);
  rec.setMetaInteger("seed", o.seed);
  rec.setMeta("task", task_path);
  const skills::TaskConfig& task = env.taskEnv().config();
  rec.setMeta("task_name", task.task.name);
  rec.setMetaInteger("stages", static_cast<std::uint64_t>(task.task.numStages()));
  rec.attach(env.taskEnv().world(), stageOf(task.task.conjunctions()));
  double total = 0.0;
  while (!env.taskEnv().done()) {
    const skills::Action a = policy.act(env, obs);
    rec.beginSkill(task.task.skills[static_cast<std::size_t>(a.skill)].name, a.x, a.y);
    const learning::EnvStep s = env.step(a.skill, a.x, a.y);
    if (policy.observe) policy.observe(a, s);
    obs = s.observation;
    const skills::StepResult& r = env.lastResult();
    total += r.reward;
    std::string reason = r.outcome.reason;
    if (r.collision) reason += (reason.empty() ? "" : "; ") + std::string("collision ") + r.outcome.collision_pair;
    if (r.invalid && r.outcome.completed() && !r.collision) reason = "no stage reached";
    rec.endSkill(r.reward, r.stage, std::string(skills::toString(r.outcome.status)), reason);
  }
  rec.setMetaNumber("return", total);
  rec.detach();
  rec.write(o.out);
  std::printf("recorded %zu frames (%.2f s simulated, %zu skills, return %g, stage %d) to %s\n",
              rec.frames().size(), env.taskEnv().world().state().time, rec.skills().size(), total,
              env.taskEnv().stage(), o.out.c_str());
}

// The greedy policy of a `skillseq train` run's latest checkpoint, on the run's
// own task config; ties draw from Rng(seed).fork("eval-policy") as in `eval`,
// so `record --seed S` replays the episode `eval --seed-base S` scores first.
void recordTrainedEpisode(const RecordOptions& o) {
  planning::silenceOmplLogs();
  learning::AgentRegistry registry;
  learning::addDefaultAgents(registry);
  const learning::RunInfo info = learning::readRunInfo(o.policy, registry.names());
  if (info.config.environment.kind != "task")
    throw ConfigError(o.policy + "/config.yaml: environment.kind is '" + info.config.environment.kind +
                      "'; record needs a run on the task environment (kind: task)");
  const std::string task = info.config.taskPath();
  learning::TaskEnvironment env(skills::TaskConfig::load(task));
  learning::LoadedRun run = learning::loadRun(o.policy, env.spec(), registry);
  const std::unique_ptr<learning::Policy> greedy = run.agent->greedyPolicy();
  greedy->beginEpisode();
  Rng rng = Rng(o.seed).fork("eval-policy");
  std::fprintf(stderr, "record: %s (%s, checkpoint at episode %llu, %llu steps), scene seed %llu\n", o.policy.c_str(),
               info.config.method.c_str(), static_cast<unsigned long long>(run.episodes),
               static_cast<unsigned long long>(run.steps), static_cast<unsigned long long>(o.seed));
  recordTaskEpisode(o, env, task,
                    {[&](learning::TaskEnvironment&, const learning::Observation& obs) { return greedy->act(obs, rng); },
                     [&](const skills::Action& a, const learning::EnvStep& s) { greedy->observe(a, s); }});
}

// The registry of policies: each is one more branch here.
Policy policyFor(const std::string& name) {
  if (name == "sim") return runSweep;
  if (name == "oracle" || std::filesystem::is_directory(name)) return {};  // a task policy: see runRecord
  throw Error("unknown policy '" + name +
              "'; known: sim, oracle, or a results directory of `skillseq train`");
}

void runRecord(const RecordOptions& o) {
  const Policy policy = policyFor(o.policy);
  if (!policy && o.policy == "oracle") {
    planning::silenceOmplLogs();
    const std::string task = skills::resolveTaskPath(o.task_path);
    learning::TaskEnvironment env(skills::TaskConfig::load(task));
    recordTaskEpisode(o, env, task,
                      {[](learning::TaskEnvironment& e, const learning::Observation&) {
                         return skills::oracleAction(e.taskEnv());
                       },
                       {}});
    return;
  }
  if (!policy) {
    recordTrainedEpisode(o);
    return;
  }
  const world::SceneConfig config = world::SceneConfig::load(o.scene_path);
  world::World w(config);
  w.reset(o.seed);
  EpisodeRecorder rec(o.rate_hz);
  rec.setMeta("policy", o.policy);
  rec.setMetaInteger("seed", o.seed);
  rec.setMeta("scene", o.scene_path);
  rec.attach(w, defaultStages(w));
  policy(w, rec, o);
  rec.detach();
  rec.write(o.out);
  const world::WorldState s = w.state();
  std::printf("recorded %zu frames (%.2f s simulated, %zu skills, hash %s) to %s\n", rec.frames().size(),
              s.time, rec.skills().size(), hex64(w.stateHash()).c_str(), o.out.c_str());
}

}  // namespace

void addRecordCommands(CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  CLI::App* record = app.add_subcommand("record", "Run a policy for one episode and write an episode file for `viewer`");
  record->add_option("--policy", o->policy, "sim (the scripted sweep of `sim`), oracle, or a results directory")
      ->capture_default_str();
  record->add_option("--scene", o->scene_path, "Scene config (YAML), policy sim");
  record->add_option("--task", o->task_path, "Task file or shipped task name, policy oracle (a run uses its own)");
  record->add_option("--seed", o->seed, "Episode seed")->check(CLI::NonNegativeNumber)->capture_default_str();
  record->add_option("--steps", o->steps, "Physics steps (policy sim)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  record->add_option("--rate", o->rate_hz, "Frames per second of simulated time")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  record->add_option("--out", o->out, "Episode file (JSON)")->capture_default_str();
  record->callback([o] { runRecord(*o); });
}

}  // namespace skillseq::bench
