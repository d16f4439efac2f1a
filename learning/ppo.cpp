#include "learning/ppo.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "world/error.h"

namespace skillseq::learning {
namespace {

constexpr double kLog2Pi = 1.8378770664093453;  // log(2 pi)
/// Entropy of a unit-variance normal: 0.5 log(2 pi e).
constexpr double kNormalEntropy = 0.5 * (kLog2Pi + 1.0);

Eigen::VectorXd logSoftmax(const Eigen::VectorXd& z) {
  const double m = z.maxCoeff();
  const double lse = m + std::log((z.array() - m).exp().sum());
  return (z.array() - lse).matrix();
}

int argmax(const Eigen::VectorXd& z) {
  int best = 0;
  for (int k = 1; k < z.size(); ++k)
    if (z[k] > z[best]) best = k;
  return best;
}

std::string sampleKey(int stage_index) { return "samples_" + std::to_string(stage_index + 1); }

class HybridGreedyPolicy final : public Policy {
 public:
  explicit HybridGreedyPolicy(const HybridPpoAgent& agent) : agent_(agent) {}
  void beginEpisode() override { t_ = 0; }
  Action act(const Observation& obs, Rng&) override { return agent_.greedyAction(obs, t_); }
  void observe(const Action&, const EnvStep&) override { ++t_; }

