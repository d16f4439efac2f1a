// The baselines of the paper's §IV-C (learning/ppo.h, learning/task_schema.h):
// the PPO loss gradient against finite differences, PPO on a hybrid-action
// contextual bandit, the task schema on the toy task, seeding and resuming on
// the toy env, and a short deterministic run on the real task.
#define BOOST_TEST_MODULE baselines_test
#include <boost/test/unit_test.hpp>

#include "tests/learning_support.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "learning/agent.h"
#include "learning/evaluation.h"
#include "learning/learner_config.h"
#include "learning/ppo.h"
#include "learning/task_environment.h"
#include "learning/task_schema.h"
#include "learning/toy_env.h"
#include "learning/trainer.h"
#include "planning/motion_planner.h"
#include "skills/task_config.h"
#include "world/error.h"

namespace sl = skillseq::learning;
namespace fs = std::filesystem;
using skillseq::Rng;

namespace {

// The paper's four skill instances, as ToyEnv has them (instance i is skill i).
namespace SkillId {
constexpr sl::SkillIndex kPull = 0, kGrasp = 1, kPush = 2, kPut = 3;
}
const std::vector<std::string> kPaperSkillNames{"pull", "grasp", "push", "put"};

using skillseq::test::slurp;

fs::path freshDir(const std::string& name) { return skillseq::test::freshDir("skillseq_baselines_test", name); }

sl::AgentRegistry registry() { return skillseq::test::defaultRegistry(); }

void expectSameFiles(const fs::path& a, const fs::path& b) { skillseq::test::expectSameRunFiles(a, b); }

/// A random minibatch for the model: old log-probs perturbed so that some
/// ratios fall outside the clip range on either side.
sl::PpoBatch randomBatch(const sl::HybridPolicyModel& model, int n, Rng& rng) {
  sl::PpoBatch b;
  const int obs = model.net().inputs();
  b.obs.resize(obs, n);
  b.u.resize(2, n);
  b.old_logp.resize(n);
  b.advantages.resize(n);
  b.returns.resize(n);
  for (int i = 0; i < n; ++i) {
    for (int r = 0; r < obs; ++r) b.obs(r, i) = rng.uniform(-2, 2);
    b.skill.push_back(static_cast<int>(rng.below(4)));
    b.t.push_back(static_cast<int>(rng.below(5)));
    const sl::HybridPolicyModel::Heads h = model.heads(b.obs.col(i), b.t.back());
    for (int j = 0; j < 2; ++j) b.u(j, i) = h.mean(j, b.skill.back()) + rng.uniform(-1.5, 1.5);
    b.old_logp[i] = sl::hybridLogProb(h, model.logStd(), b.skill.back(), b.u.col(i)) + rng.uniform(-0.5, 0.5);
    b.advantages[i] = rng.uniform(-2, 2);
    b.returns[i] = rng.uniform(-3, 3);
  }
  return b;
}

/// A one-step contextual bandit with a hybrid action: context c uniform in
/// [0, 1]^2; the right skill is Pull for c0 < 0.5 and Put otherwise, the right
/// (x, y) is p(c) = (0.2 + 0.6 c1, 0.8 - 0.6 c0) in the unit box. Reward: the
/// right skill earns 1 - 4 |theta - p| (Euclidean), a wrong one -1.
class BanditEnv final : public sl::Environment {
 public:
  BanditEnv() {
    spec_.observation_size = 2;
    spec_.observation_low = {0, 0};
    spec_.observation_high = {1, 1};
    spec_.task = "bandit";
    spec_.num_skills = 4;
    spec_.skill_names = kPaperSkillNames;
    spec_.num_stages = 4;
    spec_.stage_names = {"stage_1", "stage_2", "stage_3", "stage_4"};
    spec_.bounds.assign(4, {{0.0, 1.0}, {0.0, 1.0}});
    spec_.reference.assign(4, {});
    spec_.relative_bounds.assign(4, {});
    spec_.max_steps = 1;
  }
  const sl::EnvSpec& spec() const override { return spec_; }
  sl::Observation reset(std::uint64_t seed) override {
    Rng rng = Rng(seed).fork("bandit");
    c_ = {rng.uniform01(), rng.uniform01()};
    return {c_[0], c_[1]};
  }
  sl::EnvStep step(sl::SkillIndex skill, double x, double y) override {
    sl::EnvStep s;
    if (skill == rightSkill()) {
      const auto p = target();
      s.reward = 1.0 - 4.0 * std::hypot(x - p[0], y - p[1]);
    } else {
      s.reward = -1.0;
      s.invalid = true;
    }
    s.observation = {c_[0], c_[1]};
    s.done = true;
    s.end_reason = "step_limit";
    return s;
  }
  std::optional<sl::Action> expertParameters(sl::SkillIndex) const override { return std::nullopt; }
  std::optional<sl::Action> expertAction() const override { return std::nullopt; }
  int stage() const override { return 0; }

