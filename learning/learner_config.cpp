#include "learning/learner_config.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "skills/task_config.h"
#include "world/error.h"
#include "world/scene_config.h"

namespace skillseq::learning {
namespace {

std::string resolve(const std::string& dir, const std::string& path) {
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::absolute(std::filesystem::path(dir) / p);
  return p.lexically_normal().string();
}

/// A YAML double-quoted scalar.
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

}  // namespace

std::string formatNumber(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string defaultLearnerConfigPath() { return world::dataDir() + "/experiments/learner.yaml"; }

std::string LearnerConfig::taskPath() const {
  return environment.task.empty() ? skills::defaultTaskPath() : environment.task;
}

void LearnerConfig::validate() const {
  requireThat(!method.empty(), "method", method, "must not be empty");
  requireThat(environment.kind == "task" || environment.kind == "toy", "environment.kind", environment.kind,
              "must be task or toy");
  environment.toy.validate();
  const HighLevelConfig& h = high_level;
  requireThat(h.epsilon >= 0.0 && h.epsilon <= 1.0, "high_level.epsilon", h.epsilon, "must be in [0, 1]");
  requireThat(h.learning_rate > 0.0 && h.learning_rate <= 1.0, "high_level.learning_rate", h.learning_rate,
              "must be in (0, 1]");
  requireThat(h.gamma >= 0.0 && h.gamma <= 1.0, "high_level.gamma", h.gamma, "must be in [0, 1]");
  requireThat(h.history >= 0 && h.history <= 1000, "high_level.history", h.history, "must be in [0, 1000]");
  requireThat(h.terminal == "bootstrap" || h.terminal == "zero", "high_level.terminal", h.terminal,
              "must be bootstrap or zero");
  requireThat(h.state == "skills" || h.state == "skills_outcomes", "high_level.state", h.state,
              "must be skills or skills_outcomes");
  const LowLevelConfig& l = low_level;
  requireThat(l.epsilon >= 0.0 && l.epsilon <= 1.0, "low_level.epsilon", l.epsilon, "must be in [0, 1]");
  for (int w : l.hidden) requireThat(w >= 1 && w <= 4096, "low_level.hidden", w, "entries must be in [1, 4096]");
  requireThat(l.activation == "relu" || l.activation == "tanh", "low_level.activation", l.activation,
              "must be relu or tanh");
  l.adam.validate();
  requireThat(l.batch_size >= 1 && l.batch_size <= 100000, "low_level.batch_size", l.batch_size,
              "must be in [1, 100000]");
  requireThat(l.epochs >= 0 && l.epochs <= 100000, "low_level.epochs", l.epochs, "must be in [0, 100000]");
  requireThat(l.undersample_floor >= 0 && l.undersample_floor <= 1000000, "low_level.undersample_floor",
              l.undersample_floor, "must be in [0, 1000000]");
  requireThat(l.steps_per_update >= 0 && l.steps_per_update <= 1000000, "low_level.steps_per_update",
              l.steps_per_update, "must be in [0, 1000000]");
  requireThat(l.exploration == "uniform" || l.exploration == "gaussian", "low_level.exploration", l.exploration,
              "must be uniform or gaussian");
  requireThat(l.noise > 0.0 && l.noise <= 10.0, "low_level.noise", l.noise, "must be in (0, 10]");
  requireThat(l.scarce_samples >= 0 && l.scarce_samples <= 1000000, "low_level.scarce_samples", l.scarce_samples,
              "must be in [0, 1000000]");
  requireThat(l.scarce_epsilon >= 0.0 && l.scarce_epsilon <= 1.0, "low_level.scarce_epsilon", l.scarce_epsilon,
              "must be in [0, 1]");
  requireThat(l.confirm_stages >= 0 && l.confirm_stages <= 64, "low_level.confirm_stages", l.confirm_stages,
              "must be in [0, 64]");
  requireThat(l.confirm_min >= 1 && l.confirm_min <= 1000000, "low_level.confirm_min", l.confirm_min,
              "must be in [1, 1000000]");
  requireThat(l.parameter_frame == "world" || l.parameter_frame == "object", "low_level.parameter_frame",
              l.parameter_frame, "must be world or object");
  requireThat(l.input_bounds == "workspace" || l.input_bounds == "randomization", "low_level.input_bounds",
              l.input_bounds, "must be workspace or randomization");
  requireThat(l.input == "observation" || l.input == "target" || l.input == "target_contents", "low_level.input",
              l.input, "must be observation, target or target_contents");
  for (std::size_t i = 0; i < l.grid_skills.size(); ++i) {
    const std::string& g = l.grid_skills[i];
    requireThat(g == "pull" || g == "grasp" || g == "push" || g == "put", "low_level.grid_skills", g,
                "entries must be pull, grasp, push or put");
    for (std::size_t j = 0; j < i; ++j)
      requireThat(l.grid_skills[j] != g, "low_level.grid_skills", g, "entries must not repeat");
  }
  requireThat(l.grid_cells >= 2 && l.grid_cells <= 64, "low_level.grid_cells", l.grid_cells, "must be in [2, 64]");
  requireThat(exploration.coin >= 0.0 && exploration.coin <= 1.0, "exploration.coin", exploration.coin,
              "must be in [0, 1]");
  requireThat(exploration.high_updates == "paper" || exploration.high_updates == "always",
              "exploration.high_updates", exploration.high_updates, "must be paper or always");
  requireThat(eval.episodes >= 1 && eval.episodes <= 100000, "eval.episodes", eval.episodes, "must be in [1, 100000]");
  requireThat(eval.seed_base < (1ULL << 63) - static_cast<std::uint64_t>(eval.episodes), "eval.seed_base",
              eval.seed_base, "must be below 2^63 - eval.episodes (training seeds use bit 63)");
  ppo.validate();
  requireThat(checkpoint_every >= 1 && checkpoint_every <= 1000000, "checkpoint.every", checkpoint_every,
              "must be in [1, 1000000]");
  requireThat(progress_every >= 1 && progress_every <= 1000000, "progress.every", progress_every,
              "must be in [1, 1000000]");
}

LearnerConfig LearnerConfig::read(ConfigMap& top, const std::string& dir, const std::vector<std::string>& methods) {
  LearnerConfig c;
  if (methods.empty()) top.read("method", c.method);
  else top.readChoice("method", c.method, methods);

  ConfigMap env = top.section("environment");
  env.readChoice("kind", c.environment.kind, {"task", "toy"});
  env.read("task", c.environment.task);
  // A file relative to this config, else a shipped task's name (`skillseq tasks`).
  if (!c.environment.task.empty()) c.environment.task = skills::taskPathFrom(resolve(dir, "."), c.environment.task);
  if (c.environment.kind == "task" && !c.environment.task.empty() && !std::filesystem::is_regular_file(c.environment.task))
    env.fail("task", "no such task file or shipped task '" + c.environment.task + "'");
  ConfigMap toy = env.section("toy");
  c.environment.toy = ToyConfig::read(toy);

  ConfigMap h = top.section("high_level");
  h.read("epsilon", c.high_level.epsilon, 0.0, 1.0);
  h.read("learning_rate", c.high_level.learning_rate, 1e-12, 1.0);
  h.read("gamma", c.high_level.gamma, 0.0, 1.0);
  h.read("history", c.high_level.history, 0, 1000);
  h.readChoice("terminal", c.high_level.terminal, {"bootstrap", "zero"});
  h.readChoice("state", c.high_level.state, {"skills", "skills_outcomes"});

  ConfigMap l = top.section("low_level");
  l.read("epsilon", c.low_level.epsilon, 0.0, 1.0);
  if (l.has("hidden")) {
    std::vector<double> widths;
    l.read("hidden", widths);
    c.low_level.hidden.clear();
    for (double w : widths) {
      if (w != std::floor(w) || w < 1 || w > 4096) l.fail("hidden", "expected a list of integers in [1, 4096]");
      c.low_level.hidden.push_back(static_cast<int>(w));
    }
  }
  l.readChoice("activation", c.low_level.activation, {"relu", "tanh"});
  l.read("shared", c.low_level.shared);
  ConfigMap adam = l.section("adam");
  adam.read("learning_rate", c.low_level.adam.learning_rate, 1e-12, 1.0);
  adam.read("beta1", c.low_level.adam.beta1, 0.0, 0.999999999);
  adam.read("beta2", c.low_level.adam.beta2, 0.0, 0.999999999);
  adam.read("epsilon", c.low_level.adam.epsilon, 1e-300, 1.0);
  l.read("batch_size", c.low_level.batch_size, 1, 100000);
  l.read("epochs", c.low_level.epochs, 0, 100000);
  l.read("undersample", c.low_level.undersample);
  l.read("undersample_floor", c.low_level.undersample_floor, 0, 1000000);
  l.read("steps_per_update", c.low_level.steps_per_update, 0, 1000000);
  l.readChoice("exploration", c.low_level.exploration, {"uniform", "gaussian"});
  l.read("noise", c.low_level.noise, 1e-12, 10.0);
  l.read("scarce_samples", c.low_level.scarce_samples, 0, 1000000);
  l.read("scarce_epsilon", c.low_level.scarce_epsilon, 0.0, 1.0);
  l.read("confirm_stages", c.low_level.confirm_stages, 0, 64);
  l.read("confirm_min", c.low_level.confirm_min, 1, 1000000);
  l.readChoice("parameter_frame", c.low_level.parameter_frame, {"world", "object"});
  l.readChoice("input_bounds", c.low_level.input_bounds, {"workspace", "randomization"});
  l.readChoice("input", c.low_level.input, {"observation", "target", "target_contents"});
  l.read("grid_skills", c.low_level.grid_skills);
  for (std::size_t i = 0; i < c.low_level.grid_skills.size(); ++i) {
    const std::string& g = c.low_level.grid_skills[i];
    if (g != "pull" && g != "grasp" && g != "push" && g != "put")
      l.fail("grid_skills", "unknown skill '" + g + "'; expected a list of pull, grasp, push, put");
    for (std::size_t j = 0; j < i; ++j)
      if (c.low_level.grid_skills[j] == g) l.fail("grid_skills", "'" + g + "' listed twice");
  }
  l.read("grid_cells", c.low_level.grid_cells, 2, 64);

  ConfigMap x = top.section("exploration");
  x.read("coin", c.exploration.coin, 0.0, 1.0);
  x.readChoice("high_updates", c.exploration.high_updates, {"paper", "always"});

  ConfigMap e = top.section("eval");
  e.read("every", c.eval.every);
  e.read("episodes", c.eval.episodes, 1, 100000);
  e.read("seed_base", c.eval.seed_base);
  if (c.eval.seed_base >= (1ULL << 63) - static_cast<std::uint64_t>(c.eval.episodes))
    e.fail("seed_base", "must be below 2^63 - eval.episodes (training scene seeds have bit 63 set)");

  ConfigMap p = top.section("ppo");
  PpoConfig& pc = c.ppo;
  p.read("rollout_steps", pc.rollout_steps, 1, 1000000);
  p.read("minibatch_size", pc.minibatch_size, 1, 1000000);
  p.read("epochs", pc.epochs, 1, 1000);
  p.read("gamma", pc.gamma, 0.0, 1.0);
  p.read("gae_lambda", pc.gae_lambda, 0.0, 1.0);
  p.read("clip", pc.clip, 1e-12, 1.0);
  p.read("entropy_coef", pc.entropy_coef, 0.0, 1e6);
  p.read("value_coef", pc.value_coef, 0.0, 1e6);
  p.read("max_grad_norm", pc.max_grad_norm, 1e-12, 1e12);
  p.read("normalize_advantages", pc.normalize_advantages);
  p.read("normalize_observations", pc.normalize_observations);
  p.read("clip_observations", pc.clip_observations, 1e-12, 1e12);
  p.read("normalize_rewards", pc.normalize_rewards);
  p.read("clip_rewards", pc.clip_rewards, 1e-12, 1e12);
  p.read("log_std_init", pc.log_std_init, -10.0, 2.0);
  if (p.has("hidden")) {
    std::vector<double> widths;
    p.read("hidden", widths);
    pc.hidden.clear();
    for (double w : widths) {
      if (w != std::floor(w) || w < 1 || w > 4096) p.fail("hidden", "expected a list of integers in [1, 4096]");
      pc.hidden.push_back(static_cast<int>(w));
    }
    if (pc.hidden.empty()) p.fail("hidden", "expected at least one layer");
  }
  p.readChoice("activation", pc.activation, {"relu", "tanh"});
  ConfigMap pa = p.section("adam");
  pa.read("learning_rate", pc.adam.learning_rate, 1e-12, 1.0);
  pa.read("beta1", pc.adam.beta1, 0.0, 0.999999999);
  pa.read("beta2", pc.adam.beta2, 0.0, 0.999999999);
  pa.read("epsilon", pc.adam.epsilon, 1e-300, 1.0);
  p.read("schema_learning_rate", pc.schema_learning_rate, 1e-12, 1.0);

  ConfigMap ck = top.section("checkpoint");
  ck.read("every", c.checkpoint_every, 1, 1000000);
  ConfigMap pr = top.section("progress");
  pr.read("every", c.progress_every, 1, 1000000);
  c.validate();
  return c;
}

LearnerConfig LearnerConfig::load(const std::string& path, const std::vector<std::string>& methods) {
  ConfigMap map = ConfigMap::loadFile(path);
  LearnerConfig c = read(map, std::filesystem::path(path).parent_path().string(), methods);
  map.finish();
  c.source = path;
  return c;
}

std::string LearnerConfig::toYaml() const {
  std::ostringstream o;
  const auto num = [](double v) { return formatNumber(v); };
  const auto flag = [](bool b) { return b ? "true" : "false"; };
  o << "method: " << method << "\n";
  o << "environment:\n";
  o << "  kind: " << environment.kind << "\n";
  o << "  task: " << quote(environment.kind == "task" ? taskPath() : environment.task) << "\n";
  o << "  toy:\n";
  o << "    tolerance: " << num(environment.toy.tolerance) << "\n";
  o << "    travel: " << num(environment.toy.travel) << "\n";
  o << "    max_steps: " << environment.toy.max_steps << "\n";
  o << "    rewards:\n";
  const auto& r = environment.toy.rewards;
  o << "      stage: [" << num(r.stage[0]) << ", " << num(r.stage[1]) << ", " << num(r.stage[2]) << ", "
    << num(r.stage[3]) << "]\n";
  o << "      invalid: " << num(r.invalid) << "\n";
  o << "      collision: " << num(r.collision) << "\n";
  o << "high_level:\n";
  o << "  epsilon: " << num(high_level.epsilon) << "\n";
  o << "  learning_rate: " << num(high_level.learning_rate) << "\n";
  o << "  gamma: " << num(high_level.gamma) << "\n";
  o << "  history: " << high_level.history << "\n";
  o << "  terminal: " << high_level.terminal << "\n";
  o << "  state: " << high_level.state << "\n";
  o << "low_level:\n";
  o << "  epsilon: " << num(low_level.epsilon) << "\n";
  o << "  hidden: [";
  for (std::size_t i = 0; i < low_level.hidden.size(); ++i) o << (i ? ", " : "") << low_level.hidden[i];
  o << "]\n";
  o << "  activation: " << low_level.activation << "\n";
  o << "  shared: " << flag(low_level.shared) << "\n";
  o << "  adam:\n";
  o << "    learning_rate: " << num(low_level.adam.learning_rate) << "\n";
  o << "    beta1: " << num(low_level.adam.beta1) << "\n";
  o << "    beta2: " << num(low_level.adam.beta2) << "\n";
  o << "    epsilon: " << num(low_level.adam.epsilon) << "\n";
  o << "  batch_size: " << low_level.batch_size << "\n";
  o << "  epochs: " << low_level.epochs << "\n";
  o << "  undersample: " << flag(low_level.undersample) << "\n";
  o << "  undersample_floor: " << low_level.undersample_floor << "\n";
  o << "  steps_per_update: " << low_level.steps_per_update << "\n";
  o << "  exploration: " << low_level.exploration << "\n";
  o << "  noise: " << num(low_level.noise) << "\n";
  o << "  parameter_frame: " << low_level.parameter_frame << "\n";
  o << "  input_bounds: " << low_level.input_bounds << "\n";
  // Written only when set, so that every run made before the key existed keeps
  // its config.yaml byte for byte (committed studies, docs/results/quick).
  if (low_level.input != "observation") o << "  input: " << low_level.input << "\n";
  if (low_level.scarce_samples > 0)
    o << "  scarce_samples: " << low_level.scarce_samples << "\n  scarce_epsilon: " << num(low_level.scarce_epsilon) << "\n";
  if (low_level.confirm_stages > 0)
    o << "  confirm_stages: " << low_level.confirm_stages << "\n  confirm_min: " << low_level.confirm_min << "\n";
  if (!low_level.grid_skills.empty()) {
    o << "  grid_skills: [";
    for (std::size_t i = 0; i < low_level.grid_skills.size(); ++i) o << (i ? ", " : "") << low_level.grid_skills[i];
    o << "]\n  grid_cells: " << low_level.grid_cells << "\n";
  }
  o << "exploration:\n";
  o << "  coin: " << num(exploration.coin) << "\n";
  o << "  high_updates: " << exploration.high_updates << "\n";
  o << "eval:\n";
  o << "  every: " << eval.every << "\n";
  o << "  episodes: " << eval.episodes << "\n";
  o << "  seed_base: " << eval.seed_base << "\n";
  const PpoConfig& pc = ppo;
  o << "ppo:\n";
  o << "  rollout_steps: " << pc.rollout_steps << "\n";
  o << "  minibatch_size: " << pc.minibatch_size << "\n";
  o << "  epochs: " << pc.epochs << "\n";
  o << "  gamma: " << num(pc.gamma) << "\n";
  o << "  gae_lambda: " << num(pc.gae_lambda) << "\n";
  o << "  clip: " << num(pc.clip) << "\n";
  o << "  entropy_coef: " << num(pc.entropy_coef) << "\n";
  o << "  value_coef: " << num(pc.value_coef) << "\n";
  o << "  max_grad_norm: " << num(pc.max_grad_norm) << "\n";
  o << "  normalize_advantages: " << flag(pc.normalize_advantages) << "\n";
  o << "  normalize_observations: " << flag(pc.normalize_observations) << "\n";
  o << "  clip_observations: " << num(pc.clip_observations) << "\n";
  o << "  normalize_rewards: " << flag(pc.normalize_rewards) << "\n";
  o << "  clip_rewards: " << num(pc.clip_rewards) << "\n";
  o << "  log_std_init: " << num(pc.log_std_init) << "\n";
  o << "  hidden: [";
  for (std::size_t i = 0; i < pc.hidden.size(); ++i) o << (i ? ", " : "") << pc.hidden[i];
  o << "]\n";
  o << "  activation: " << pc.activation << "\n";
  o << "  adam:\n";
  o << "    learning_rate: " << num(pc.adam.learning_rate) << "\n";
  o << "    beta1: " << num(pc.adam.beta1) << "\n";
  o << "    beta2: " << num(pc.adam.beta2) << "\n";
  o << "    epsilon: " << num(pc.adam.epsilon) << "\n";
  o << "  schema_learning_rate: " << num(pc.schema_learning_rate) << "\n";
  o << "checkpoint:\n";
  o << "  every: " << checkpoint_every << "\n";
  o << "progress:\n";
  o << "  every: " << progress_every << "\n";
  return o.str();
}

}  // namespace skillseq::learning