 private:
  const HybridPpoAgent& agent_;
  int t_{0};
};

}  // namespace

void PpoConfig::validate() const {
  requireThat(rollout_steps >= 1 && rollout_steps <= 1000000, "ppo.rollout_steps", rollout_steps,
              "must be in [1, 1000000]");
  requireThat(minibatch_size >= 1 && minibatch_size <= 1000000, "ppo.minibatch_size", minibatch_size,
              "must be in [1, 1000000]");
  requireThat(epochs >= 1 && epochs <= 1000, "ppo.epochs", epochs, "must be in [1, 1000]");
  requireThat(gamma >= 0.0 && gamma <= 1.0, "ppo.gamma", gamma, "must be in [0, 1]");
  requireThat(gae_lambda >= 0.0 && gae_lambda <= 1.0, "ppo.gae_lambda", gae_lambda, "must be in [0, 1]");
  requireThat(clip > 0.0 && clip <= 1.0, "ppo.clip", clip, "must be in (0, 1]");
  requireThat(entropy_coef >= 0.0, "ppo.entropy_coef", entropy_coef, "must be >= 0");
  requireThat(value_coef >= 0.0, "ppo.value_coef", value_coef, "must be >= 0");
  requireThat(max_grad_norm > 0.0, "ppo.max_grad_norm", max_grad_norm, "must be > 0");
  requireThat(clip_observations > 0.0, "ppo.clip_observations", clip_observations, "must be > 0");
  requireThat(clip_rewards > 0.0, "ppo.clip_rewards", clip_rewards, "must be > 0");
  requireThat(log_std_init >= -10.0 && log_std_init <= 2.0, "ppo.log_std_init", log_std_init, "must be in [-10, 2]");
  requireThat(!hidden.empty(), "ppo.hidden", hidden.size(), "must not be empty");
  for (int w : hidden) requireThat(w >= 1 && w <= 4096, "ppo.hidden", w, "entries must be in [1, 4096]");
  requireThat(activation == "relu" || activation == "tanh", "ppo.activation", activation, "must be relu or tanh");
  requireThat(adam.learning_rate > 0.0 && adam.learning_rate <= 1.0, "ppo.adam.learning_rate", adam.learning_rate,
              "must be in (0, 1]");
  requireThat(adam.beta1 >= 0.0 && adam.beta1 < 1.0, "ppo.adam.beta1", adam.beta1, "must be in [0, 1)");
  requireThat(adam.beta2 >= 0.0 && adam.beta2 < 1.0, "ppo.adam.beta2", adam.beta2, "must be in [0, 1)");
  requireThat(adam.epsilon > 0.0, "ppo.adam.epsilon", adam.epsilon, "must be > 0");
  requireThat(schema_learning_rate > 0.0 && schema_learning_rate <= 1.0, "ppo.schema_learning_rate",
              schema_learning_rate, "must be in (0, 1]");
}

// ------------------------------------------------------------------ RunningMeanStd

void RunningMeanStd::update(const Eigen::VectorXd& x) {
  const Eigen::VectorXd delta = x - mean;
  const double total = count + 1.0;
  mean += delta / total;
  const Eigen::VectorXd m2 = var * count + delta.cwiseProduct(delta) * (count / total);
  var = m2 / total;
  count = total;
}

// ------------------------------------------------------------------ model

HybridPolicyModel::HybridPolicyModel(int observation_size, int num_skills, const PpoConfig& config, int schema_steps)
    : schema_steps_(schema_steps), num_skills_(num_skills) {
  const int outputs = (schema_steps > 0 ? 0 : num_skills) + 2 * num_skills + 1;
  net_ = Mlp(observation_size, config.hidden, outputs, activationFromString(config.activation));
  log_std_ = Eigen::VectorXd::Constant(2 * num_skills, config.log_std_init);
  schema_ = Eigen::MatrixXd::Zero(num_skills, std::max(schema_steps, 0));
}

void HybridPolicyModel::initialize(Rng& rng) {
  net_.initialize(rng);
  const int last = net_.numLayers() - 1;
  const int rows = net_.outputs();
  const int cols = net_.layerSizes()[static_cast<std::size_t>(last)];
  Eigen::Map<Eigen::MatrixXd> w(net_.parameters().data() + net_.layerOffset(last), rows, cols);
  for (int r = 0; r < valueRow(); ++r) w.row(r) *= 0.01;
  schema_.setZero();
}

HybridPolicyModel::Heads HybridPolicyModel::headsFromOutput(const Eigen::VectorXd& out, int t) const {
  Heads h;
  if (isSchema()) h.logits = schema_.col(schemaColumn(t));
  else h.logits = out.head(num_skills_);
  h.mean.resize(2, num_skills_);
  for (int k = 0; k < num_skills_; ++k) {
    h.mean(0, k) = out[meanRow(k)];
    h.mean(1, k) = out[meanRow(k) + 1];
  }
  h.value = out[valueRow()];
  return h;
}

HybridPolicyModel::Heads HybridPolicyModel::heads(const Eigen::VectorXd& obs, int t) const {
  return headsFromOutput(net_.forward(obs), t);
}

Eigen::Index HybridPolicyModel::numParameters() const { return net_.numParameters() + log_std_.size() + schema_.size(); }

Eigen::VectorXd HybridPolicyModel::flatParameters() const {
  Eigen::VectorXd p(numParameters());
  p << net_.parameters(), log_std_, schema_.reshaped();
  return p;
}

void HybridPolicyModel::setFlatParameters(const Eigen::VectorXd& p) {
  SKILLSEQ_DEMAND(p.size() == numParameters());
  const Eigen::Index n = net_.numParameters();
  net_.parameters() = p.head(n);
  log_std_ = p.segment(n, log_std_.size());
  schema_.reshaped() = p.tail(schema_.size());
}

// ------------------------------------------------------------------ loss

double hybridLogProb(const HybridPolicyModel::Heads& h, const Eigen::VectorXd& log_std, int skill,
                     const Eigen::Vector2d& u) {
  double lp = logSoftmax(h.logits)[skill];
  for (int j = 0; j < 2; ++j) {
    const double ls = log_std[2 * skill + j];
    const double d = (u[j] - h.mean(j, skill)) / std::exp(ls);
    lp += -0.5 * d * d - ls - 0.5 * kLog2Pi;
  }
  return lp;
}

PpoLoss ppoLoss(const HybridPolicyModel& model, const PpoConfig& c, const PpoBatch& b, Eigen::VectorXd* grad) {
  const Eigen::Index n = b.obs.cols();
  SKILLSEQ_DEMAND(n > 0 && static_cast<Eigen::Index>(b.skill.size()) == n && static_cast<Eigen::Index>(b.t.size()) == n &&
                  b.u.cols() == n && b.old_logp.size() == n && b.advantages.size() == n && b.returns.size() == n);
  const Eigen::MatrixXd out = model.net().forward(b.obs);
  const Eigen::VectorXd& log_std = model.logStd();
  Eigen::MatrixXd d_out = Eigen::MatrixXd::Zero(out.rows(), n);
  Eigen::VectorXd d_log_std = Eigen::VectorXd::Zero(log_std.size());
  const int skills = model.numSkills();
  Eigen::MatrixXd d_schema = Eigen::MatrixXd::Zero(skills, model.schemaLogits().cols());
  // Entropy of each skill's Gaussian (state-independent).
  Eigen::VectorXd h_gauss(skills);
  for (int k = 0; k < skills; ++k) h_gauss[k] = log_std[2 * k] + log_std[2 * k + 1] + 2.0 * kNormalEntropy;

  PpoLoss L;
  const double inv_n = 1.0 / static_cast<double>(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const HybridPolicyModel::Heads h = model.headsFromOutput(out.col(i), b.t[static_cast<std::size_t>(i)]);
    const int k = b.skill[static_cast<std::size_t>(i)];
    const Eigen::VectorXd logp_cat = logSoftmax(h.logits);
    const Eigen::VectorXd p = logp_cat.array().exp();
    double logp = logp_cat[k];
    Eigen::Vector2d z, sigma;
    for (int j = 0; j < 2; ++j) {
      const double ls = log_std[2 * k + j];
      sigma[j] = std::exp(ls);
      z[j] = (b.u(j, i) - h.mean(j, k)) / sigma[j];
      logp += -0.5 * z[j] * z[j] - ls - 0.5 * kLog2Pi;
    }
    const double log_ratio = logp - b.old_logp[i];
    const double ratio = std::exp(log_ratio);
    const double a = b.advantages[i];
    const double s1 = ratio * a;
    const double s2 = std::clamp(ratio, 1.0 - c.clip, 1.0 + c.clip) * a;
    const double pg = -std::min(s1, s2);
    const double d_logp = s1 <= s2 ? -a * ratio : 0.0;  // the clipped branch has no gradient

    const double h_cat = -p.dot(logp_cat);
    const double h_mix = p.dot(h_gauss);
    const double entropy = h_cat + h_mix;
    const double v_err = h.value - b.returns[i];
    const double vl = 0.5 * v_err * v_err;

    L.policy += pg * inv_n;
    L.entropy += entropy * inv_n;
    L.value += vl * inv_n;
    L.approx_kl += ((ratio - 1.0) - log_ratio) * inv_n;
    L.clip_fraction += (std::abs(ratio - 1.0) > c.clip ? 1.0 : 0.0) * inv_n;

    // d/dlogits of log p_k: onehot - p; of H_cat: -p (logp + H_cat); of sum p H: p (H - h_mix).
    Eigen::VectorXd d_logits(skills);
    for (int m = 0; m < skills; ++m) {
      const double dlp = (m == k ? 1.0 : 0.0) - p[m];
      const double dh = -p[m] * (logp_cat[m] + h_cat) + p[m] * (h_gauss[m] - h_mix);
      d_logits[m] = (d_logp * dlp - c.entropy_coef * dh) * inv_n;
    }
    if (model.isSchema()) d_schema.col(model.schemaColumn(b.t[static_cast<std::size_t>(i)])) += d_logits;
    else d_out.col(i).head(skills) = d_logits;
    for (int j = 0; j < 2; ++j) {
      d_out(model.meanRow(k) + j, i) = d_logp * z[j] / sigma[j] * inv_n;
      d_log_std[2 * k + j] += d_logp * (z[j] * z[j] - 1.0) * inv_n;
    }
    for (int m = 0; m < skills; ++m) {
      d_log_std[2 * m] -= c.entropy_coef * p[m] * inv_n;
      d_log_std[2 * m + 1] -= c.entropy_coef * p[m] * inv_n;
    }
    d_out(model.valueRow(), i) = c.value_coef * v_err * inv_n;
  }
  L.total = L.policy - c.entropy_coef * L.entropy + c.value_coef * L.value;
  if (grad) {
    Eigen::VectorXd g_net;
    model.net().backward(b.obs, d_out, g_net);
    grad->resize(model.numParameters());
    *grad << g_net, d_log_std, d_schema.reshaped();
  }
  return L;
}

void computeGae(const std::vector<double>& rewards, const std::vector<double>& values, const std::vector<bool>& done,
                double last_value, double gamma, double lambda, std::vector<double>& advantages,
                std::vector<double>& returns) {
  const std::size_t n = rewards.size();
  SKILLSEQ_DEMAND(values.size() == n && done.size() == n);
  advantages.assign(n, 0.0);
  returns.assign(n, 0.0);
  double gae = 0.0;
  for (std::size_t i = n; i-- > 0;) {
    const double next_value = i + 1 == n ? last_value : values[i + 1];
    const double not_done = done[i] ? 0.0 : 1.0;
    const double delta = rewards[i] + gamma * next_value * not_done - values[i];
    gae = delta + gamma * lambda * not_done * gae;
    advantages[i] = gae;
    returns[i] = gae + values[i];
  }
}

// ------------------------------------------------------------------ agent

HybridPpoAgent::HybridPpoAgent(const LearnerConfig& config, const EnvSpec& spec, bool schema, Rng rng)
    : config_(config),
      ppo_(config.ppo),
      spec_(spec),
      method_(schema ? "schema" : "ppo"),
      sample_(rng.fork("sample")),
      shuffle_(rng.fork("shuffle")),
      model_(spec.observation_size, spec.num_skills, config.ppo, schema ? spec.max_steps : 0),
      obs_rms_(spec.observation_size),
      ret_rms_(1),
      counts_(static_cast<std::size_t>(spec.num_stages), 0) {
  ppo_.validate();
  Rng init = rng.fork("init");
  model_.initialize(init);
  const Eigen::Index table = model_.schemaLogits().size();
  adam_ = Adam(ppo_.adam, model_.numParameters() - table);
  AdamConfig schema_adam = ppo_.adam;
  schema_adam.learning_rate = ppo_.schema_learning_rate;
  schema_adam_ = Adam(schema_adam, table);
}

std::string HybridPpoAgent::beginEpisode() {
  t_ = 0;
  running_return_ = 0.0;
  return "both";  // a stochastic policy: both levels sample
}

Eigen::VectorXd HybridPpoAgent::normalize(const Observation& obs) const {
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(obs.data(), static_cast<Eigen::Index>(obs.size()));
  if (!ppo_.normalize_observations) return x;
  const double c = ppo_.clip_observations;
  return ((x - obs_rms_.mean).array() / (obs_rms_.var.array() + 1e-8).sqrt()).cwiseMax(-c).cwiseMin(c).matrix();
}

std::array<double, 2> HybridPpoAgent::toEnv(SkillIndex skill, double ux, double uy) const {
  const ParamBounds& b = spec_.boundsOf(skill);
  const auto map = [](double u, const std::array<double, 2>& r) {
    return r[0] + (std::clamp(u, -1.0, 1.0) + 1.0) * 0.5 * (r[1] - r[0]);
  };
  return {map(ux, b.x), map(uy, b.y)};
}

Action HybridPpoAgent::greedyAction(const Observation& obs, int t) const {
  const HybridPolicyModel::Heads h = model_.heads(normalize(obs), t);
  const int k = argmax(h.logits);
  const auto xy = toEnv(k, h.mean(0, k), h.mean(1, k));
  return {k, xy[0], xy[1]};
}

Decision HybridPpoAgent::act(const Observation& obs) {
  SKILLSEQ_DEMAND(static_cast<int>(obs.size()) == spec_.observation_size);
  if (ppo_.normalize_observations)
    obs_rms_.update(Eigen::Map<const Eigen::VectorXd>(obs.data(), static_cast<Eigen::Index>(obs.size())));
  Sample s;
  s.obs = normalize(obs);
  s.t = t_;
  const HybridPolicyModel::Heads h = model_.heads(s.obs, t_);
  const Eigen::VectorXd p = logSoftmax(h.logits).array().exp();
  const double coin = sample_.uniform01();
  double acc = 0.0;
  s.skill = spec_.num_skills - 1;
  for (int k = 0; k < spec_.num_skills; ++k) {
    acc += p[k];
    if (coin < acc) {
      s.skill = k;
      break;
    }
  }
  for (int j = 0; j < 2; ++j)
    s.u[j] = h.mean(j, s.skill) + std::exp(model_.logStd()[2 * s.skill + j]) * sample_.normal();
  s.logp = hybridLogProb(h, model_.logStd(), s.skill, s.u);
  s.value = h.value;
  pending_ = s;
  const auto xy = toEnv(s.skill, s.u[0], s.u[1]);
  Decision d;
  d.action = {s.skill, xy[0], xy[1]};
  d.skill_explored = s.skill != argmax(h.logits);
  d.params_explored = true;
  return d;
}

void HybridPpoAgent::observe(const Observation&, const Decision&, const EnvStep& step) {
  if (step.reward > 0.0 && step.new_stage > 0) ++counts_[static_cast<std::size_t>(step.new_stage - 1)];
  Sample s = pending_;
  s.reward = step.reward;
  if (ppo_.normalize_rewards) {
    running_return_ = running_return_ * ppo_.gamma + step.reward;
    ret_rms_.update(Eigen::VectorXd::Constant(1, running_return_));
    const double c = ppo_.clip_rewards;
    s.reward = std::clamp(step.reward / std::sqrt(ret_rms_.var[0] + 1e-8), -c, c);
  }
  s.done = step.done;
  buffer_.push_back(std::move(s));
  ++t_;
  if (static_cast<int>(buffer_.size()) >= ppo_.rollout_steps) {
    const double last_value = step.done ? 0.0 : model_.heads(normalize(step.observation), t_).value;
    update(last_value);
  }
}

void HybridPpoAgent::endEpisode(bool) {
  t_ = 0;
  running_return_ = 0.0;
}

void HybridPpoAgent::update(double last_value) {
  const std::size_t n = buffer_.size();
  std::vector<double> rewards(n), values(n), adv, ret;
  std::vector<bool> done(n);
  for (std::size_t i = 0; i < n; ++i) {
    rewards[i] = buffer_[i].reward;
    values[i] = buffer_[i].value;
    done[i] = buffer_[i].done;
  }
  computeGae(rewards, values, done, last_value, ppo_.gamma, ppo_.gae_lambda, adv, ret);

  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const std::size_t mb = static_cast<std::size_t>(ppo_.minibatch_size);
  const int obs_size = spec_.observation_size;
  const Eigen::Index table = model_.schemaLogits().size();
  const Eigen::Index body = model_.numParameters() - table;
  Eigen::VectorXd params = model_.flatParameters();
  Eigen::VectorXd head = params.head(body), logits = params.tail(table);
  Eigen::VectorXd grad;
  for (int epoch = 0; epoch < ppo_.epochs; ++epoch) {
    for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[shuffle_.below(i)]);  // Fisher-Yates
    for (std::size_t start = 0; start < n; start += mb) {
      const std::size_t m = std::min(mb, n - start);
      PpoBatch b;
      b.obs.resize(obs_size, static_cast<Eigen::Index>(m));
      b.u.resize(2, static_cast<Eigen::Index>(m));
      b.old_logp.resize(static_cast<Eigen::Index>(m));
      b.advantages.resize(static_cast<Eigen::Index>(m));
      b.returns.resize(static_cast<Eigen::Index>(m));
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t idx = order[start + j];
        const Sample& s = buffer_[idx];
        const auto c = static_cast<Eigen::Index>(j);
        b.obs.col(c) = s.obs;
        b.u.col(c) = s.u;
        b.skill.push_back(s.skill);
        b.t.push_back(s.t);
        b.old_logp[c] = s.logp;
        b.advantages[c] = adv[idx];
        b.returns[c] = ret[idx];
      }
      if (ppo_.normalize_advantages && m > 1) {
        const double mean = b.advantages.mean();
        const double sd = std::sqrt((b.advantages.array() - mean).square().sum() / static_cast<double>(m - 1));
        b.advantages = ((b.advantages.array() - mean) / (sd + 1e-8)).matrix();
      }
      last_loss_ = ppoLoss(model_, ppo_, b, &grad);
      const double norm = grad.norm();
      if (norm > ppo_.max_grad_norm) grad *= ppo_.max_grad_norm / (norm + 1e-6);
      adam_.step(head, grad.head(body));
      if (table > 0) schema_adam_.step(logits, grad.tail(table));
      params << head, logits;
      model_.setFlatParameters(params);
    }
  }
  buffer_.clear();
  ++updates_;
}

