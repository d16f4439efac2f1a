// skillseq::learning on its own and on the toy environment (fast): eq. (1), the
// MLP's gradients and fit, Adam, under-sampling, epsilon-greedy rates, the
// exploration schemes, configs, checkpoints, determinism and resuming.
#define BOOST_TEST_MODULE learning_test
#include <boost/test/unit_test.hpp>

#include "tests/learning_support.h"

#include <cmath>
#include <cstdlib>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "learning/adam.h"
#include "learning/agent.h"
#include "learning/dataset.h"
#include "learning/evaluation.h"
#include "learning/grid_head.h"
#include "learning/history.h"
#include "learning/learner_config.h"
#include "learning/mlp.h"
#include "learning/parameter_policy.h"
#include "learning/q_table.h"
#include "learning/random_agent.h"
#include "learning/skill_seq_agent.h"
#include "learning/toy_env.h"
#include "learning/trainer.h"
#include "skills/task_config.h"
#include "world/config_reader.h"
#include "world/error.h"
#include "world/scene_config.h"

namespace sl = skillseq::learning;
namespace fs = std::filesystem;
using skillseq::Rng;

namespace {

// The paper's four skill instances: ToyEnv's and the default task's instance i
// is skill i (pull, grasp, push, put).
namespace SkillId {
constexpr sl::SkillIndex kPull = 0, kGrasp = 1, kPush = 2, kPut = 3;
}
constexpr int kPaperSkills = 4;
constexpr std::array<sl::SkillIndex, kPaperSkills> kAllSkills{SkillId::kPull, SkillId::kGrasp, SkillId::kPush,
                                                              SkillId::kPut};
const std::vector<std::string> kPaperSkillNames{"pull", "grasp", "push", "put"};
sl::History extend(const sl::History& h, sl::SkillIndex s, int n, bool finished = false) {
  return sl::extendHistory(h, s, n, kPaperSkills, finished);
}
std::string describe(const sl::History& h) { return sl::describeHistory(h, kPaperSkillNames); }
sl::History parse(std::string_view text) { return sl::parseHistory(text, kPaperSkills); }

using skillseq::test::slurp;

fs::path freshDir(const std::string& name) { return skillseq::test::freshDir("skillseq_learning_test", name); }

sl::AgentRegistry registry() { return skillseq::test::defaultRegistry(); }

/// A toy config that trains fast and checkpoints and evaluates often.
sl::LearnerConfig toyConfig(const std::string& method) {
  sl::LearnerConfig c;
  c.method = method;
  c.environment.kind = "toy";
  c.low_level.adam.learning_rate = 1e-3;
  c.low_level.epochs = 5;
  c.eval.every = 400;
  c.eval.episodes = 8;
  c.checkpoint_every = 7;
  return c;
}

void expectSameFiles(const fs::path& a, const fs::path& b) { skillseq::test::expectSameRunFiles(a, b); }

/// A toy-env agent of `scheme` (root stream Rng(1)) that has begun its first
/// episode, for tests that drive observe() by hand.
sl::SkillSeqAgent handDriven(const sl::LearnerConfig& c, sl::ExplorationScheme scheme) {
  const sl::ToyEnv env;
  sl::SkillSeqAgent agent(c, env.spec(), scheme, Rng(1));
  agent.beginEpisode();
  return agent;
}

/// `agent` saved to a checkpoint and loaded into a fresh traditional toy agent of config `c`.
sl::SkillSeqAgent reloaded(const sl::SkillSeqAgent& agent, const sl::LearnerConfig& c) {
  std::stringstream ck;
  sl::CheckpointWriter w(ck);
  agent.save(w);
  sl::SkillSeqAgent back(c, sl::ToyEnv().spec(), sl::ExplorationScheme::kTraditional, Rng(1));
  sl::CheckpointReader r(ck, "test");
  back.load(r);
  return back;
}

/// Loads `text` as a learner config file bad.yaml; expects a ConfigError naming every one of `parts`.
void expectLearnerConfigError(const std::string& text, const std::vector<std::string>& parts) {
  const fs::path d = freshDir("config");
  fs::create_directories(d);
  const std::string path = (d / "bad.yaml").string();
  std::ofstream(path) << text;
  try {
    sl::LearnerConfig::load(path, registry().names());
    BOOST_ERROR("no error for: " << text);
  } catch (const skillseq::ConfigError& e) {
    const std::string what = e.what();
    for (const auto& p : parts) BOOST_TEST(what.find(p) != std::string::npos, "'" << what << "' lacks '" << p << "'");
  }
}

}  // namespace

// ---------------------------------------------------------------- high level

BOOST_AUTO_TEST_CASE(q_update_is_equation_1_on_a_hand_worked_case) {
  // Q(h,a) = 2, r = 60, lr = 0.5, gamma = 0.9, Q(h',.) = (1, 5, -3, 0):
  // 2 + 0.5 * (60 + 0.9 * 5 - 2) = 33.25; without the max term 2 + 0.5 * 58 = 31.
  sl::QTable q(kPaperSkills);
  const sl::History h = extend({}, SkillId::kPull, 0);
  const sl::History next = extend(h, SkillId::kGrasp, 0);
  q.set(h, SkillId::kGrasp, 2.0);
  q.set(next, SkillId::kPull, 1.0);
  q.set(next, SkillId::kGrasp, 5.0);
  q.set(next, SkillId::kPush, -3.0);
  BOOST_TEST(q.update(h, SkillId::kGrasp, 60.0, next, 0.5, 0.9) == 33.25);
  BOOST_TEST(q.value(h, SkillId::kGrasp) == 33.25);
  BOOST_TEST(q.value(h, SkillId::kPull) == 0.0);  // other entries untouched
  q.set(h, SkillId::kGrasp, 2.0);
  BOOST_TEST(q.update(h, SkillId::kGrasp, 60.0, next, 0.5, 0.9, false) == 31.0);
  // An unseen next history counts as all zeros: 0 + 0.1 * (-2 + 0.9 * 0 - 0) = -0.2.
  BOOST_TEST(q.update("3", SkillId::kPut, -2.0, "33", 0.1, 0.9) == -0.2);
}

BOOST_AUTO_TEST_CASE(histories_keep_the_last_n_skills_and_start_empty) {
  sl::History h;
  BOOST_TEST(describe(h) == "<start>");
  h = extend(h, SkillId::kPull, 2);
  h = extend(h, SkillId::kGrasp, 2);
  h = extend(h, SkillId::kPut, 2);
  BOOST_TEST(describe(h) == "grasp>put");
  sl::History all;
  for (sl::SkillIndex s : {SkillId::kPull, SkillId::kGrasp, SkillId::kPut, SkillId::kPush}) all = extend(all, s, 0);
  BOOST_TEST(describe(all) == "pull>grasp>put>push");
  BOOST_TEST(parse(sl::historyToken({})).empty());
  BOOST_TEST(parse(sl::historyToken(all)) == all);
  BOOST_CHECK_THROW(parse("08"), skillseq::Error);
  const sl::History marked = extend(extend({}, SkillId::kPull, 0, true), SkillId::kGrasp, 0);
  BOOST_TEST(marked == "41");
  BOOST_TEST(describe(marked) == "pull+>grasp");
  BOOST_TEST(parse(sl::historyToken(marked)) == marked);
}

BOOST_AUTO_TEST_CASE(epsilon_greedy_rates_hold) {
  // 200000 draws at epsilon 0.15 with a unique best skill: P(explore) = 0.15 and
  // P(non-greedy skill) = 0.15 * 3/4 = 0.1125; the binomial standard deviations
  // are 8e-4 and 7e-4, the tolerance 0.004 is about 5 of them.
  sl::QTable q(kPaperSkills);
  q.set({}, SkillId::kPut, 1.0);
  Rng rng(11);
  const int n = 200000;
  int explored = 0, non_greedy = 0;
  std::array<int, 4> counts{};
  for (int i = 0; i < n; ++i) {
    bool e = false;
    const sl::SkillIndex s = q.epsilonGreedy({}, 0.15, rng, &e);
    explored += e;
    non_greedy += s != SkillId::kPut;
    ++counts[static_cast<std::size_t>(s)];
  }
  BOOST_TEST(std::abs(explored / double(n) - 0.15) < 0.004);
  BOOST_TEST(std::abs(non_greedy / double(n) - 0.1125) < 0.004);
  for (int k : {0, 1, 2}) BOOST_TEST(std::abs(counts[static_cast<std::size_t>(k)] / double(n) - 0.0375) < 0.003);

  // Greedy ties are broken uniformly (4-way tie at an unseen history).
  std::array<int, 4> ties{};
  for (int i = 0; i < 40000; ++i) ++ties[static_cast<std::size_t>(q.greedy("0", rng))];
  for (int k : ties) BOOST_TEST(std::abs(k / 40000.0 - 0.25) < 0.015);

  // The low level: P(uniform theta) = epsilon, uniform draws inside the bounds.
  sl::ToyEnv env;
  sl::LowLevelConfig lc;
  Rng init(3);
  sl::ParameterPolicy low(lc, env.spec(), init);
  const sl::Observation obs = env.reset(1);
  const auto greedy = low.predict(obs, SkillId::kGrasp);
  const auto& b = env.spec().boundsOf(SkillId::kGrasp);
  int low_explored = 0;
  double mean_x = 0;
  for (int i = 0; i < n; ++i) {
    bool e = false;
    const auto p = low.sample(obs, SkillId::kGrasp, 0.15, rng, &e);
    if (e) {
      ++low_explored;
      mean_x += p[0];
      BOOST_TEST((p[0] >= b.x[0] && p[0] < b.x[1] && p[1] >= b.y[0] && p[1] < b.y[1]));
    } else {
      BOOST_TEST((p == greedy));
    }
  }
  BOOST_TEST(std::abs(low_explored / double(n) - 0.15) < 0.004);
  BOOST_TEST(std::abs(mean_x / low_explored - 0.5 * (b.x[0] + b.x[1])) < 0.003);
}

// ---------------------------------------------------------------- MLP and Adam