  sl::SkillIndex rightSkill() const { return c_[0] < 0.5 ? SkillId::kPull : SkillId::kPut; }
  std::array<double, 2> target() const { return {0.2 + 0.6 * c_[1], 0.8 - 0.6 * c_[0]}; }

 private:
  sl::EnvSpec spec_;
  std::array<double, 2> c_{};
};

sl::LearnerConfig toyConfig(const std::string& method) {
  sl::LearnerConfig c;
  c.method = method;
  c.environment.kind = "toy";
  c.eval.every = 400;
  c.eval.episodes = 8;
  c.checkpoint_every = 7;
  c.ppo.rollout_steps = 64;  // so that 2500 steps hold many updates and checkpoints mid-rollout
  c.ppo.minibatch_size = 16;
  c.ppo.epochs = 4;
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(ppo_loss_gradient_equals_finite_differences_for_every_parameter) {
  // Both skill heads (network logits for ppo, the schema table for schema), the
  // Gaussian means and log stds, the value head and every trunk layer.
  for (const int schema_steps : {0, 5}) {
    BOOST_TEST_CONTEXT("schema_steps " << schema_steps) {
      sl::PpoConfig c;
      c.hidden = {5, 7, 4};
      c.entropy_coef = 0.05;
      c.value_coef = 0.5;
      sl::HybridPolicyModel model(3, 4, c, schema_steps);
      Rng rng(5);
      model.initialize(rng);
      Eigen::VectorXd p = model.flatParameters();
      for (Eigen::Index i = 0; i < p.size(); ++i) p[i] += rng.uniform(-0.3, 0.3);  // away from the 0.01 init
      model.setFlatParameters(p);
      const sl::PpoBatch b = randomBatch(model, 12, rng);
      Eigen::VectorXd g;
      const sl::PpoLoss l = sl::ppoLoss(model, c, b, &g);
      BOOST_TEST(l.clip_fraction > 0.0);  // the clipped branch is exercised
      BOOST_TEST(l.clip_fraction < 1.0);
      BOOST_REQUIRE(g.size() == p.size());
      const double h = 1e-6;
      double worst = 0.0;
      for (Eigen::Index i = 0; i < p.size(); ++i) {
        Eigen::VectorXd q = p;
        q[i] = p[i] + h;
        model.setFlatParameters(q);
        const double up = sl::ppoLoss(model, c, b, nullptr).total;
        q[i] = p[i] - h;
        model.setFlatParameters(q);
        const double down = sl::ppoLoss(model, c, b, nullptr).total;
        const double fd = (up - down) / (2 * h);
        const double err = std::abs(fd - g[i]) / std::max(1.0, std::abs(fd));
        worst = std::max(worst, err);
        BOOST_TEST_INFO("parameter " << i << " analytic " << g[i] << " fd " << fd);
        BOOST_TEST(err < 1e-6);
      }
      model.setFlatParameters(p);
      BOOST_TEST_MESSAGE("ppo gradient check (schema_steps " << schema_steps << "): " << p.size()
                                                             << " parameters, worst relative error " << worst);
      // The schema's gradient reaches only the time steps in the batch, and the logits rows of the trunk are absent.
      BOOST_TEST(model.net().outputs() == (schema_steps ? 9 : 13));
    }
  }
}

BOOST_AUTO_TEST_CASE(gae_matches_a_hand_computation) {
  std::vector<double> adv, ret;
  // gamma = lambda = 0.5; step 1 ends an episode, step 2 is bootstrapped with 4:
  // delta_2 = 1 + 0.5 * 4 - 3 = 0, delta_1 = 2 - 2 = 0 (terminal), delta_0 = 0 + 0.5 * 2 - 1 = 0.
  sl::computeGae({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}, {false, true, false}, 4.0, 0.5, 0.5, adv, ret);
  BOOST_TEST(adv == (std::vector<double>{0.0, 0.0, 0.0}), boost::test_tools::per_element());
  BOOST_TEST(ret == (std::vector<double>{1.0, 2.0, 3.0}), boost::test_tools::per_element());
  // A terminal reward of 1 at step 2 propagates back by gamma * lambda: 1, 0.25, 0.0625.
  sl::computeGae({0.0, 0.0, 1.0}, {0.0, 0.0, 0.0}, {false, false, true}, 9.0, 0.5, 0.5, adv, ret);
  BOOST_TEST(adv == (std::vector<double>{0.0625, 0.25, 1.0}), boost::test_tools::per_element());
  // An episode boundary stops it: the reward at step 0 (done) does not see step 1's.
  sl::computeGae({1.0, 5.0}, {0.0, 0.0}, {true, true}, 9.0, 0.5, 0.5, adv, ret);
  BOOST_TEST(adv == (std::vector<double>{1.0, 5.0}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(ppo_solves_a_hybrid_contextual_bandit) {
  sl::LearnerConfig c;
  c.method = "ppo";
  c.eval.every = 0;
  c.eval.episodes = 20;
  c.checkpoint_every = 1000;
  c.progress_every = 100000;
  BanditEnv env;
  sl::TrainOptions o;
  o.out_dir = freshDir("bandit").string();
  o.seed = 1;
  o.steps = 30000;
  sl::train(c, o, env, registry());
  const sl::LoadedRun run = sl::loadRun(o.out_dir, env.spec(), registry());
  const auto policy = run.agent->greedyPolicy();
  int right = 0;
  double dist = 0.0;
  const int n = 200;
  Rng tie(0);
  for (int i = 0; i < n; ++i) {
    const sl::Observation obs = env.reset(static_cast<std::uint64_t>(i));
    policy->beginEpisode();
    const sl::Action a = policy->act(obs, tie);
    right += a.skill == env.rightSkill();
    dist += std::hypot(a.x - env.target()[0], a.y - env.target()[1]) / n;
  }
  BOOST_TEST_MESSAGE("bandit: right skill " << right << "/" << n << ", mean distance " << dist);
  BOOST_TEST(right >= 0.9 * n);
  BOOST_TEST(dist < 0.1);
}

BOOST_AUTO_TEST_CASE(the_schema_learns_a_sequence_that_solves_the_toy_task) {
  // Wide targets (the parameter policy is not what is tested here), the toy's 10
  // skill calls. The learned schema is a fixed sequence that holds pull, grasp,
  // put, push in this order and finishes the task from every evaluation scene.
  // It need not be exactly those four: a repeat costs only -2 (invalid), so the
  // time-indexed schema hedges (seed 1: "pull pull pull grasp ... put push"). With
  // no slack (max_steps 4) it stalls at "pull pull grasp put": fixing step 1 alone
  // gains nothing unless steps 2 and 3 change with it (measured, see README).
  sl::LearnerConfig c;
  c.method = "schema";
  c.environment.kind = "toy";
  c.environment.toy.tolerance = 0.3;
  c.eval.every = 0;
  c.eval.episodes = 50;
  c.checkpoint_every = 1000;
  c.progress_every = 100000;
  sl::ToyEnv env(c.environment.toy);
  sl::TrainOptions o;
  o.out_dir = freshDir("schema_toy").string();
  o.seed = 1;
  o.steps = 20000;
  const sl::TrainResult r = sl::train(c, o, env, registry());
  const sl::LoadedRun run = sl::loadRun(o.out_dir, env.spec(), registry());
  const auto& agent = dynamic_cast<const sl::HybridPpoAgent&>(*run.agent);
  const std::vector<sl::SkillIndex> schema = sl::greedySchema(agent.model());
  std::ostringstream text;
  for (sl::SkillIndex s : schema) text << kPaperSkillNames[static_cast<std::size_t>(s)] << ' ';
  const sl::EvalResult& e = *r.last_eval;
  BOOST_TEST_MESSAGE("toy schema: " << text.str() << "; eval " << e.stage_success[0] << ' ' << e.stage_success[1]
                                    << ' ' << e.stage_success[2] << ' ' << e.stage_success[3]);
  BOOST_REQUIRE(schema.size() == 10u);
  const sl::SkillIndex order[] = {SkillId::kPull, SkillId::kGrasp, SkillId::kPut, SkillId::kPush};
  std::size_t next = 0;
  for (sl::SkillIndex s : schema)
    if (next < 4 && s == order[next]) ++next;
  BOOST_TEST(next == 4u);  // pull, grasp, put, push appear in order
  BOOST_TEST((schema[0] == SkillId::kPull));
  BOOST_TEST(e.stage_success[3] >= 0.9);
}

BOOST_AUTO_TEST_CASE(baselines_are_registered_and_read_their_config) {
  const sl::AgentRegistry r = registry();
  BOOST_TEST(r.has("ppo"));
  BOOST_TEST(r.has("schema"));
  const sl::LearnerConfig c = sl::LearnerConfig::load(sl::defaultLearnerConfigPath(), r.names());
  const sl::PpoConfig d;
  BOOST_TEST(c.ppo.rollout_steps == d.rollout_steps);
  BOOST_TEST(c.ppo.adam.learning_rate == d.adam.learning_rate);
  BOOST_TEST(c.ppo.adam.epsilon == d.adam.epsilon);
  BOOST_TEST(c.ppo.activation == d.activation);
  BOOST_TEST((c.ppo.hidden == std::vector<int>{32, 64, 32}));
  // toYaml reads back to the same text.
  const fs::path d2 = freshDir("yaml");
  fs::create_directories(d2);
  {
    std::ofstream out(d2 / "c.yaml");
    sl::LearnerConfig x = c;
    x.ppo.rollout_steps = 77;
    x.ppo.normalize_rewards = false;
    out << x.toYaml();
  }
  const sl::LearnerConfig back = sl::LearnerConfig::load((d2 / "c.yaml").string(), r.names());
  BOOST_TEST(back.ppo.rollout_steps == 77);
  BOOST_TEST(!back.ppo.normalize_rewards);
  sl::LearnerConfig bad = c;
  bad.ppo.clip = 0.0;
  BOOST_CHECK_THROW(bad.validate(), skillseq::ConfigError);
}

BOOST_AUTO_TEST_CASE(baseline_runs_are_seeded_and_resume_byte_identically) {
  for (const std::string method : {"ppo", "schema"}) {
    BOOST_TEST_CONTEXT("method " << method) {
      const sl::LearnerConfig c = toyConfig(method);
      sl::ToyEnv env;
      sl::TrainOptions o;
      o.seed = 8;
      o.steps = 2500;
      const fs::path full_dir = freshDir("full_" + method);
      o.out_dir = full_dir.string();
      const sl::TrainResult full = sl::train(c, o, env, registry());
      BOOST_TEST(full.finished);
      const fs::path again = freshDir("again_" + method);
      o.out_dir = again.string();
      sl::train(c, o, env, registry());
      expectSameFiles(full_dir, again);
      o.seed = 9;
      o.out_dir = freshDir("other_" + method).string();
      sl::train(c, o, env, registry());
      BOOST_TEST((slurp(full_dir / "episodes.csv") != slurp(fs::path(o.out_dir) / "episodes.csv")));

      // Killed before the first checkpoint, between checkpoints (mid-rollout), and after resuming.
      o.seed = 8;
      o.out_dir = freshDir("resumed_" + method).string();
      o.stop_after_episodes = 3;
      BOOST_TEST(!sl::train(c, o, env, registry()).finished);
      o.resume = true;
      o.stop_after_episodes = 45;
      BOOST_TEST(!sl::train(c, o, env, registry()).finished);
      o.stop_after_episodes = 61;
      BOOST_TEST(!sl::train(c, o, env, registry()).finished);
      o.stop_after_episodes = 0;
      const sl::TrainResult resumed = sl::train(c, o, env, registry());
      BOOST_TEST(resumed.finished);
      BOOST_TEST(resumed.episodes == full.episodes);
      expectSameFiles(full_dir, o.out_dir);

      // The checkpoint restores the agent exactly, and its greedy policy evaluates.
      const sl::LoadedRun run = sl::loadRun(full_dir.string(), env.spec(), registry());
      std::ostringstream text;
      sl::CheckpointWriter w(text);
      run.agent->save(w);
      BOOST_TEST(slurp(full_dir / "checkpoint.txt").find(text.str()) != std::string::npos);
      const auto policy = run.agent->greedyPolicy();
      const sl::EvalResult e = sl::evaluate(*policy, env, sl::evalSeeds(c.eval.seed_base, c.eval.episodes));
      BOOST_TEST(e.mean_return == full.last_eval->mean_return);
      std::ostringstream desc;
      run.agent->describe(desc);
      BOOST_TEST(desc.str().find("agent: " + method) != std::string::npos);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_short_real_run_is_deterministic) {
  // 2 x (20 training steps + one evaluation episode of <= 10 steps) on the real
  // task (data/task.yaml), with a 16-step rollout so that an update happens.
  skillseq::planning::silenceOmplLogs();
  sl::LearnerConfig c;
  c.method = "ppo";
  c.eval.every = 0;
  c.eval.episodes = 1;
  c.checkpoint_every = 1;
  c.ppo.rollout_steps = 16;
  c.ppo.minibatch_size = 8;
  const auto run = [&](const std::string& name) {
    sl::TaskEnvironment env(skillseq::skills::TaskConfig::load(skillseq::skills::defaultTaskPath()));
    sl::TrainOptions o;
    o.out_dir = freshDir(name).string();
    o.seed = 3;
    o.steps = 20;
    const sl::TrainResult r = sl::train(c, o, env, registry());
    BOOST_TEST(r.finished);
    return fs::path(o.out_dir);
  };
  const fs::path a = run("real_a"), b = run("real_b");
  BOOST_TEST_MESSAGE("real ppo episodes.csv:\n" << slurp(a / "episodes.csv"));
  expectSameFiles(a, b);
  const sl::LoadedRun loaded = sl::loadRun(a.string(), sl::TaskEnvironment(skillseq::skills::TaskConfig::load(
                                                                                  skillseq::skills::defaultTaskPath()))
                                                          .spec(),
                                           registry());
  BOOST_TEST(dynamic_cast<const sl::HybridPpoAgent&>(*loaded.agent).updates() >= 1u);
}