std::unique_ptr<Policy> HybridPpoAgent::greedyPolicy() const { return std::make_unique<HybridGreedyPolicy>(*this); }

std::optional<std::array<double, 2>> HybridPpoAgent::parameters(const Observation& obs, SkillIndex skill) const {
  const HybridPolicyModel::Heads h = model_.heads(normalize(obs), 0);
  return toEnv(skill, h.mean(0, skill), h.mean(1, skill));
}

void HybridPpoAgent::describe(std::ostream& out) const {
  out << "agent: " << method_
      << (model_.isSchema() ? " (task schema, Chitnis et al. 2020: state-independent skill logits per time step, "
                              "state-dependent (x, y) policy, trained by PPO)\n"
                            : " (H-PPO: categorical skill head and per-skill Gaussian (x, y) heads on one trunk)\n");
  out << "network: " << model_.net().inputs();
  for (std::size_t l = 1; l < model_.net().layerSizes().size(); ++l) out << '-' << model_.net().layerSizes()[l];
  out << " (" << toString(model_.net().activation()) << "), " << model_.numParameters() << " parameters\n";
  out << "updates: " << updates_ << " (rollout " << ppo_.rollout_steps << " steps, buffered " << buffer_.size()
      << "); last loss " << last_loss_.total << " (policy " << last_loss_.policy << ", value " << last_loss_.value
      << ", entropy " << last_loss_.entropy << ", approx_kl " << last_loss_.approx_kl << ", clip fraction "
      << last_loss_.clip_fraction << ")\n";
  out << "log std (x, y) per skill:";
  for (int k = 0; k < spec_.num_skills; ++k)
    out << ' ' << spec_.skillName(k) << " (" << model_.logStd()[2 * k] << ", " << model_.logStd()[2 * k + 1] << ")";
  out << "\n";
  if (model_.isSchema()) {
    out << "schema (time step: greedy skill, probabilities";
    for (const std::string& name : spec_.skill_names) out << ' ' << name;
    out << "):\n";
    for (int t = 0; t < model_.schemaSteps(); ++t) {
      const Eigen::VectorXd z = model_.schemaLogits().col(t);
      const Eigen::VectorXd p = logSoftmax(z).array().exp();
      out << "  " << t << ": " << spec_.skillName(argmax(z)) << " ";
      for (Eigen::Index k = 0; k < p.size(); ++k) out << ' ' << p[k];
      out << "\n";
    }
  }
  out << "positive samples per stage:";
  for (std::uint64_t c : counts_) out << ' ' << c;
  out << "\n";
}