namespace {

/// Per layer of `net`: `grad` equals the central differences (step 1e-6) of
/// `loss` in each parameter to 1e-6 relative, and is not zero.
void expectGradientMatchesFiniteDifferences(sl::Mlp& net, const Eigen::VectorXd& grad,
                                            const std::function<double()>& loss, const std::string& what) {
  Eigen::VectorXd numeric(net.numParameters());
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < net.numParameters(); ++i) {
    const double p = net.parameters()[i];
    net.parameters()[i] = p + h;
    const double up = loss();
    net.parameters()[i] = p - h;
    const double down = loss();
    net.parameters()[i] = p;
    numeric[i] = (up - down) / (2 * h);
  }
  for (int l = 0; l < net.numLayers(); ++l) {
    const Eigen::Index begin = net.layerOffset(l);
    const Eigen::Index end = l + 1 < net.numLayers() ? net.layerOffset(l + 1) : net.numParameters();
    const Eigen::VectorXd a = grad.segment(begin, end - begin), n = numeric.segment(begin, end - begin);
    const double rel = (a - n).norm() / std::max(1e-300, a.norm() + n.norm());
    BOOST_TEST_INFO(what << " layer " << l << " |grad| " << a.norm());
    BOOST_TEST(rel < 1e-6);
    BOOST_TEST(a.norm() > 0.0);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(mlp_backprop_equals_finite_differences_in_every_layer) {
  for (sl::Activation act : {sl::Activation::kTanh, sl::Activation::kRelu}) {
    sl::Mlp net(10, {32, 64, 32}, 2, act);
    Rng rng(5);
    net.initialize(rng);
    for (Eigen::Index i = 0; i < net.numParameters(); ++i) net.parameters()[i] += 0.05 * (rng.uniform01() - 0.5);
    Eigen::MatrixXd x(10, 6), y(2, 6);
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = rng.uniform(-1, 1);
    for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] = rng.uniform(-1, 1);
    Eigen::VectorXd grad;
    net.lossAndGradient(x, y, grad);
    expectGradientMatchesFiniteDifferences(net, grad, [&] { return net.loss(x, y); }, std::string(sl::toString(act)));
  }
}

BOOST_AUTO_TEST_CASE(mlp_fits_a_known_nonlinear_map) {
  // y = (sin(pi x1) x2, x1^2 - x2) on [-1, 1]^2 (target variance ~0.4); the
  // 32-64-32 ReLU net with Adam (lr 3e-3) gets the mean squared error (summed
  // over both outputs) below 0.01 on held-out points.
  const auto f = [](Eigen::MatrixXd& out, int i, double a, double b) {
    out(0, i) = std::sin(M_PI * a) * b;
    out(1, i) = a * a - b;
  };
  Rng rng(21);
  const int n = 512;
  Eigen::MatrixXd x(2, n), y(2, n), xt(2, 256), yt(2, 256);
  for (int i = 0; i < n; ++i) {
    x(0, i) = rng.uniform(-1, 1);
    x(1, i) = rng.uniform(-1, 1);
    f(y, i, x(0, i), x(1, i));
  }
  for (int i = 0; i < 256; ++i) {
    xt(0, i) = rng.uniform(-1, 1);
    xt(1, i) = rng.uniform(-1, 1);
    f(yt, i, xt(0, i), xt(1, i));
  }
  sl::Mlp net(2, {32, 64, 32}, 2, sl::Activation::kRelu);
  net.initialize(rng);
  const double before = net.loss(xt, yt);
  sl::AdamConfig ac;
  ac.learning_rate = 3e-3;
  sl::Adam adam(ac, net.numParameters());
  Eigen::VectorXd grad;
  Eigen::MatrixXd bx(2, 64), by(2, 64);
  for (int step = 0; step < 3000; ++step) {
    for (int j = 0; j < 64; ++j) {
      const auto k = static_cast<Eigen::Index>(rng.below(n));
      bx.col(j) = x.col(k);
      by.col(j) = y.col(k);
    }
    net.lossAndGradient(bx, by, grad);
    adam.step(net.parameters(), grad);
  }
  const double after = net.loss(xt, yt);
  BOOST_TEST_MESSAGE("fit: held-out MSE " << before << " -> " << after);
  BOOST_TEST(after < 0.01);
}

BOOST_AUTO_TEST_CASE(adam_steps_match_a_hand_computation) {
  // lr 0.1, betas 0.9 / 0.999, eps 1e-8; p = (1, -2).
  // Step 1, g = (0.5, -1): m = 0.1 g, v = 0.001 g^2, bias-corrected m/v = g, g^2,
  //   p -= 0.1 * g / (|g| + 1e-8) = (0.900000002, -1.900000001).
  // Step 2, g = (0.1, 0.2): m = (0.055, -0.07), v = (2.5975e-4, 1.039e-3),
  //   m/(1-0.81) = (0.289473684, -0.368421053), v/(1-0.998001) = (0.129939970, 0.519759880),
  //   p -= 0.1 * (0.80304096, -0.51102606) -> (0.81969590638, -1.84889739399).
  sl::AdamConfig c;
  c.learning_rate = 0.1;
  sl::Adam adam(c, 2);
  Eigen::VectorXd p(2), g(2);
  p << 1.0, -2.0;
  g << 0.5, -1.0;
  adam.step(p, g);
  BOOST_TEST(std::abs(p[0] - 0.900000002) < 1e-12);
  BOOST_TEST(std::abs(p[1] + 1.900000001) < 1e-12);
  g << 0.1, 0.2;
  adam.step(p, g);
  BOOST_TEST(std::abs(adam.firstMoment()[0] - 0.055) < 1e-15);
  BOOST_TEST(std::abs(adam.secondMoment()[1] - 1.039e-3) < 1e-15);
  BOOST_TEST(std::abs(p[0] - 0.8196959063846518) < 1e-10);
  BOOST_TEST(std::abs(p[1] + 1.8488973939904947) < 1e-10);
  BOOST_TEST(adam.steps() == 2u);
}

BOOST_AUTO_TEST_CASE(parameter_policy_normalizes_and_clips) {
  sl::ToyEnv env;
  sl::LowLevelConfig lc;
  Rng init(1);
  sl::ParameterPolicy low(lc, env.spec(), init);
  const sl::Observation obs{0.0, 0.5, 1.0, 0.25, 0.75, 0.5};
  const Eigen::VectorXd in = low.input(obs, SkillId::kPut);
  BOOST_TEST(in.size() == 10);
  BOOST_TEST(in[0] == -1.0);
  BOOST_TEST(in[1] == 0.0);
  BOOST_TEST(in[2] == 1.0);
  BOOST_TEST(in[3] == -0.5);
  BOOST_TEST((in.tail(4) == Eigen::Vector4d(0, 0, 0, 1)));  // one-hot of put (instance 3)
  const auto& b = env.spec().boundsOf(SkillId::kPut);
  const Eigen::Vector2d t = low.normalizeTheta(SkillId::kPut, b.x[1], b.y[0]);
  BOOST_TEST(t[0] == 1.0);
  BOOST_TEST(t[1] == -1.0);
  // Huge output weights: predictions stay inside the bounds.
  low.network(0).parameters().setConstant(50.0);
  const auto p = low.predict(obs, SkillId::kPut);
  BOOST_TEST((p[0] == b.x[1] && p[1] == b.y[1]));
  // Per-skill networks: four of them, the observation alone as input.
  lc.shared = false;
  sl::ParameterPolicy per(lc, env.spec(), init);
  BOOST_TEST(per.numNetworks() == 4);
  BOOST_TEST(per.input(obs, SkillId::kPull).size() == 6);
}

namespace {

/// Trains a toy low level (weights from Rng(2), shuffles from Rng(3)) on
/// theta = target(env, o, skill) for `skills` in scenes 1..scenes, and returns
/// the mean inf-norm error of its predictions in scenes 1000..1049.
template <typename Target>
double toyFitError(const sl::LowLevelConfig& lc, const std::vector<sl::SkillIndex>& skills, std::uint64_t scenes,
                   Target target) {
  sl::ToyEnv env;
  Rng init(2), train(3);
  sl::ParameterPolicy low(lc, env.spec(), init);
  sl::Dataset data(4);
  for (std::uint64_t seed = 1; seed <= scenes; ++seed) {
    const sl::Observation o = env.reset(seed);
    for (sl::SkillIndex s : skills) {
      const std::array<double, 2> a = target(env, o, s);
      data.add({s == SkillId::kPull ? 1 : 2, s, o, a[0], a[1], seed});
    }
  }
  low.train(data, sl::allIndices(data), train);
  double err = 0;
  int n = 0;
  for (std::uint64_t seed = 1000; seed < 1050; ++seed) {
    const sl::Observation o = env.reset(seed);
    for (sl::SkillIndex s : skills) {
      const std::array<double, 2> a = target(env, o, s);
      const auto p = low.predict(o, s);
      err += std::max(std::abs(p[0] - a[0]), std::abs(p[1] - a[1]));
      ++n;
    }
  }
  return err / n;
}

}  // namespace

BOOST_AUTO_TEST_CASE(parameter_policy_learns_the_toy_targets) {
  // Supervised fit of the toy pull and grasp targets (theta = handle, block):
  // after training on 200 expert samples the mean error is well inside the
  // toy's 0.05 tolerance.
  sl::LowLevelConfig lc;
  lc.adam.learning_rate = 3e-3;
  lc.epochs = 150;
  const double err = toyFitError(lc, {SkillId::kPull, SkillId::kGrasp}, 100,
                                 [](const sl::ToyEnv& env, const sl::Observation&, sl::SkillIndex s) {
                                   const auto a = *env.expertParameters(s);
                                   return std::array<double, 2>{a.x, a.y};
                                 });
  BOOST_TEST_MESSAGE("toy targets: mean inf-norm error " << err);
  BOOST_TEST(err < 0.02);
}

// ---------------------------------------------------------------- data

BOOST_AUTO_TEST_CASE(undersampling_balances_the_classes_and_is_seeded) {
  sl::Dataset data(4);
  const std::array<int, 4> sizes{100, 20, 5, 0};
  for (int stage = 1; stage <= 4; ++stage)
    for (int i = 0; i < sizes[static_cast<std::size_t>(stage - 1)]; ++i)
      data.add({stage, (stage - 1), {double(i)}, 0.0, 0.0, 1});
  BOOST_TEST(data.counts()[0] == 100u);
  BOOST_TEST(data.counts()[3] == 0u);

  Rng rng(9);
  const std::vector<std::size_t> pick = sl::undersample(data, rng);
  BOOST_TEST(pick.size() == 15u);
  std::array<int, 4> per{};
  for (std::size_t i : pick) ++per[static_cast<std::size_t>(data.samples()[i].stage - 1)];
  BOOST_TEST((per == std::array<int, 4>{5, 5, 5, 0}));
  BOOST_TEST(std::is_sorted(pick.begin(), pick.end()));
  BOOST_TEST(std::set<std::size_t>(pick.begin(), pick.end()).size() == pick.size());
  // The smallest class is kept whole: indices 120..124.
  for (std::size_t i = 120; i < 125; ++i) BOOST_TEST(std::count(pick.begin(), pick.end(), i) == 1);

  Rng a(4), b(4), c(5);
  BOOST_TEST((sl::undersample(data, a) == sl::undersample(data, b)));
  BOOST_TEST((sl::undersample(data, a) != sl::undersample(data, c)));

  // Uniform without replacement: over 4000 draws each stage-1 sample is kept
  // with probability 5/100 (expected 200, sd 14; tolerance 5 sd).
  std::vector<int> kept(100, 0);
  for (int r = 0; r < 4000; ++r)
    for (std::size_t i : sl::undersample(data, rng))
      if (i < 100) ++kept[i];
  for (int k : kept) BOOST_TEST(std::abs(k - 200) < 70);

  BOOST_TEST(sl::allIndices(data).size() == 125u);
  sl::Dataset empty(4);
  BOOST_TEST(sl::undersample(empty, rng).empty());

  // A floor of 12: classes above it are cut to 12, the class of 5 is kept whole;
  // a floor at or below the smallest class is the plain rule, draw for draw.
  const std::vector<std::size_t> floored = sl::undersample(data, rng, 12);
  per = {};
  for (std::size_t i : floored) ++per[static_cast<std::size_t>(data.samples()[i].stage - 1)];
  BOOST_TEST((per == std::array<int, 4>{12, 12, 5, 0}));
  Rng d(4), e(4);
  BOOST_TEST((sl::undersample(data, d, 5) == sl::undersample(data, e)));
}

// ---------------------------------------------------------------- exploration schemes

namespace {

struct EpisodeLog {
  std::string label;
  bool any_skill_explored{false};
  bool any_params_explored{false};
  bool q_changed{false};
  bool net_trained{false};
  bool had_data{false};
};

std::vector<EpisodeLog> runScheme(const std::string& method, int episodes, std::uint64_t seed) {
  sl::LearnerConfig c = toyConfig(method);
  c.high_level.epsilon = 0.5;  // make exploration visible in every episode
  c.low_level.epsilon = 0.5;
  sl::ToyEnv env(c.environment.toy);
  const sl::AgentRegistry reg = registry();
  std::unique_ptr<sl::Agent> agent = reg.make(c, env.spec(), sl::agentStream(seed));
  auto* a = dynamic_cast<sl::SkillSeqAgent*>(agent.get());
  BOOST_REQUIRE(a);
  std::vector<EpisodeLog> logs;
  for (int e = 1; e <= episodes; ++e) {
    EpisodeLog log;
    sl::Observation obs = env.reset(sl::trainingSceneSeed(seed, static_cast<std::uint64_t>(e)));
    log.label = agent->beginEpisode();
    for (;;) {
      const sl::Decision d = agent->act(obs);
      log.any_skill_explored |= d.skill_explored;
      log.any_params_explored |= d.params_explored;
      const sl::EnvStep s = env.step(d.action.skill, d.action.x, d.action.y);
      agent->observe(obs, d, s);
      obs = s.observation;
      if (s.done) break;
    }
    const std::map<sl::History, sl::QValues> before = a->qTable().entries();
    const std::uint64_t adam_before = a->lowLevel().optimizer(0).steps();
    log.had_data = a->dataset().size() > 0;
    agent->endEpisode(false);
    log.q_changed = a->qTable().entries() != before;
    log.net_trained = a->lowLevel().optimizer(0).steps() > adam_before;
    logs.push_back(log);
  }
  return logs;
}

}  // namespace

BOOST_AUTO_TEST_CASE(improved_scheme_alternates_by_a_fair_coin_and_updates_as_specified) {
  const std::uint64_t seed = 17;
  const std::vector<EpisodeLog> logs = runScheme("improved", 300, seed);
  // The labels are exactly the coin stream's draws.
  Rng coin = sl::agentStream(seed).fork("coin");
  int low = 0;
  for (const EpisodeLog& l : logs) {
    BOOST_TEST(l.label == (coin.uniform01() < 0.5 ? "low" : "high"));
    if (l.label == "low") {
      ++low;
      BOOST_TEST(!l.any_skill_explored);  // the high level is greedy
      BOOST_TEST(!l.q_changed);           // only the low level is updated
      BOOST_TEST(l.net_trained == l.had_data);
    } else {
      BOOST_TEST(!l.any_params_explored);  // the low level is greedy
      BOOST_TEST(l.q_changed);             // both levels are updated
      BOOST_TEST(l.net_trained == l.had_data);
    }
  }
  BOOST_TEST(std::abs(low / 300.0 - 0.5) < 0.1);
  int with_data = 0;
  for (const EpisodeLog& l : logs) with_data += l.had_data;
  BOOST_TEST(with_data > 100);  // the network really trained in most episodes
}

BOOST_AUTO_TEST_CASE(improved_literal_keeps_the_high_level_exploring_in_both_branches) {
  const std::vector<EpisodeLog> logs = runScheme("improved-literal", 200, 5);
  int both = 0, both_explored_skill = 0;
  for (const EpisodeLog& l : logs) {
    if (l.label == "both") {
      ++both;
      both_explored_skill += l.any_skill_explored;
      BOOST_TEST(!l.q_changed);
    } else {
      BOOST_TEST(l.label == "high");
      BOOST_TEST(!l.any_params_explored);
      BOOST_TEST(l.q_changed);
    }
  }
  BOOST_TEST(both > 60);
  BOOST_TEST(both_explored_skill > both / 2);  // 10 steps at epsilon 0.5
}

BOOST_AUTO_TEST_CASE(traditional_scheme_explores_and_updates_both_levels_every_episode) {
  const std::vector<EpisodeLog> logs = runScheme("traditional", 100, 5);
  int skill = 0, params = 0;
  for (const EpisodeLog& l : logs) {
    BOOST_TEST(l.label == "both");
    BOOST_TEST(l.q_changed);
    BOOST_TEST(l.net_trained == l.had_data);
    skill += l.any_skill_explored;
    params += l.any_params_explored;
  }
  BOOST_TEST(skill > 90);
  BOOST_TEST(params > 90);
}

BOOST_AUTO_TEST_CASE(scarce_samples_raise_the_low_level_epsilon_until_the_next_stage_has_data) {
  // low_level.scarce_samples N, scarce_epsilon e: epsilon + (e - epsilon) *
  // (1 - n / N) while the next stage has n < N samples; off (N = 0): epsilon.
  sl::LearnerConfig c = toyConfig("improved");
  c.low_level.epsilon = 0.2;
  BOOST_TEST(handDriven(c, sl::ExplorationScheme::kImproved).lowEpsilon() == 0.2);
  c.low_level.scarce_samples = 4;
  c.low_level.scarce_epsilon = 0.8;
  sl::SkillSeqAgent agent = handDriven(c, sl::ExplorationScheme::kImproved);
  BOOST_TEST(agent.lowEpsilon() == 0.8);  // stage 1 next, no samples
  const sl::Decision d{{SkillId::kPull, 0.7, 0.3}, false, false};
  sl::EnvStep win;
  win.reward = 60;
  win.new_stage = 1;
  win.stage = 1;
  win.observation = {9, 9, 9, 9, 9, 9};
  agent.observe({1, 2, 3, 4, 5, 6}, d, win);
  BOOST_TEST(agent.lowEpsilon() == 0.8);  // stage 2 next, none of it
  agent.endEpisode(true);
  agent.beginEpisode();
  BOOST_TEST(agent.lowEpsilon() == 0.2 + 0.6 * 0.75, boost::test_tools::tolerance(1e-15));  // stage 1 again: 1 of 4
  for (int i = 0; i < 3; ++i) agent.observe({1, 2, 3, 4, 5, 6}, d, win);
  agent.endEpisode(true);
  agent.beginEpisode();
  BOOST_TEST(agent.lowEpsilon() == 0.2);  // 4 samples: no longer scarce
  c.low_level.scarce_epsilon = 0.1;       // below epsilon: never lowers it
  BOOST_TEST(handDriven(c, sl::ExplorationScheme::kImproved).lowEpsilon() == 0.2);
  expectLearnerConfigError("low_level: {scarce_samples: -1}\n", {"bad.yaml", "low_level.scarce_samples"});
  expectLearnerConfigError("low_level: {scarce_epsilon: 1.5}\n", {"bad.yaml", "low_level.scarce_epsilon"});
}

BOOST_AUTO_TEST_CASE(confirm_stages_train_a_stage_on_samples_whose_episode_got_further) {
  // low_level.confirm_stages L, confirm_min m: a sample of stage s is confirmed
  // once its episode reaches s + L (or the last stage); a stage with >= m
  // confirmed samples trains on those alone, one with fewer on all of them.
  sl::LearnerConfig c = toyConfig("traditional");
  c.low_level.undersample = false;  // the training set is the pool itself
  c.low_level.confirm_stages = 2;
  c.low_level.confirm_min = 1;
  sl::SkillSeqAgent agent = handDriven(c, sl::ExplorationScheme::kTraditional);
  const sl::Observation o = {1, 2, 3, 4, 5, 6};
  auto win = [](int stage) {
    sl::EnvStep s;
    s.reward = 50;
    s.new_stage = stage;
    s.stage = stage;
    s.observation = {0, 0, 0, 0, 0, 0};
    return s;
  };
  const sl::Decision d{{SkillId::kPull, 0.7, 0.3}, false, false};
  // Episode 1 stops at stage 2: nothing is confirmed, every sample trains.
  agent.observe(o, d, win(1));
  agent.observe(o, d, win(2));
  BOOST_TEST((agent.dataset().confirmedCounts() == sl::StageCounts{0, 0, 0, 0}));
  agent.endEpisode(true);
  BOOST_TEST((agent.lastTrainingSet() == std::vector<std::size_t>{0, 1}));
  // Episode 2 reaches stage 3 (confirms its stage 1) and then the last stage (confirms everything left).
  agent.beginEpisode();
  agent.observe(o, d, win(1));  // sample 2
  agent.observe(o, d, win(2));  // sample 3
  agent.observe(o, d, win(3));  // sample 4
  BOOST_TEST(agent.dataset().samples()[2].confirmed);
  BOOST_TEST(!agent.dataset().samples()[3].confirmed);
  BOOST_TEST((agent.dataset().confirmedCounts() == sl::StageCounts{1, 0, 0, 0}));
  agent.observe(o, d, win(4));  // sample 5, the last stage
  BOOST_TEST((agent.dataset().confirmedCounts() == sl::StageCounts{1, 1, 1, 1}));
  agent.endEpisode(false);
  // Episode 1's stage-1 and stage-2 samples no longer train: their stages have a confirmed one.
  BOOST_TEST((agent.lastTrainingSet() == std::vector<std::size_t>{2, 3, 4, 5}));
  // confirm_min 2: one confirmed sample is not enough, every sample trains again.
  sl::Dataset data = agent.dataset();
  BOOST_TEST((sl::confirmedPool(data, 2) == std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
  sl::Sample more;
  more.stage = 1;
  more.confirmed = true;
  data.add(more);  // sample 6: stage 1 now has two confirmed, so its unconfirmed 0 drops out
  BOOST_TEST((sl::confirmedPool(data, 2) == std::vector<std::size_t>{1, 2, 3, 4, 5, 6}));
  BOOST_TEST((sl::confirmedPool(data, 3) == std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6}));
  data.confirm(2);  // again: a no-op
  data.confirm(1);
  BOOST_TEST((data.confirmedCounts() == sl::StageCounts{2, 2, 1, 1}));
  BOOST_TEST((sl::confirmedPool(data, 1) == std::vector<std::size_t>{1, 2, 3, 4, 5, 6}));
  // The flag survives a checkpoint.
  const sl::SkillSeqAgent back = reloaded(agent, c);
  BOOST_TEST((back.dataset().confirmedCounts() == agent.dataset().confirmedCounts()));
  // Off (0): no sample is ever confirmed and every one trains.
  c.low_level.confirm_stages = 0;
  sl::SkillSeqAgent off = handDriven(c, sl::ExplorationScheme::kTraditional);
  for (int stage = 1; stage <= 4; ++stage) off.observe(o, d, win(stage));
  off.endEpisode(false);
  BOOST_TEST((off.dataset().confirmedCounts() == sl::StageCounts{0, 0, 0, 0}));
  BOOST_TEST((off.lastTrainingSet() == std::vector<std::size_t>{0, 1, 2, 3}));
  expectLearnerConfigError("low_level: {confirm_stages: 65}\n", {"bad.yaml", "low_level.confirm_stages"});
  expectLearnerConfigError("low_level: {confirm_min: 0}\n", {"bad.yaml", "low_level.confirm_min"});
}

BOOST_AUTO_TEST_CASE(undersampling_a_pool_of_every_sample_draws_what_undersampling_the_dataset_does) {
  // The pool overload (confirm_stages) must not change the paper's rule's draws.
  sl::Dataset data(3);
  Rng fill(7);
  for (int i = 0; i < 40; ++i) {
    sl::Sample s;
    s.stage = 1 + static_cast<int>(fill.below(i < 30 ? 3 : 2));
    s.x = static_cast<double>(i);
    data.add(s);
  }
  Rng a(11), b(11);
  const auto direct = sl::undersample(data, a, 0);
  const auto pooled = sl::undersample(data, sl::allIndices(data), b, 0);
  BOOST_TEST(direct == pooled);
  BOOST_TEST(a.state() == b.state());
  // A pool without stage 3's samples cuts the others to stage 2's count instead.
  std::vector<std::size_t> no3;
  for (std::size_t i = 0; i < data.size(); ++i)
    if (data.samples()[i].stage != 3) no3.push_back(i);
  const auto cut = sl::undersample(data, no3, a, 0);
  std::size_t twos = 0;
  for (std::size_t i : cut) {
    BOOST_TEST(data.samples()[i].stage != 3);
    twos += data.samples()[i].stage == 2 ? 1 : 0;
  }
  BOOST_TEST(cut.size() == 2 * std::min(data.counts()[0], data.counts()[1]));
  BOOST_TEST(twos == std::min(data.counts()[0], data.counts()[1]));
}

BOOST_AUTO_TEST_CASE(positive_steps_save_the_pre_step_observation_and_parameters) {
  // Drive the agent's observe() with a hand-made successful step.
  sl::LearnerConfig c = toyConfig("improved");
  sl::SkillSeqAgent agent = handDriven(c, sl::ExplorationScheme::kImproved);
  const sl::Observation before{1, 2, 3, 4, 5, 6};
  sl::Decision d{{SkillId::kPull, 0.7, 0.3}, false, false};
  sl::EnvStep win;
  win.reward = 60;
  win.new_stage = 1;
  win.stage = 1;
  win.observation = {9, 9, 9, 9, 9, 9};
  agent.observe(before, d, win);
  sl::EnvStep lose;
  lose.reward = -2;
  lose.invalid = true;
  agent.observe(win.observation, d, lose);
  BOOST_REQUIRE(agent.dataset().size() == 1u);
  const sl::Sample& s = agent.dataset().samples()[0];
  BOOST_TEST(s.stage == 1);
  BOOST_TEST((s.observation == before));
  BOOST_TEST(s.x == 0.7);
  BOOST_TEST(s.y == 0.3);
  BOOST_TEST(agent.history() == "00");

  // high_level.state: skills_outcomes marks the Pull that finished stage 1, so
  // it and the failed Pull after it are different states (paper's state: "00").
  c.high_level.state = "skills_outcomes";
  sl::SkillSeqAgent marked = handDriven(c, sl::ExplorationScheme::kTraditional);  // updates Q every episode
  marked.observe(before, d, win);
  marked.observe(win.observation, d, lose);
  BOOST_TEST(marked.history() == "40");
  BOOST_TEST(describe(marked.history()) == "pull+>pull");
  marked.endEpisode(false);
  BOOST_TEST(marked.qTable().entries().count("4") == 1u);  // Q(pull+, pull) was updated
  BOOST_TEST(marked.qTable().entries().count("0") == 0u);
  // The greedy policy tracks the same marked history.
  const auto greedy = marked.greedyPolicy();
  greedy->beginEpisode();
  greedy->observe(d.action, win);
  Rng tie(3);
  const sl::Action next = greedy->act(win.observation, tie);
  BOOST_TEST((next.skill != SkillId::kPull));  // Q(pull+, pull) < 0, the other skills are untried (0)
}

// ---------------------------------------------------------------- config

BOOST_AUTO_TEST_CASE(learner_yaml_loads_and_round_trips) {
  const sl::LearnerConfig c = sl::LearnerConfig::load(sl::defaultLearnerConfigPath(), registry().names());
  BOOST_TEST(c.method == "improved");
  BOOST_TEST(c.high_level.epsilon == 0.15);
  BOOST_TEST(c.low_level.adam.learning_rate == 1e-4);
  BOOST_TEST((c.low_level.hidden == std::vector<int>{32, 64, 32}));
  BOOST_TEST(fs::exists(c.taskPath()));
  // toYaml() reads back to the same config.
  skillseq::ConfigMap map = skillseq::ConfigMap::fromString(c.toYaml(), "roundtrip");
  const sl::LearnerConfig back = sl::LearnerConfig::read(map, "/");
  map.finish();
  BOOST_TEST(back.toYaml() == c.toYaml());
  const sl::LearnerConfig toy = sl::LearnerConfig::load(sl::defaultLearnerConfigPath().substr(
      0, sl::defaultLearnerConfigPath().size() - std::string("learner.yaml").size()) + "toy.yaml");
  BOOST_TEST(toy.environment.kind == "toy");
}

BOOST_AUTO_TEST_CASE(bad_learner_keys_and_values_name_file_line_and_key) {
  const auto expect = expectLearnerConfigError;
  expect("high_level:\n  epsilon: 1.5\n", {"bad.yaml:2:", "high_level.epsilon"});
  expect("low_level:\n  hiden: [3]\n", {"bad.yaml:2:", "low_level.hiden", "unknown"});
  expect("method: ppo2\n", {"bad.yaml:1:", "method", "improved-literal"});
  expect("low_level:\n  hidden: [32, 0.5]\n", {"bad.yaml:2:", "low_level.hidden"});
  expect("eval:\n  seed_base: 9300000000000000000\n", {"bad.yaml:2:", "eval.seed_base", "2^63"});
  expect("environment:\n  kind: mujoco\n", {"bad.yaml:2:", "environment.kind"});
  expect("low_level:\n  adam:\n    beta1: 1.0\n", {"bad.yaml:3:", "low_level.adam.beta1"});
}

BOOST_AUTO_TEST_CASE(registry_names_methods_and_rejects_unknown_ones) {
  const sl::AgentRegistry r = registry();
  const std::vector<std::string> names = r.names();
  BOOST_TEST(std::is_sorted(names.begin(), names.end()));
  for (const char* m : {"improved", "improved-literal", "random", "traditional"}) BOOST_TEST(r.has(m));
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  try {
    r.require("nonsense");
    BOOST_ERROR("no error");
  } catch (const skillseq::ConfigError& e) {
    BOOST_TEST(std::string(e.what()) == "unknown method 'nonsense'; known: " + known);
  }
  sl::AgentRegistry twice;
  sl::addDefaultAgents(twice);
  BOOST_CHECK_THROW(sl::addDefaultAgents(twice), skillseq::Error);
}

// ---------------------------------------------------------------- runs on the toy env

BOOST_AUTO_TEST_CASE(agent_checkpoints_round_trip_exactly) {
  for (const std::string method : {"improved", "random"}) {
    const fs::path d = freshDir("ckpt_" + method);
    sl::LearnerConfig c = toyConfig(method);
    sl::ToyEnv env;
    sl::TrainOptions o;
    o.out_dir = d.string();
    o.steps = 600;
    sl::train(c, o, env, registry());
    const sl::LoadedRun run = sl::loadRun(d.string(), env.spec(), registry());
    BOOST_TEST(run.steps == 600u);
    std::ostringstream again;
    sl::CheckpointWriter w(again);
    run.agent->save(w);
    const std::string file = slurp(d / "checkpoint.txt");
    BOOST_TEST(file.find(again.str()) != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(same_seed_gives_byte_identical_outputs) {
  const auto run = [](const std::string& name, std::uint64_t seed) {
    const fs::path d = freshDir(name);
    sl::ToyEnv env;
    sl::TrainOptions o;
    o.out_dir = d.string();
    o.seed = seed;
    o.steps = 2000;
    sl::train(toyConfig("improved"), o, env, registry());
    return d;
  };
  const fs::path a = run("det_a", 3), b = run("det_b", 3), c = run("det_c", 4);
  expectSameFiles(a, b);
  BOOST_TEST((slurp(a / "episodes.csv") != slurp(c / "episodes.csv")));
  BOOST_TEST((slurp(a / "eval.csv") != slurp(c / "eval.csv")));
  // Row counts: every episode and one eval per 400 steps (the last one at the end).
  std::istringstream ev(slurp(a / "eval.csv"));
  int rows = -1;
  for (std::string line; std::getline(ev, line);) ++rows;
  BOOST_TEST(rows == 5);
}

BOOST_AUTO_TEST_CASE(eval_scenes_csv_holds_every_scene_of_every_evaluation) {
  // One row per evaluation scene, in order; their stages and returns give
  // eval.csv's per-stage success and mean return exactly.
  const fs::path d = freshDir("eval_scenes");
  sl::ToyEnv env;
  sl::LearnerConfig c = toyConfig("improved");
  c.eval.episodes = 7;
  sl::TrainOptions o;
  o.out_dir = d.string();
  o.seed = 5;
  o.steps = 1200;
  sl::train(c, o, env, registry());
  const auto rows = [](const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::istringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) f.push_back(cell);
      out.push_back(f);
    }
    return out;
  };
  const auto evals = rows(slurp(d / "eval.csv"));
  const auto scenes = rows(slurp(d / "eval_scenes.csv"));
  BOOST_TEST(slurp(d / "eval_scenes.csv").rfind("env_steps,episode,scene_seed,stage,return,steps\n", 0) == 0u);
  BOOST_REQUIRE(!evals.empty());
  BOOST_REQUIRE(scenes.size() == evals.size() * 7);
  for (std::size_t e = 0; e < evals.size(); ++e) {
    double ret = 0.0;
    std::array<int, 4> reached{};
    for (std::size_t k = 0; k < 7; ++k) {
      const auto& r = scenes[e * 7 + k];
      BOOST_TEST(r[0] == evals[e][0]);  // env_steps
      BOOST_TEST(r[1] == evals[e][1]);  // episode
      BOOST_TEST(std::stoull(r[2]) == c.eval.seed_base + k);
      for (int s = 0; s < std::stoi(r[3]); ++s) ++reached[static_cast<std::size_t>(s)];
      ret += std::stod(r[4]);
    }
    for (int s = 0; s < 4; ++s)
      BOOST_TEST(std::stod(evals[e][static_cast<std::size_t>(2 + s)]) == reached[static_cast<std::size_t>(s)] / 7.0,
                 boost::test_tools::tolerance(1e-9));
    BOOST_TEST(std::stod(evals[e][6]) == ret / 7, boost::test_tools::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(resumed_runs_equal_uninterrupted_ones_for_every_method) {
  for (const std::string method : {"improved", "traditional", "improved-literal", "random"}) {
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

      // Killed three times: before the first checkpoint, between checkpoints
      // (rows past the checkpoint to be dropped), and again after resuming.
      o.out_dir = freshDir("resumed_" + method).string();
      o.stop_after_episodes = 3;
      BOOST_TEST(!sl::train(c, o, env, registry()).finished);
      BOOST_TEST(!fs::exists(sl::checkpointPath(o.out_dir)));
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
    }
  }
}

BOOST_AUTO_TEST_CASE(an_existing_run_is_not_overwritten_by_accident) {
  const fs::path d = freshDir("exists");
  sl::ToyEnv env;
  sl::TrainOptions o;
  o.out_dir = d.string();
  o.steps = 100;
  sl::train(toyConfig("improved"), o, env, registry());
  BOOST_CHECK_THROW(sl::train(toyConfig("improved"), o, env, registry()), skillseq::Error);
  o.overwrite = true;
  BOOST_CHECK_NO_THROW(sl::train(toyConfig("improved"), o, env, registry()));
  o.overwrite = false;
  o.resume = true;
  o.seed = 99;  // a resume must match the run
  BOOST_CHECK_THROW(sl::train(toyConfig("improved"), o, env, registry()), skillseq::Error);
}

BOOST_AUTO_TEST_CASE(progress_durations_round_to_the_unit_shown) {
  BOOST_TEST(sl::formatDuration(0.0) == "0s");
  BOOST_TEST(sl::formatDuration(59.4) == "59s");
  BOOST_TEST(sl::formatDuration(59.6) == "1m00s");
  BOOST_TEST(sl::formatDuration(187.0) == "3m07s");
  BOOST_TEST(sl::formatDuration(7530.0) == "2h05m");
  BOOST_TEST(sl::formatDuration(-1.0) == "?");  // no rate yet
  BOOST_TEST(sl::formatDuration(std::numeric_limits<double>::quiet_NaN()) == "?");
  BOOST_TEST(sl::formatDuration(std::numeric_limits<double>::infinity()) == "?");
}

BOOST_AUTO_TEST_CASE(training_and_eval_seeds_are_disjoint_and_eval_is_reproducible) {
  for (std::uint64_t e = 1; e < 1000; ++e) BOOST_TEST(sl::trainingSceneSeed(1, e) >= (1ULL << 63));
  BOOST_TEST(sl::trainingSceneSeed(1, 1) != sl::trainingSceneSeed(2, 1));
  // `eval` on the run's seeds reproduces the last eval.csv row (same policy, same scenes).
  const fs::path d = freshDir("evalrepro");
  sl::ToyEnv env;
  sl::TrainOptions o;
  o.out_dir = d.string();
  o.steps = 1200;
  const sl::TrainResult r = sl::train(toyConfig("improved"), o, env, registry());
  const sl::LoadedRun run = sl::loadRun(d.string(), env.spec(), registry());
  const auto policy = run.agent->greedyPolicy();
  const sl::EvalResult e = sl::evaluate(*policy, env, sl::evalSeeds(1000000000, 8));
  BOOST_REQUIRE(r.last_eval.has_value());
  BOOST_TEST((e.stage_success == r.last_eval->stage_success));
  BOOST_TEST(e.mean_return == r.last_eval->mean_return);
}

BOOST_AUTO_TEST_CASE(random_evaluations_differ_between_run_seeds_and_repeat_within_one) {
  // The floor's greedy policy is random: its evaluation must depend on the run
  // seed too (or every seed would score identically, std 0), yet repeat for one.
  sl::ToyEnv env;
  const sl::LearnerConfig c = toyConfig("random");
  const auto actions = [&](std::uint64_t run_seed) {
    const auto agent = registry().make(c, env.spec(), sl::agentStream(run_seed));
    const auto policy = agent->greedyPolicy();
    std::vector<double> xs;
    for (const sl::EpisodeOutcome& o : sl::evaluate(*policy, env, sl::evalSeeds(1000000000, 6)).outcomes)
      for (const sl::Action& a : o.actions) xs.push_back(a.x);
    return xs;
  };
  BOOST_TEST((actions(1) == actions(1)));
  BOOST_TEST((actions(1) != actions(2)));
}

BOOST_AUTO_TEST_CASE(the_paper_agent_learns_the_toy_task_and_beats_random) {
  // Seeded smoke test with loose thresholds: after 8000 toy steps the improved
  // scheme's greedy policy opens the drawer in 40+% of 50 scenes (0.58 at the
  // time of writing; seeds 2 and 3 give 0.38 and 0.50: the low level learns
  // slowly from its own successes) and its return is well above random's.
  const auto final_eval = [](const std::string& method) {
    sl::LearnerConfig c = toyConfig(method);
    c.eval.episodes = 50;
    c.eval.every = 0;
    c.low_level.epochs = 20;
    sl::ToyEnv env;
    sl::TrainOptions o;
    o.out_dir = freshDir("learns_" + method).string();
    o.seed = 1;
    o.steps = 8000;
    return *sl::train(c, o, env, registry()).last_eval;
  };
  const sl::EvalResult improved = final_eval("improved");
  const sl::EvalResult random = final_eval("random");
  BOOST_TEST_MESSAGE("toy improved: " << improved.stage_success[0] << ' ' << improved.stage_success[1] << ' '
                                      << improved.stage_success[2] << ' ' << improved.stage_success[3]
                                      << " return " << improved.mean_return << "; random return "
                                      << random.mean_return);
  BOOST_TEST(improved.stage_success[0] > 0.4);
  BOOST_TEST(improved.mean_return > random.mean_return + 30);
}

// ---------------------------------------------------------------- the command line

#ifdef SKILLSEQ_CLI
BOOST_AUTO_TEST_CASE(cli_train_resume_eval_and_inspect_on_the_toy_env) {
  const std::string cli = SKILLSEQ_CLI;
  const std::string toy = sl::defaultLearnerConfigPath().substr(
                              0, sl::defaultLearnerConfigPath().size() - std::string("learner.yaml").size()) +
                          "toy.yaml";
  const fs::path a = freshDir("cli_a"), b = freshDir("cli_b");
  const auto sh = [](const std::string& cmd) {
    const int status = std::system((cmd + " > /dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  BOOST_TEST(sh(cli + " train -q --config " + toy + " --seed 4 --steps 1500 --out " + a.string()) == 0);
  BOOST_TEST(sh(cli + " train -q --config " + toy + " --seed 4 --steps 1500 --out " + b.string() +
                " --stop-after-episodes 60") == 0);
  BOOST_TEST(sh(cli + " train -q --resume --out " + b.string()) == 0);
  expectSameFiles(a, b);
  BOOST_TEST(sh(cli + " train -q --resume --seed 5 --out " + b.string()) == 2);  // must match the run

  const std::string json = (freshDir("cli_json").parent_path() / "cli_eval.json").string();
  BOOST_TEST(sh(cli + " eval " + a.string() + " --episodes 5 --seed-base 77 --json > " + json + " 2>/dev/null; test -s " + json) == 0);
  skillseq::ConfigMap m = skillseq::ConfigMap::loadFile(json);
  int episodes = 0;
  std::vector<double> success;
  double mean_return = 1e9;
  m.read("episodes", episodes);
  m.read("stage_success", success);
  m.read("mean_return", mean_return);
  BOOST_TEST(episodes == 5);
  BOOST_TEST(success.size() == 4u);
  BOOST_TEST(mean_return < 1e9);
  BOOST_TEST(sh(cli + " inspect " + a.string() + " --episodes 2") == 0);
  BOOST_TEST(sh(cli + " train -q --method nonsense --out " + freshDir("cli_bad").string()) == 2);
}
#endif

// ---------------------------------------------------------------- issue 12's axes

namespace {

/// A fixed toy observation: block (0.3, 0.7) on the table, handle (0.7, 0.3).
const sl::Observation kToyObs{0.3, 0.7, 0.0, 0.7, 0.3, 0.5};

/// A low level for `spec`, its weights drawn from Rng(1).
sl::ParameterPolicy makePolicy(const sl::LowLevelConfig& config, const sl::EnvSpec& spec) {
  Rng init(1);
  return sl::ParameterPolicy(config, spec, init);
}

/// The toy environment's spec and a default low-level config to vary.
struct ToyLowLevel {
  sl::ToyEnv env;
  const sl::EnvSpec& spec = env.spec();
  sl::LowLevelConfig lc;
};

}  // namespace

BOOST_AUTO_TEST_CASE(rng_normal_has_unit_moments) {
  Rng rng(11);
  constexpr int n = 200000;
  double sum = 0.0, sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    sum += z;
    sq += z * z;
  }
  const double mean = sum / n, var = sq / n - mean * mean;
  BOOST_TEST(std::abs(mean) < 0.01);  // sd of the mean 0.0022
  BOOST_TEST(std::abs(var - 1.0) < 0.015);  // sd of the variance ~0.0032
  Rng a(3), b(3);
  BOOST_TEST(a.normal() == b.normal());
}

BOOST_FIXTURE_TEST_CASE(gaussian_exploration_is_centred_on_the_network_and_clipped, ToyLowLevel) {
  lc.exploration = "gaussian";
  lc.noise = 0.1;
  const sl::ParameterPolicy low = makePolicy(lc, env.spec());
  const sl::SkillIndex skill = SkillId::kGrasp;
  const Eigen::VectorXd out = low.network(0).forward(low.input(kToyObs, skill));
  // The draws below need the mean 4 std inside the box to be unclipped.
  BOOST_REQUIRE(std::abs(out[0]) < 0.6);
  BOOST_REQUIRE(std::abs(out[1]) < 0.6);
  Rng rng(5);
  constexpr int n = 20000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), sq = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    bool explored = false;
    const auto p = low.sample(kToyObs, skill, 1.0, rng, &explored);
    BOOST_REQUIRE(explored);
    const Eigen::Vector2d u = low.normalizeTheta(skill, p[0], p[1]);
    sum += u;
    sq += u.cwiseProduct(u);
  }
  const Eigen::Vector2d mean = sum / n;
  for (int k = 0; k < 2; ++k) {
    const double sd = std::sqrt(sq[k] / n - mean[k] * mean[k]);
    BOOST_TEST(std::abs(mean[k] - out[k]) < 0.004, "mean " << mean[k] << " vs net " << out[k]);  // 5 sd of the mean
    BOOST_TEST(std::abs(sd - 0.1) < 0.004, "std " << sd);
  }
  // epsilon 0: the network's own output, no exploration.
  bool explored = true;
  const auto greedy = low.sample(kToyObs, skill, 0.0, rng, &explored);
  BOOST_TEST(!explored);
  BOOST_TEST((greedy == low.predict(kToyObs, skill)));
  // Wide noise: every draw is clipped into the box, about a third onto each edge.
  lc.noise = 5.0;
  const sl::ParameterPolicy wide = makePolicy(lc, env.spec());
  const auto& b = env.spec().boundsOf(skill);
  int on_edge = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto p = wide.sample(kToyObs, skill, 1.0, rng);
    BOOST_TEST((p[0] >= b.x[0] && p[0] <= b.x[1] && p[1] >= b.y[0] && p[1] <= b.y[1]));
    on_edge += (p[0] == b.x[0] || p[0] == b.x[1]) ? 1 : 0;
  }
  BOOST_TEST(on_edge > 1500);  // P(|out + 5 z| > 1) ~ 0.84
  BOOST_TEST(on_edge < 1900);
}

BOOST_FIXTURE_TEST_CASE(object_frame_round_trips_to_world_and_explores_in_the_relative_box, ToyLowLevel) {
  lc.parameter_frame = "object";
  const sl::ParameterPolicy low = makePolicy(lc, spec);
  // Reference points of the toy: handle for pull and push, block for grasp, 0.1 behind the handle for put.
  BOOST_TEST((low.origin(kToyObs, SkillId::kPull) == std::array<double, 2>{0.7, 0.3}));
  BOOST_TEST((low.origin(kToyObs, SkillId::kGrasp) == std::array<double, 2>{0.3, 0.7}));
  BOOST_TEST((low.origin(kToyObs, SkillId::kPut) == std::array<double, 2>{0.7 + 0.1, 0.3}));
  for (sl::SkillIndex s : kAllSkills) {
    BOOST_TEST_CONTEXT("skill " << kPaperSkillNames[static_cast<std::size_t>(s)]) {
      const auto rel = low.toFrame(kToyObs, s, 0.61, 0.42);
      const auto back = low.toWorld(kToyObs, s, rel[0], rel[1]);
      BOOST_TEST(std::abs(back[0] - 0.61) < 1e-15);
      BOOST_TEST(std::abs(back[1] - 0.42) < 1e-15);
      // The network's box is the relative one; its corners normalise to -1 and 1.
      const auto& rb = spec.relativeBoundsOf(s);
      BOOST_TEST((low.box(s).x == rb.x && low.box(s).y == rb.y));
      const Eigen::Vector2d lo = low.normalizeTheta(s, rb.x[0], rb.y[0]), hi = low.normalizeTheta(s, rb.x[1], rb.y[1]);
      BOOST_TEST((lo == Eigen::Vector2d(-1, -1)));
      BOOST_TEST((hi == Eigen::Vector2d(1, 1)));
      // Predictions and uniform draws land in reference + relative box, which
      // moves with the object.
      const auto o = low.origin(kToyObs, s);
      const auto in_box = [&](const std::array<double, 2>& p) {
        return p[0] >= o[0] + rb.x[0] - 1e-12 && p[0] <= o[0] + rb.x[1] + 1e-12 && p[1] >= o[1] + rb.y[0] - 1e-12 &&
               p[1] <= o[1] + rb.y[1] + 1e-12;
      };
      BOOST_TEST(in_box(low.predict(kToyObs, s)));
      Rng rng(7);
      double xmin = 1e9, xmax = -1e9;
      for (int i = 0; i < 500; ++i) {
        const auto p = low.sample(kToyObs, s, 1.0, rng);
        BOOST_TEST(in_box(p));
        xmin = std::min(xmin, p[0] - o[0]);
        xmax = std::max(xmax, p[0] - o[0]);
      }
      BOOST_TEST(xmin < rb.x[0] + 0.05 * (rb.x[1] - rb.x[0]));  // draws cover the relative box
      BOOST_TEST(xmax > rb.x[1] - 0.05 * (rb.x[1] - rb.x[0]));
    }
  }
  // The world frame keeps the world box and the identity.
  sl::LowLevelConfig world;
  const sl::ParameterPolicy w = makePolicy(world, spec);
  BOOST_TEST((w.box(SkillId::kPut).x == spec.boundsOf(SkillId::kPut).x));
  BOOST_TEST((w.box(SkillId::kPut).y == spec.boundsOf(SkillId::kPut).y));
  BOOST_TEST((w.toFrame(kToyObs, SkillId::kPut, 0.61, 0.42) == std::array<double, 2>{0.61, 0.42}));
}

BOOST_AUTO_TEST_CASE(object_frame_learns_a_constant_offset_from_the_object) {
  // Samples whose theta is always the block + (0.03, -0.02): in the object frame
  // the target is one constant, learned to well inside the toy's tolerance, and
  // the prediction follows the block to scenes it has not seen.
  sl::LowLevelConfig lc;
  lc.parameter_frame = "object";
  lc.adam.learning_rate = 3e-3;
  lc.epochs = 100;
  const double err = toyFitError(lc, {SkillId::kGrasp}, 60, [](const sl::ToyEnv&, const sl::Observation& o, sl::SkillIndex) {
    return std::array<double, 2>{o[0] + 0.03, o[1] - 0.02};
  });
  BOOST_TEST_MESSAGE("object frame, constant offset: mean inf-norm error " << err);
  BOOST_TEST(err < 0.01);
}

BOOST_FIXTURE_TEST_CASE(randomization_input_bounds_map_the_sampled_ranges_to_unit_box, ToyLowLevel) {
  lc.input_bounds = "randomization";
  const sl::ParameterPolicy low = makePolicy(lc, spec);
  const Eigen::VectorXd lo = low.input(spec.sampled_low, SkillId::kPull);
  const Eigen::VectorXd hi = low.input(spec.sampled_high, SkillId::kPull);
  for (int i = 0; i < spec.observation_size; ++i) {
    BOOST_TEST(lo[i] == -1.0);
    BOOST_TEST(hi[i] == 1.0);
  }
  // Every toy reset lies inside the sampled ranges.
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Eigen::VectorXd in = low.input(env.reset(seed), SkillId::kPull);
    BOOST_TEST(in.head(spec.observation_size).cwiseAbs().maxCoeff() <= 1.0);
  }
  // The workspace default is unchanged: the toy's [0, 1] box.
  sl::LowLevelConfig ws;
  const sl::ParameterPolicy w = makePolicy(ws, spec);
  BOOST_TEST(w.input(kToyObs, SkillId::kPull)[0] == 2.0 * 0.3 - 1.0);
  // An environment without sampled ranges cannot use them.
  sl::EnvSpec bare = spec;
  bare.sampled_low.clear();
  BOOST_CHECK_THROW(makePolicy(lc, bare), skillseq::ConfigError);
}

BOOST_AUTO_TEST_CASE(steps_per_update_takes_exactly_k_adam_steps) {
  sl::ToyEnv env;
  sl::Dataset data(4);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const sl::Observation o = env.reset(seed);
    data.add({1, SkillId::kPull, o, o[3], o[4], seed});
    if (seed <= 3) data.add({2, SkillId::kGrasp, o, o[0], o[1], seed});
  }
  sl::LowLevelConfig lc;
  lc.batch_size = 4;
  lc.epochs = 3;
  {
    // Today's rule: epochs x ceil(13 / 4) steps.
    Rng init(1), rng(2);
    sl::ParameterPolicy low(lc, env.spec(), init);
    low.train(data, sl::allIndices(data), rng);
    BOOST_TEST(low.optimizer(0).steps() == 3u * 4u);
  }
  lc.steps_per_update = 7;
  {
    Rng init(1), rng(2);
    sl::ParameterPolicy low(lc, env.spec(), init);
    low.train(data, sl::allIndices(data), rng);
    BOOST_TEST(low.optimizer(0).steps() == 7u);
    low.train(data, sl::undersample(data, rng), rng);
    BOOST_TEST(low.optimizer(0).steps() == 14u);
  }
  {
    // One network per skill: K steps each, whatever its share of the data.
    lc.shared = false;
    Rng init(1), rng(2);
    sl::ParameterPolicy low(lc, env.spec(), init);
    low.train(data, sl::allIndices(data), rng);
    BOOST_TEST(low.optimizer(SkillId::kPull).steps() == 7u);
    BOOST_TEST(low.optimizer(SkillId::kGrasp).steps() == 7u);
    BOOST_TEST(low.optimizer(SkillId::kPut).steps() == 0u);
    lc.shared = true;
  }
  {
    // A batch as large as the set: each of the K steps is the full-batch Adam
    // step, which a hand-driven Mlp and Adam reproduce.
    lc.steps_per_update = 3;
    lc.batch_size = 64;
    Rng init(1), rng(2), init_copy(1);
    sl::ParameterPolicy low(lc, env.spec(), init);
    sl::ParameterPolicy ref(lc, env.spec(), init_copy);
    Eigen::MatrixXd x(ref.network(0).inputs(), static_cast<Eigen::Index>(data.size()));
    Eigen::MatrixXd y(2, static_cast<Eigen::Index>(data.size()));
    for (std::size_t j = 0; j < data.size(); ++j) {
      const sl::Sample& s = data.samples()[j];
      x.col(static_cast<Eigen::Index>(j)) = ref.input(s.observation, s.skill);
      y.col(static_cast<Eigen::Index>(j)) = ref.normalizeTheta(s.skill, s.x, s.y);
    }
    sl::Adam adam(lc.adam, ref.network(0).numParameters());
    Eigen::VectorXd params = ref.network(0).parameters(), grad;
    for (int k = 0; k < 3; ++k) {
      ref.network(0).parameters() = params;
      ref.network(0).lossAndGradient(x, y, grad);
      adam.step(params, grad);
    }
    low.train(data, sl::allIndices(data), rng);
    BOOST_TEST(low.optimizer(0).steps() == 3u);
    BOOST_TEST((low.network(0).parameters() - params).cwiseAbs().maxCoeff() < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(the_coin_sets_the_low_exploring_rate_and_high_updates_always_updates_q) {
  for (const double coin : {0.2, 0.8}) {
    BOOST_TEST_CONTEXT("coin " << coin) {
      sl::LearnerConfig c = toyConfig("improved");
      c.exploration.coin = coin;
      c.low_level.epochs = 0;  // no training: only the labels matter here
      sl::ToyEnv env(c.environment.toy);
      sl::SkillSeqAgent agent(c, env.spec(), sl::ExplorationScheme::kImproved, Rng(21));
      Rng coin_stream = Rng(21).fork("coin");
      constexpr int n = 2000;
      int low = 0;
      for (int e = 0; e < n; ++e) {
        const std::string label = agent.beginEpisode();
        BOOST_TEST(label == (coin_stream.uniform01() < coin ? "low" : "high"));
        low += label == "low";
        BOOST_TEST(agent.mode().update_high == (label == "high"));  // high_updates: paper
      }
      BOOST_TEST(std::abs(static_cast<double>(low) / n - coin) < 0.03);  // 3.3 sd at coin 0.2
    }
  }
  // high_updates: always: low-exploring episodes update Q too, for both improved variants.
  for (const auto scheme : {sl::ExplorationScheme::kImproved, sl::ExplorationScheme::kImprovedLiteral}) {
    sl::LearnerConfig c = toyConfig(std::string(sl::toString(scheme)));
    c.exploration.high_updates = "always";
    sl::ToyEnv env;
    sl::SkillSeqAgent agent(c, env.spec(), scheme, Rng(4));
    int low = 0;
    for (int e = 0; e < 50; ++e) {
      const std::string label = agent.beginEpisode();
      low += label != "high";
      BOOST_TEST(agent.mode().update_high);
      BOOST_TEST(agent.mode().update_low);
      BOOST_TEST(agent.mode().low_explores == (label != "high"));
    }
    BOOST_TEST(low > 10);
  }
  // The literal variant keeps its high level exploring in the low branch, as before.
  sl::LearnerConfig c = toyConfig("improved-literal");
  sl::ToyEnv env;
  sl::SkillSeqAgent lit(c, env.spec(), sl::ExplorationScheme::kImprovedLiteral, Rng(4));
  for (int e = 0; e < 20; ++e) {
    lit.beginEpisode();
    BOOST_TEST(lit.mode().high_explores);
    BOOST_TEST(lit.mode().update_high == !lit.mode().low_explores);
  }
}

BOOST_AUTO_TEST_CASE(positive_samples_record_where_their_theta_and_skill_came_from) {
  const sl::LearnerConfig c = toyConfig("traditional");
  sl::SkillSeqAgent agent = handDriven(c, sl::ExplorationScheme::kTraditional);
  const sl::Observation o{1, 2, 3, 4, 5, 6};
  const auto step = [](int stage, double reward) {
    sl::EnvStep s;
    s.reward = reward;
    s.new_stage = stage;
    s.stage = stage;
    s.invalid = stage == 0;
    s.observation = {0, 0, 0, 0, 0, 0};
    return s;
  };
  // (skill explored, theta explored) = (no, yes), (yes, no), (yes, yes), then a
  // failed exploratory step (saves nothing) and a success from the greedy policy.
  agent.observe(o, {{SkillId::kPull, 0.7, 0.3}, false, true}, step(1, 60));
  agent.observe(o, {{SkillId::kGrasp, 0.3, 0.7}, true, false}, step(2, 70));
  agent.observe(o, {{SkillId::kPut, 0.8, 0.3}, true, true}, step(3, 80));
  agent.observe(o, {{SkillId::kPut, 0.8, 0.3}, true, true}, step(0, -2));
  agent.observe(o, {{SkillId::kPush, 0.6, 0.3}, false, false}, step(4, 100));
  BOOST_REQUIRE(agent.dataset().size() == 4u);
  const auto& s = agent.dataset().samples();
  BOOST_TEST((s[0].theta_explored && !s[0].skill_explored));
  BOOST_TEST((!s[1].theta_explored && s[1].skill_explored));
  BOOST_TEST((s[2].theta_explored && s[2].skill_explored));
  BOOST_TEST((!s[3].theta_explored && !s[3].skill_explored));
  const sl::SampleCounts counts = agent.positiveSampleSources();
  BOOST_TEST((counts.total == sl::StageCounts{1, 1, 1, 1}));
  BOOST_TEST((counts.theta_explored == sl::StageCounts{1, 0, 1, 0}));
  BOOST_TEST((counts.skill_explored == sl::StageCounts{0, 1, 1, 0}));
  // The flags survive a checkpoint.
  const sl::SkillSeqAgent back = reloaded(agent, c);
  const sl::SampleCounts again = back.positiveSampleSources();
  BOOST_TEST((again.theta_explored == counts.theta_explored));
  BOOST_TEST((again.skill_explored == counts.skill_explored));
}

BOOST_AUTO_TEST_CASE(training_writes_sources_csv_beside_episodes_csv) {
  sl::LearnerConfig c = toyConfig("traditional");
  c.low_level.epsilon = 0.5;  // many exploratory draws, so some of them succeed
  c.high_level.epsilon = 0.5;
  const fs::path d = [&c] {
    sl::TrainOptions o;
    o.out_dir = freshDir("sources").string();
    o.steps = 2000;
    sl::ToyEnv env;
    sl::train(c, o, env, registry());
    return fs::path(o.out_dir);
  }();
  const auto rows = [](const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
      out.push_back(f);
    }
    return out;
  };
  const auto src = rows(slurp(d / "sources.csv")), eps = rows(slurp(d / "episodes.csv"));
  BOOST_REQUIRE(src.size() == eps.size());
  BOOST_REQUIRE(src.size() > 2u);
  BOOST_TEST(src[0][2] == "theta_explored_1");
  BOOST_TEST(src[0][9] == "skill_explored_4");
  std::uint64_t explored = 0;
  for (std::size_t i = 1; i < src.size(); ++i) {
    BOOST_REQUIRE(src[i].size() == 10u);
    BOOST_TEST(src[i][0] == eps[i][0]);  // episode
    BOOST_TEST(src[i][1] == eps[i][1]);  // env_steps
    for (int k = 0; k < 4; ++k) {
      const auto total = std::stoull(eps[i][9 + static_cast<std::size_t>(k)]);
      BOOST_TEST(std::stoull(src[i][2 + static_cast<std::size_t>(k)]) <= total);
      BOOST_TEST(std::stoull(src[i][6 + static_cast<std::size_t>(k)]) <= total);
    }
  }
  std::uint64_t total = 0;
  for (int k = 0; k < 4; ++k) {
    explored += std::stoull(src.back()[2 + static_cast<std::size_t>(k)]);
    total += std::stoull(eps.back()[9 + static_cast<std::size_t>(k)]);
  }
  BOOST_TEST_MESSAGE("sources.csv: " << explored << " of " << total << " positives had an explored theta");
  BOOST_TEST(explored > 0u);
  BOOST_TEST(explored < total);  // the network's own outputs succeed too
}

BOOST_AUTO_TEST_CASE(scarce_and_confirm_keys_reach_config_yaml_only_when_set) {
  // A run's config.yaml records them when set (and reads back to the same
  // config); unset, it keeps the bytes of runs made before the keys existed.
  sl::LearnerConfig c;
  const std::string plain = c.toYaml();
  BOOST_TEST(plain.find("scarce_") == std::string::npos);
  BOOST_TEST(plain.find("confirm_") == std::string::npos);
  c.low_level.scarce_samples = 50;
  c.low_level.scarce_epsilon = 0.8;
  c.low_level.confirm_stages = 2;
  c.low_level.confirm_min = 7;
  const std::string set = c.toYaml();
  BOOST_TEST(set.find("  scarce_samples: 50\n  scarce_epsilon: 0.8\n") != std::string::npos);
  BOOST_TEST(set.find("  confirm_stages: 2\n  confirm_min: 7\n") != std::string::npos);
  skillseq::ConfigMap map = skillseq::ConfigMap::fromString(set, "roundtrip");
  const sl::LearnerConfig back = sl::LearnerConfig::read(map, "/");
  map.finish();
  BOOST_TEST(back.low_level.confirm_stages == 2);
  BOOST_TEST(back.low_level.confirm_min == 7);
  BOOST_TEST(back.low_level.scarce_samples == 50);
  BOOST_TEST(back.toYaml() == set);
}

BOOST_AUTO_TEST_CASE(new_axes_keys_round_trip_and_reject_bad_values_with_file_line) {
  // Every new key, set to a non-default value, survives toYaml() -> read().
  const fs::path d = freshDir("axes");
  fs::create_directories(d);
  const std::string good = (d / "good.yaml").string();
  std::ofstream(good) << "low_level:\n  exploration: gaussian\n  noise: 0.35\n  parameter_frame: object\n"
                         "  input_bounds: randomization\n  steps_per_update: 12\n"
                         "exploration:\n  coin: 0.3\n  high_updates: always\n";
  const sl::LearnerConfig c = sl::LearnerConfig::load(good, registry().names());
  BOOST_TEST(c.low_level.exploration == "gaussian");
  BOOST_TEST(c.low_level.noise == 0.35);
  BOOST_TEST(c.low_level.parameter_frame == "object");
  BOOST_TEST(c.low_level.input_bounds == "randomization");
  BOOST_TEST(c.low_level.steps_per_update == 12);
  BOOST_TEST(c.exploration.coin == 0.3);
  BOOST_TEST(c.exploration.high_updates == "always");
  skillseq::ConfigMap map = skillseq::ConfigMap::fromString(c.toYaml(), "roundtrip");
  const sl::LearnerConfig back = sl::LearnerConfig::read(map, "/");
  map.finish();
  BOOST_TEST(back.toYaml() == c.toYaml());
  BOOST_TEST(c.toYaml().find("  steps_per_update: 12\n") != std::string::npos);
  BOOST_TEST(c.toYaml().find("exploration:\n  coin: 0.3\n  high_updates: always\n") != std::string::npos);
  // The defaults are today's behaviour.
  const sl::LearnerConfig def;
  BOOST_TEST(def.low_level.exploration == "uniform");
  BOOST_TEST(def.low_level.parameter_frame == "world");
  BOOST_TEST(def.low_level.input_bounds == "workspace");
  BOOST_TEST(def.low_level.steps_per_update == 0);
  BOOST_TEST(def.exploration.coin == 0.5);
  BOOST_TEST(def.exploration.high_updates == "paper");

  const auto expect = expectLearnerConfigError;
  expect("low_level:\n  exploration: normal\n", {"bad.yaml:2:", "low_level.exploration", "gaussian"});
  expect("low_level:\n  noise: 0\n", {"bad.yaml:2:", "low_level.noise"});
  expect("low_level:\n  noise: -0.1\n", {"bad.yaml:2:", "low_level.noise"});
  expect("low_level:\n  noise: 11\n", {"bad.yaml:2:", "low_level.noise"});
  expect("low_level:\n  parameter_frame: robot\n", {"bad.yaml:2:", "low_level.parameter_frame", "object"});
  expect("low_level:\n  input_bounds: table\n", {"bad.yaml:2:", "low_level.input_bounds", "randomization"});
  expect("low_level:\n  steps_per_update: -1\n", {"bad.yaml:2:", "low_level.steps_per_update"});
  expect("low_level:\n  steps_per_update: 2.5\n", {"bad.yaml:2:", "low_level.steps_per_update"});
  expect("exploration:\n  coin: 1.5\n", {"bad.yaml:2:", "exploration.coin"});
  expect("exploration:\n  coin: yes\n", {"bad.yaml:2:", "exploration.coin"});
  expect("exploration:\n  high_updates: never\n", {"bad.yaml:2:", "exploration.high_updates", "always"});
  expect("exploration:\n  coins: 0.5\n", {"bad.yaml:2:", "exploration.coins", "unknown"});
  // validate() catches what code (not a file) sets.
  sl::LearnerConfig v;
  v.low_level.exploration = "normal";
  BOOST_CHECK_THROW(v.validate(), skillseq::ConfigError);
  v = {};
  v.exploration.coin = -0.1;
  BOOST_CHECK_THROW(v.validate(), skillseq::ConfigError);

  // task.yaml's relative_bounds: read per skill, checked like bounds.
  const std::string task = (d / "task.yaml").string();
  std::ofstream(task) << "scene: " << skillseq::world::defaultScenePath()
                      << "\nrelative_bounds:\n  put: {x: [-0.02, 0.03], y: [-0.01, 0.01]}\n";
  const skillseq::skills::TaskConfig t = skillseq::skills::TaskConfig::load(task);
  BOOST_TEST((t.relative_bounds[static_cast<std::size_t>(SkillId::kPut)].x == std::array<double, 2>{-0.02, 0.03}));
  BOOST_TEST((t.relative_bounds[static_cast<std::size_t>(SkillId::kGrasp)].x == std::array<double, 2>{-0.05, 0.05}));
  std::ofstream(task) << "scene: " << skillseq::world::defaultScenePath()
                      << "\nrelative_bounds:\n  put: {x: [0.03, -0.02]}\n";
  try {
    skillseq::skills::TaskConfig::load(task);
    BOOST_ERROR("no error for a reversed relative box");
  } catch (const skillseq::ConfigError& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("task.yaml:3:") != std::string::npos, what);
    BOOST_TEST(what.find("relative_bounds.put.x") != std::string::npos, what);
  }
  std::ofstream(task) << "scene: " << skillseq::world::defaultScenePath() << "\nrelative_bounds:\n  pul: {x: [0, 1]}\n";
  BOOST_CHECK_THROW(skillseq::skills::TaskConfig::load(task), skillseq::ConfigError);
}

BOOST_AUTO_TEST_CASE(claims_task_shifted_is_task_yaml_but_for_the_relative_boxes) {
  // data/experiments/claims/task_shifted.yaml must differ from data/task.yaml only
  // in its comments, its scene path (relative to its folder) and relative_bounds,
  // or claims/best.yaml's shifted variant would change more than the prior.
  const auto keys = [](const fs::path& p) {
    std::vector<std::string> out;
    std::istringstream in(slurp(p));
    bool in_relative = false;
    for (std::string line; std::getline(in, line);) {
      const std::string body = line.substr(0, line.find('#'));
      if (body.find_first_not_of(' ') == std::string::npos) continue;
      if (body.rfind("relative_bounds:", 0) == 0) {
        in_relative = true;
        continue;
      }
      if (in_relative && body[0] == ' ') continue;
      in_relative = false;
      if (body.rfind("scene:", 0) == 0) continue;
      out.push_back(body.substr(0, body.find_last_not_of(' ') + 1));
    }
    return out;
  };
  const fs::path data = skillseq::world::dataDir();
  const fs::path shifted = data / "experiments/claims/task_shifted.yaml";
  BOOST_TEST(keys(data / "task.yaml") == keys(shifted), boost::test_tools::per_element());
  const skillseq::skills::TaskConfig a = skillseq::skills::TaskConfig::load((data / "task.yaml").string());
  const skillseq::skills::TaskConfig b = skillseq::skills::TaskConfig::load(shifted.string());
  BOOST_TEST(a.scene.drawer.travel == b.scene.drawer.travel);
  for (sl::SkillIndex s : kAllSkills) {
    const auto& ra = a.relative_bounds[static_cast<std::size_t>(s)];
    const auto& rb = b.relative_bounds[static_cast<std::size_t>(s)];
    // Same size, shifted by a quarter of the width.
    BOOST_TEST(std::abs((rb.x[1] - rb.x[0]) - (ra.x[1] - ra.x[0])) < 1e-12);
    BOOST_TEST(std::abs((rb.x[0] - ra.x[0]) - 0.25 * (ra.x[1] - ra.x[0])) < 1e-12);
    BOOST_TEST(std::abs((rb.y[0] - ra.y[0]) - 0.25 * (ra.y[1] - ra.y[0])) < 1e-12);
  }
}

// ---------------------------------------------------------------- the grid head (low_level.grid_skills)

BOOST_AUTO_TEST_CASE(grid_cells_tile_the_box_and_their_centres_map_back) {
  constexpr int n = 15;
  for (int k = 0; k < n * n; ++k) {
    const Eigen::Vector2d c = sl::gridCentre(k, n);
    BOOST_TEST(sl::gridCell(c[0], c[1], n) == k);
    BOOST_TEST((std::abs(c[0]) < 1.0 && std::abs(c[1]) < 1.0));
  }
  BOOST_TEST(sl::gridCell(-1.0, -1.0, n) == 0);
  BOOST_TEST(sl::gridCell(1.0, 1.0, n) == n * n - 1);        // the upper edge is in the last cell
  BOOST_TEST(sl::gridCell(5.0, -3.0, n) == n - 1);           // outside: the nearest cell
  BOOST_TEST(sl::gridCell(1.0, -1.0, n) == n - 1);           // u picks the column, v the row
  BOOST_TEST(sl::gridCell(-1.0, 1.0, n) == n * (n - 1));
  BOOST_TEST(sl::gridCentre(7, n)[0] == 0.0);                // odd cells: a cell centred on 0
  BOOST_TEST(sl::gridCell(0.0, 0.0, 4) == 2 * 4 + 2);        // even: 0 is the upper half's first cell
  Eigen::VectorXd logits(4);
  logits << 0.5, 2.0, 2.0, -1.0;
  BOOST_TEST(sl::mostProbableCell(logits) == 1);             // the first of a tie
}

BOOST_AUTO_TEST_CASE(grid_cross_entropy_gradient_equals_finite_differences) {
  sl::Mlp net(6, {16, 24}, 9, sl::Activation::kTanh);
  Rng rng(8);
  net.initialize(rng);
  Eigen::MatrixXd x(6, 7);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = rng.uniform(-1, 1);
  const std::vector<int> labels{0, 8, 3, 3, 5, 1, 7};
  Eigen::VectorXd grad;
  const double loss = sl::gridLossAndGradient(net, x, labels, grad);
  BOOST_TEST(loss == sl::gridLoss(net, x, labels));
  BOOST_TEST(loss > 0.0);
  expectGradientMatchesFiniteDifferences(net, grad, [&] { return sl::gridLoss(net, x, labels); }, "grid");
  // Huge logits do not overflow the softmax.
  net.parameters() *= 200.0;
  BOOST_TEST(std::isfinite(sl::gridLossAndGradient(net, x, labels, grad)));
  BOOST_TEST(grad.allFinite());
}

BOOST_FIXTURE_TEST_CASE(a_grid_head_aims_at_one_of_two_clusters_where_regression_aims_between, ToyLowLevel) {
  // Put's successes at two spots, 60 % at u = +0.6 and 40 % at u = -0.6 of its
  // box (v = 0), from one observation: the regression fits their mean (u near
  // 0.12, a spot that succeeded never), the grid head the larger cluster.
  const sl::SkillIndex put = SkillId::kPut;
  const auto& b = spec.boundsOf(put);
  const auto at = [&](double u) { return b.x[0] + 0.5 * (u + 1.0) * (b.x[1] - b.x[0]); };
  sl::Dataset data(4);
  for (int i = 0; i < 50; ++i) {
    sl::Sample s;
    s.stage = 3;
    s.skill = put;
    s.observation = kToyObs;
    s.x = at(i % 5 < 3 ? 0.6 : -0.6);
    s.y = 0.5 * (b.y[0] + b.y[1]);
    s.episode = static_cast<std::uint64_t>(i + 1);
    data.add(s);
  }
  std::vector<std::size_t> all(data.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  lc.adam.learning_rate = 3e-3;
  lc.epochs = 60;
  sl::ParameterPolicy regression = makePolicy(lc, spec);
  lc.grid_skills = {"put"};
  sl::ParameterPolicy grid = makePolicy(lc, spec);
  BOOST_TEST(regression.numNetworks() == 1);
  BOOST_REQUIRE(grid.numNetworks() == 2);  // the shared regression network, then the grid head
  BOOST_TEST(grid.gridNetworkOf(put) == 1);
  BOOST_TEST(grid.gridNetworkOf(SkillId::kGrasp) == -1);
  BOOST_TEST(grid.network(1).outputs() == 15 * 15);
  // Before training, the regression network's weights are the ones drawn without a grid head.
  BOOST_TEST((grid.network(0).parameters() == regression.network(0).parameters()));
  Rng r1(4), r2(4);
  regression.train(data, all, r1);
  grid.train(data, all, r2);
  const double cell = 2.0 / 15;
  const double u_reg = regression.normalizeTheta(put, regression.predict(kToyObs, put)[0], 0)[0];
  const double u_grid = grid.normalizeTheta(put, grid.predict(kToyObs, put)[0], 0)[0];
  BOOST_TEST(std::abs(u_reg - 0.12) < 0.1, "regression u " << u_reg);
  BOOST_TEST(std::abs(u_grid - 0.6) <= cell, "grid u " << u_grid);
  // Other skills still regress: the grid head leaves grasp to network 0.
  BOOST_TEST((grid.outputUnits(kToyObs, SkillId::kGrasp) ==
              Eigen::Vector2d(grid.network(0).forward(grid.input(kToyObs, SkillId::kGrasp)).head<2>())));
  // Unshared: one grid network per put instance, after the four regression ones.
  lc.shared = false;
  const sl::ParameterPolicy per = makePolicy(lc, spec);
  BOOST_TEST(per.numNetworks() == 5);
  BOOST_TEST(per.gridNetworkOf(put) == 4);
}

BOOST_AUTO_TEST_CASE(grid_keys_reach_config_yaml_only_when_set_and_bad_entries_name_the_key) {
  sl::LearnerConfig c;
  BOOST_TEST(c.toYaml().find("grid_") == std::string::npos);
  c.low_level.grid_skills = {"put", "grasp"};
  c.low_level.grid_cells = 9;
  const std::string set = c.toYaml();
  BOOST_TEST(set.find("  grid_skills: [put, grasp]\n  grid_cells: 9\n") != std::string::npos);
  skillseq::ConfigMap map = skillseq::ConfigMap::fromString(set, "roundtrip");
  const sl::LearnerConfig back = sl::LearnerConfig::read(map, "/");
  map.finish();
  BOOST_TEST((back.low_level.grid_skills == std::vector<std::string>{"put", "grasp"}));
  BOOST_TEST(back.toYaml() == set);
  const auto expect = expectLearnerConfigError;
  expect("low_level:\n  grid_skills: [place]\n", {"bad.yaml:2:", "low_level.grid_skills", "place", "put"});
  expect("low_level:\n  grid_skills: [put, put]\n", {"bad.yaml:2:", "low_level.grid_skills", "twice"});
  expect("low_level:\n  grid_cells: 1\n", {"bad.yaml:2:", "low_level.grid_cells"});
  expect("low_level:\n  grid_cells: 65\n", {"bad.yaml:2:", "low_level.grid_cells"});
  sl::LearnerConfig v;
  v.low_level.grid_skills = {"lift"};
  BOOST_CHECK_THROW(v.validate(), skillseq::ConfigError);
}

BOOST_AUTO_TEST_CASE(grid_heads_survive_a_checkpoint) {
  sl::LearnerConfig c = toyConfig("traditional");
  c.low_level.grid_skills = {"put"};
  c.low_level.epsilon = 0.5;
  sl::ToyEnv env;
  sl::SkillSeqAgent agent(c, env.spec(), sl::ExplorationScheme::kTraditional, Rng(1));
  // Train on a few hand-made put successes so the grid head moves off its initial weights.
  const sl::Observation o = kToyObs;
  sl::EnvStep s;
  s.new_stage = 3;
  s.stage = 3;
  s.reward = 80;
  s.observation = o;
  const sl::SkillSeqAgent fresh = reloaded(agent, c);
  for (int i = 0; i < 3; ++i) {
    agent.beginEpisode();
    agent.observe(o, {{SkillId::kPut, 0.8, 0.3}, false, true}, s);
    agent.endEpisode(false);
  }
  BOOST_REQUIRE(agent.dataset().size() == 3u);
  BOOST_TEST((agent.lowLevel().network(1).parameters() != fresh.lowLevel().network(1).parameters()));
  const sl::SkillSeqAgent back = reloaded(agent, c);
  BOOST_REQUIRE(back.lowLevel().numNetworks() == 2);
  BOOST_TEST((back.lowLevel().network(1).parameters() == agent.lowLevel().network(1).parameters()));
  BOOST_TEST((back.lowLevel().predict(o, SkillId::kPut) == agent.lowLevel().predict(o, SkillId::kPut)));
  // A checkpoint without the grid head does not load into a config with one.
  sl::LearnerConfig plain = c;
  plain.low_level.grid_skills.clear();
  sl::SkillSeqAgent without(plain, env.spec(), sl::ExplorationScheme::kTraditional, Rng(1));
  std::stringstream ck;
  sl::CheckpointWriter w(ck);
  without.save(w);
  sl::SkillSeqAgent into(c, env.spec(), sl::ExplorationScheme::kTraditional, Rng(1));
  sl::CheckpointReader r(ck, "test");
  BOOST_CHECK_THROW(into.load(r), skillseq::Error);
}
