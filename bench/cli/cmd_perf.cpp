// `skillseq perf`: medians over repeats of the testbed's building blocks (ODE
// step, FCL check, IK, one plan query per planner family, each skill with its
// IK/planning/physics split, the physics modes on oracle episodes, one MLP
// training step, one oracle episode) and the split of a short training run's
// environment step. Timings only: it never fails on a number.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/cli/commands.h"
#include "bench/record/json_writer.h"
#include "learning/adam.h"
#include "learning/agent.h"
#include "learning/learner_config.h"
#include "learning/mlp.h"
#include "learning/task_environment.h"
#include "learning/trainer.h"
#include "planning/collision_model.h"
#include "planning/ik.h"
#include "planning/kinematics.h"
#include "planning/motion_planner.h"
#include "skills/oracle.h"
#include "skills/task_env.h"
#include "world/error.h"
#include "world/rng.h"
#include "world/world.h"
#include "world/world_state.h"

namespace skillseq::bench {
namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

double medianOf(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Row {
  std::string item;
  double median_ms;
  int repeats;
  std::string note;
};

struct PerfCli {
  std::string task = skills::defaultTaskPath();
  std::string out = "results/perf.csv";
  int repeats = 5;
  std::uint64_t train_steps = 300;
  bool json = false;
};

/// Where a training run's time goes: the environment's parts from each skill
/// outcome, and the rest (learner updates, evaluation bookkeeping, files) as
/// the remainder of the wall time.
class TimedEnvironment final : public learning::Environment {
 public:
  explicit TimedEnvironment(const skills::TaskConfig& config) : env_(config) {}
  const learning::EnvSpec& spec() const override { return env_.spec(); }
  learning::Observation reset(std::uint64_t seed) override {
    const auto a = Clock::now();
    learning::Observation o = env_.reset(seed);
    reset_ms += ms(a, Clock::now());
    return o;
  }
  learning::EnvStep step(learning::SkillIndex skill, double x, double y) override {
    const auto a = Clock::now();
    learning::EnvStep r = env_.step(skill, x, y);
    step_ms += ms(a, Clock::now());
    const skills::SkillOutcome& o = env_.lastResult().outcome;
    ik_ms += o.ik_ms;
    plan_ms += o.plan_ms - o.shortcut_ms - o.sync_ms;
    shortcut_ms += o.shortcut_ms;
    sync_ms += o.sync_ms;
    physics_ms += o.physics_ms - o.contact_ms;
    contact_ms += o.contact_ms;
    sim_steps += o.sim_steps;
    ++steps;
    return r;
  }
  std::optional<learning::Action> expertParameters(learning::SkillIndex s) const override {
    return env_.expertParameters(s);
  }
  std::optional<learning::Action> expertAction() const override { return env_.expertAction(); }
  int stage() const override { return env_.stage(); }

  double reset_ms{0}, step_ms{0}, ik_ms{0}, plan_ms{0}, shortcut_ms{0}, sync_ms{0}, physics_ms{0}, contact_ms{0};
  std::uint64_t sim_steps{0}, steps{0};

 private:
  learning::TaskEnvironment env_;
};

void runPerf(const PerfCli& c) {
  planning::silenceOmplLogs();
  const skills::TaskConfig config = skills::TaskConfig::load(c.task);
  std::vector<Row> rows;
  const auto guarded = [&](const std::string& item, const auto& fn) {
    try {
      fn();
    } catch (const std::exception& e) {
      rows.push_back({item, std::nan(""), 0, std::string("failed: ") + e.what()});
    }
  };
  const int R = std::max(1, c.repeats);

  skills::TaskEnv env(config);
  env.reset(1);
  world::World& world = env.world();

  guarded("ode_step", [&] {
    std::vector<double> t;
    world.step(50);  // warm up
    for (int r = 0; r < R; ++r) {
      const auto a = Clock::now();
      world.step(200);
      t.push_back(ms(a, Clock::now()) / 200.0);
    }
    rows.push_back({"ode_step", medianOf(t), R, "one physics step of the drawer scene with the arm (batches of 200)"});
  });

  env.reset(2);
  planning::CollisionModel collision(world.robotPtr(), config.collision);
  collision.syncScene(world);
  const planning::Kinematics& kin = env.kinematics();
  const world::Vector7d home = world.jointPositions();
  guarded("fcl_validity_check", [&] {
    Rng rng(7);
    std::vector<world::Vector7d> qs;
    for (int i = 0; i < 256; ++i) {
      world::Vector7d q;
      for (int j = 0; j < 7; ++j) q[j] = rng.uniform(kin.lower()[j], kin.upper()[j]);
      qs.push_back(q);
    }
    std::vector<double> t;
    int valid = 0;
    for (int r = 0; r < R; ++r) {
      const auto a = Clock::now();
      for (const auto& q : qs) valid += collision.isValid(q, 0.02) ? 1 : 0;
      t.push_back(ms(a, Clock::now()) / static_cast<double>(qs.size()));
    }
    rows.push_back({"fcl_validity_check", medianOf(t), R,
                    "CollisionModel::isValid on 256 uniform joint samples (" +
                        std::to_string(valid * 100 / (R * 256)) + "% valid)"});
  });
  guarded("ik_top_down", [&] {
    const world::WorldState s = world.state();
    const Eigen::Vector3d p = s.blocks.at(0).X_WB.translation() + Eigen::Vector3d(0, 0, 0.10);
    const Eigen::Isometry3d goal = planning::topDownToolPose(p, 0.0);
    std::vector<double> t;
    int solved = 0;
    for (int r = 0; r < R; ++r) {
      Rng rng(100 + static_cast<std::uint64_t>(r));
      const auto a = Clock::now();
      const planning::IkResult ik = planning::solveIk(kin, goal, home, config.ik, rng,
                                                      [&](const world::Vector7d& q) { return collision.isValid(q, 0.02); });
      t.push_back(ms(a, Clock::now()));
      solved += ik.solved() ? 1 : 0;
    }
    rows.push_back({"ik_top_down", medianOf(t), R,
                    "solveIk, top-down 10 cm above the block, collision-checked (" + std::to_string(solved) + "/" +
                        std::to_string(R) + " solved)"});
  });
  guarded("plan", [&] {
    // Goal: a collision-free top-down posture above the block.
    const Eigen::Vector3d p = world.state().blocks.at(0).X_WB.translation() + Eigen::Vector3d(0, 0, 0.10);
    Rng rng(11);
    const planning::IkResult ik = planning::solveIk(kin, planning::topDownToolPose(p, 0.0), home, config.ik, rng,
                                                    [&](const world::Vector7d& q) { return collision.isValid(q, 0.02); });
    if (!ik.solved()) throw Error("no IK goal for the plan query");
    for (const char* name : {"RRTConnect", "PRM", "KPIECE1", "BITstar", "FMT"}) {
      guarded(std::string("plan_") + name, [&] {
        planning::PlannerConfig pc = config.planner;
        pc.planner = name;
        pc.try_direct = false;  // the straight line is valid here: without this every planner times one line check
        const planning::MotionPlanner planner(kin.lower(), kin.upper(),
                                              [&](const world::Vector7d& q) { return collision.isValid(q, 0.02); }, pc);
        std::vector<double> t;
        int solved = 0;
        for (int r = 0; r < R; ++r) {
          const auto a = Clock::now();
          const planning::PlanResult res = planner.plan(home, ik.q, 1000 + static_cast<std::uint64_t>(r));
          t.push_back(ms(a, Clock::now()));
          solved += res.status == planning::PlanResult::Status::kSolved ? 1 : 0;
        }
        rows.push_back({std::string("plan_") + name, medianOf(t), R,
                        "home -> top-down over the block, planner always run, task check budget (" + std::to_string(solved) + "/" +
                            std::to_string(R) + " solved)"});
      });
    }
  });
  guarded("episode", [&] {
    std::map<std::string, std::vector<double>> total, ik, plan, phys;
    std::vector<double> episodes;
    for (int r = 0; r < R; ++r) {
      env.reset(500 + static_cast<std::uint64_t>(r));
      const auto a = Clock::now();
      while (!env.done()) {
        const skills::Action act = skills::oracleAction(env);
        const skills::StepResult s = env.step(act.skill, act.x, act.y);
        const std::string& k = config.task.skills[static_cast<std::size_t>(act.skill)].name;
        total[k].push_back(s.outcome.totalMs());
        ik[k].push_back(s.outcome.ik_ms);
        plan[k].push_back(s.outcome.plan_ms);
        phys[k].push_back(s.outcome.physics_ms);
      }
      episodes.push_back(ms(a, Clock::now()));
    }
    for (const auto& [k, v] : total) {
      char note[160];
      std::snprintf(note, sizeof note, "oracle parameters; split ik %.1f ms, plan %.1f ms, physics %.1f ms (medians)",
                    medianOf(ik[k]), medianOf(plan[k]), medianOf(phys[k]));
      rows.push_back({"skill_" + k, medianOf(v), static_cast<int>(v.size()), note});
      rows.push_back({"skill_" + k + "_ik", medianOf(ik[k]), static_cast<int>(v.size()), ""});
      rows.push_back({"skill_" + k + "_plan", medianOf(plan[k]), static_cast<int>(v.size()), ""});
      rows.push_back({"skill_" + k + "_physics", medianOf(phys[k]), static_cast<int>(v.size()), ""});
    }
    rows.push_back({"episode_oracle", medianOf(episodes), R, "one oracle episode (4 skills, reset excluded)"});
  });
  guarded("physics_modes", [&] {
    // Physics time per oracle episode in each mode, the same scenes for all:
    // the modes differ in how many steps they take as well as in their cost.
    struct Mode {
      const char* name;
      const char* arm;
      const char* broad_phase;
      bool auto_disable;
      int contact_links;        // physics.contact_dynamic_links
      const char* free_motion;  // physics.free_motion
      int pull_multiple, push_multiple;  // pull/push.stroke_step_multiple
      const char* carry;        // physics.carry
    };
    const Mode modes[] = {
        {"dynamic_hash", "dynamic", "hash", false, 7, "dynamic", 1, 1, "dynamic"},  // e25591f
        {"dynamic_simple", "dynamic", "simple", false, 7, "dynamic", 1, 1, "dynamic"},
        {"hybrid_simple", "hybrid", "simple", false, 7, "dynamic", 1, 1, "dynamic"},
        {"hybrid_simple_autodisable", "hybrid", "simple", true, 7, "dynamic", 1, 1, "dynamic"},
        {"hybrid_wrist_simple_autodisable", "hybrid", "simple", true, 3, "dynamic", 1, 1, "dynamic"},  // 735144c .. 5d49059
        {"free_step", "hybrid", "simple", true, 3, "step", 1, 1, "dynamic"},
        {"free_skip", "hybrid", "simple", true, 3, "skip", 1, 1, "dynamic"},
        {"free_skip_strokes", "hybrid", "simple", true, 3, "skip", config.pull.stroke_step_multiple,
         config.push.stroke_step_multiple, "dynamic"},  // 7645b59 .. 06e7d5e
        {"rigid_carry", "hybrid", "simple", true, 3, "skip", config.pull.stroke_step_multiple,
         config.push.stroke_step_multiple, "rigid"},  // the default
    };
    for (const Mode& m : modes) {
      guarded(std::string("physics_") + m.name, [&] {
        skills::TaskConfig mc = config;
        mc.scene.physics.arm = m.arm;
        mc.scene.physics.broad_phase = m.broad_phase;
        mc.scene.physics.auto_disable = m.auto_disable;
        mc.scene.physics.contact_dynamic_links = m.contact_links;
        mc.scene.physics.free_motion = m.free_motion;
        mc.scene.physics.carry = m.carry;
        mc.pull.stroke_step_multiple = m.pull_multiple;
        mc.push.stroke_step_multiple = m.push_multiple;
        skills::TaskEnv menv(mc);
        std::vector<double> per_episode, per_step;
        std::uint64_t kinematic = 0, free = 0, unchecked = 0, carried = 0, steps = 0;
        int done4 = 0;
        for (int r = 0; r < R; ++r) {
          menv.reset(500 + static_cast<std::uint64_t>(r));
          double physics = 0.0;
          std::uint64_t n = 0;
          while (!menv.done()) {
            const skills::Action act = skills::oracleAction(menv);
            const skills::StepResult st = menv.step(act.skill, act.x, act.y);
            physics += st.outcome.physics_ms;
            n += st.outcome.sim_steps;
          }
          per_episode.push_back(physics);
          per_step.push_back(n > 0 ? physics / static_cast<double>(n) : std::nan(""));
          const world::WorldState ws = menv.world().state();
          kinematic += ws.kinematic_steps;
          free += ws.free_steps;
          unchecked += ws.unchecked_steps;
          carried += ws.carry_steps;
          steps += ws.step;
          done4 += menv.stage() >= 4 ? 1 : 0;
        }
        const auto pct = [&](std::uint64_t k) {
          return steps > 0 ? 100.0 * static_cast<double>(k) / static_cast<double>(steps) : 0.0;
        };
        char note[480];
        std::snprintf(note, sizeof note,
                      "ms of physics per oracle episode; physics.arm %s, contact_dynamic_links %d, broad_phase %s, "
                      "auto_disable %s, free_motion %s, stroke multiples %d/%d, carry %s: %.0f steps per episode at "
                      "%.1f us, %.0f%% kinematic, %.0f%% free, %.0f%% without a contact pass, %.0f%% carried; "
                      "stage 4 in %d/%d",
                      m.arm, m.contact_links, m.broad_phase, m.auto_disable ? "on" : "off", m.free_motion,
                      m.pull_multiple, m.push_multiple, m.carry, static_cast<double>(steps) / R,
                      1e3 * medianOf(per_step), pct(kinematic), pct(free), pct(unchecked), pct(carried), done4, R);
        rows.push_back({std::string("physics_") + m.name, medianOf(per_episode), R, note});
      });
    }
  });
  if (c.train_steps > 0) guarded("train_split", [&] {
    // A short run of the paper's traditional method: the split of one environment step.
    learning::AgentRegistry registry;
    learning::addDefaultAgents(registry);
    learning::LearnerConfig lc = learning::LearnerConfig::load(learning::defaultLearnerConfigPath(), registry.names());
    lc.method = "traditional";
    TimedEnvironment timed(config);
    learning::TrainOptions o;
    o.seed = 1;
    o.steps = c.train_steps;
    o.overwrite = true;
    o.out_dir = (std::filesystem::temp_directory_path() / ("skillseq_perf_train." + std::to_string(::getpid()))).string();
    const auto a = Clock::now();
    const learning::TrainResult tr = learning::train(lc, o, timed, registry);
    const double total = ms(a, Clock::now());
    std::filesystem::remove_all(o.out_dir);
    // Evaluation episodes run in the same environment: per environment step of either kind.
    const double n = static_cast<double>(std::max<std::uint64_t>(timed.steps, 1));
    const double other_env = timed.step_ms - timed.ik_ms - timed.plan_ms - timed.shortcut_ms - timed.sync_ms -
                             timed.physics_ms - timed.contact_ms;
    const std::vector<std::pair<std::string, double>> parts = {
        {"ik", timed.ik_ms},
        {"planning", timed.plan_ms},
        {"shortcutting", timed.shortcut_ms},
        {"scene_sync", timed.sync_ms},
        {"physics", timed.physics_ms},
        {"contact_monitor", timed.contact_ms},
        {"env_other", other_env + timed.reset_ms},
        {"learner_and_bookkeeping", total - timed.step_ms - timed.reset_ms},
    };
    char note[200];
    std::snprintf(note, sizeof note,
                  "train --method traditional --seed 1 --steps %llu: %llu env steps (training + evaluation), %.1f env "
                  "steps/s, %.0f physics steps each",
                  static_cast<unsigned long long>(c.train_steps), static_cast<unsigned long long>(timed.steps),
                  1000.0 * n / total, static_cast<double>(timed.sim_steps) / n);
    rows.push_back({"train_env_step", total / n, static_cast<int>(tr.steps), note});
    for (const auto& [name, t] : parts) {
      char share[64];
      std::snprintf(share, sizeof share, "mean per env step; %.1f%% of the run", 100.0 * t / total);
      rows.push_back({"train_" + name, t / n, static_cast<int>(tr.steps), share});
    }
  });
  guarded("mlp_train_step", [&] {
    // The learner's shared network on the task: observation plus the skill one-hot.
    const int kInputs = skills::observationSize(config.scene.objects) + config.task.numSkills();
    learning::Mlp net(kInputs, {32, 64, 32}, 2, learning::Activation::kRelu);
    Rng rng(3);
    net.initialize(rng);
    learning::Adam adam(learning::AdamConfig{}, net.numParameters());
    Eigen::MatrixXd x(kInputs, 32), y(2, 32);
    for (int i = 0; i < x.size(); ++i) x.data()[i] = rng.uniform(-1, 1);
    for (int i = 0; i < y.size(); ++i) y.data()[i] = rng.uniform(-1, 1);
    Eigen::VectorXd grad;
    std::vector<double> t;
    for (int r = 0; r < std::max(R, 5); ++r) {
      const auto a = Clock::now();
      for (int k = 0; k < 100; ++k) {
        net.lossAndGradient(x, y, grad);
        adam.step(net.parameters(), grad);
      }
      t.push_back(ms(a, Clock::now()) / 100.0);
    }
    rows.push_back({"mlp_train_step", medianOf(t), std::max(R, 5),
                    "32-64-32 ReLU, " + std::to_string(kInputs) + " inputs, batch 32: loss+gradient+Adam (batches of 100)"});
  });

  std::string csv = "item,median_ms,repeats,note\n";
  for (const Row& r : rows) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", r.median_ms);
    std::string note = r.note;
    std::replace(note.begin(), note.end(), ',', ';');
    csv += r.item + "," + (std::isnan(r.median_ms) ? "nan" : buf) + "," + std::to_string(r.repeats) + "," + note + "\n";
  }
  if (!c.out.empty()) {
    const std::filesystem::path p(c.out);
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    std::ofstream(c.out, std::ios::binary | std::ios::trunc) << csv;
  }
  if (c.json) {
    Json arr = Json::array();
    for (const Row& r : rows)
      arr.push(Json::object().set("item", r.item).set("median_ms", r.median_ms).set("repeats", r.repeats).set("note", r.note));
    std::printf("%s\n", arr.dump().c_str());
    return;
  }
  std::printf("%-26s %12s %8s  %s\n", "item", "median [ms]", "repeats", "note");
  for (const Row& r : rows) std::printf("%-26s %12.4f %8d  %s\n", r.item.c_str(), r.median_ms, r.repeats, r.note.c_str());
  if (!c.out.empty()) std::printf("-> %s\n", c.out.c_str());
}

}  // namespace

void addPerfCommands(CLI::App& app) {
  auto c = std::make_shared<PerfCli>();
  CLI::App* perf = app.add_subcommand("perf", "Timing medians of the testbed's building blocks (table and CSV)");
  perf->add_option("--task", c->task, "Task file");
  perf->add_option("--repeats", c->repeats, "Repeats per item")->check(CLI::PositiveNumber);
  perf->add_option("--out", c->out, "CSV file ('' = none)");
  perf->add_option("--train-steps", c->train_steps, "Budget of the timed training run (0 = skip it)");
  perf->add_flag("--json", c->json, "A JSON array on stdout instead of the table");
  perf->callback([c] { runPerf(*c); });
}

}  // namespace skillseq::bench