void HybridPpoAgent::save(CheckpointWriter& w) const {
  w.token("agent", method_);
  w.u64("rng_sample", sample_.state());
  w.u64("rng_shuffle", shuffle_.state());
  w.u64("updates", updates_);
  for (std::size_t s = 0; s < counts_.size(); ++s) w.u64(sampleKey(static_cast<int>(s)), counts_[s]);
  w.vec("parameters", model_.flatParameters());
  w.vec("adam_m", adam_.firstMoment());
  w.vec("adam_v", adam_.secondMoment());
  w.u64("adam_t", adam_.steps());
  w.vec("schema_adam_m", schema_adam_.firstMoment());
  w.vec("schema_adam_v", schema_adam_.secondMoment());
  w.u64("schema_adam_t", schema_adam_.steps());
  w.vec("obs_mean", obs_rms_.mean);
  w.vec("obs_var", obs_rms_.var);
  w.f64("obs_count", obs_rms_.count);
  w.vec("ret_mean", ret_rms_.mean);
  w.vec("ret_var", ret_rms_.var);
  w.f64("ret_count", ret_rms_.count);
  for (const auto& [key, v] : {std::pair<const char*, double>{"loss_total", last_loss_.total},
                               {"loss_policy", last_loss_.policy}, {"loss_value", last_loss_.value},
                               {"loss_entropy", last_loss_.entropy}, {"loss_approx_kl", last_loss_.approx_kl},
                               {"loss_clip_fraction", last_loss_.clip_fraction}})
    w.f64(key, v);
  w.u64("buffer", buffer_.size());
  for (const Sample& s : buffer_) {
    std::vector<double> row(s.obs.data(), s.obs.data() + s.obs.size());
    for (double v : {static_cast<double>(s.t), static_cast<double>(s.skill), s.u[0], s.u[1], s.logp, s.value,
                     s.reward, s.done ? 1.0 : 0.0})
      row.push_back(v);
    w.vec("sample", row);
  }
}

void HybridPpoAgent::load(CheckpointReader& r) {
  const std::string m = r.token("agent");
  if (m != method_) r.fail("checkpoint is of method '" + m + "', not '" + method_ + "'");
  sample_.setState(r.u64("rng_sample"));
  shuffle_.setState(r.u64("rng_shuffle"));
  updates_ = r.u64("updates");
  for (std::size_t s = 0; s < counts_.size(); ++s) counts_[s] = r.u64(sampleKey(static_cast<int>(s)));
  const Eigen::VectorXd p = r.vec("parameters");
  if (p.size() != model_.numParameters()) r.fail("parameter count differs from the configured network");
  model_.setFlatParameters(p);
  const Eigen::VectorXd am = r.vec("adam_m");
  const Eigen::VectorXd av = r.vec("adam_v");
  const std::uint64_t at = r.u64("adam_t");
  if (am.size() != adam_.firstMoment().size() || av.size() != am.size())
    r.fail("optimizer size differs from the network");
  adam_.restore(am, av, at);
  const Eigen::VectorXd sm = r.vec("schema_adam_m");
  const Eigen::VectorXd sv = r.vec("schema_adam_v");
  const std::uint64_t st = r.u64("schema_adam_t");
  if (sm.size() != schema_adam_.firstMoment().size() || sv.size() != sm.size())
    r.fail("schema optimizer size differs from the schema");
  schema_adam_.restore(sm, sv, st);
  const auto sized = [&r](Eigen::VectorXd v, Eigen::Index n, const char* what) {
    if (v.size() != n) r.fail(std::string(what) + " has the wrong size");
    return v;
  };
  const Eigen::Index obs_size = spec_.observation_size;
  obs_rms_.mean = sized(r.vec("obs_mean"), obs_size, "obs_mean");
  obs_rms_.var = sized(r.vec("obs_var"), obs_size, "obs_var");
  obs_rms_.count = r.f64("obs_count");
  ret_rms_.mean = sized(r.vec("ret_mean"), 1, "ret_mean");
  ret_rms_.var = sized(r.vec("ret_var"), 1, "ret_var");
  ret_rms_.count = r.f64("ret_count");
  last_loss_.total = r.f64("loss_total");
  last_loss_.policy = r.f64("loss_policy");
  last_loss_.value = r.f64("loss_value");
  last_loss_.entropy = r.f64("loss_entropy");
  last_loss_.approx_kl = r.f64("loss_approx_kl");
  last_loss_.clip_fraction = r.f64("loss_clip_fraction");
  const std::uint64_t n = r.u64("buffer");
  buffer_.clear();
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::vector<double> row = r.stdVec("sample");
    if (static_cast<Eigen::Index>(row.size()) != obs_size + 8) r.fail("rollout sample has the wrong size");
    Sample s;
    s.obs = Eigen::Map<const Eigen::VectorXd>(row.data(), obs_size);
    const double* f = row.data() + obs_size;
    s.t = static_cast<int>(f[0]);
    s.skill = static_cast<int>(f[1]);
    s.u = {f[2], f[3]};
    s.logp = f[4];
    s.value = f[5];
    s.reward = f[6];
    s.done = f[7] != 0.0;
    buffer_.push_back(std::move(s));
  }
  t_ = 0;
  running_return_ = 0.0;
}

}  // namespace skillseq::learning
