#include "learning/parameter_policy.h"

#include <algorithm>

#include "world/error.h"

namespace skillseq::learning {

ParameterPolicy::ParameterPolicy(const LowLevelConfig& config, const EnvSpec& spec, Rng& init)
    : config_(config), spec_(spec) {
  SKILLSEQ_DEMAND(static_cast<int>(spec_.observation_low.size()) == spec_.observation_size &&
                  static_cast<int>(spec_.observation_high.size()) == spec_.observation_size);
  const Activation act = activationFromString(config_.activation);
  const int count = config_.shared ? 1 : kNumSkills;
  const int inputs = spec_.observation_size + (config_.shared ? kNumSkills : 0);
  for (int i = 0; i < count; ++i) {
    Mlp net(inputs, config_.hidden, 2, act);
    net.initialize(init);
    adams_.emplace_back(config_.adam, net.numParameters());
    nets_.push_back(std::move(net));
  }
}

Eigen::VectorXd ParameterPolicy::input(const Observation& obs, SkillId skill) const {
  SKILLSEQ_DEMAND(static_cast<int>(obs.size()) == spec_.observation_size);
  const int n = spec_.observation_size;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n + (config_.shared ? kNumSkills : 0));
  for (int i = 0; i < n; ++i) {
    const double lo = spec_.observation_low[static_cast<std::size_t>(i)];
    const double hi = spec_.observation_high[static_cast<std::size_t>(i)];
    x[i] = 2.0 * (obs[static_cast<std::size_t>(i)] - lo) / (hi - lo) - 1.0;
  }
  if (config_.shared) x[n + skillIndex(skill)] = 1.0;
  return x;
}

Eigen::Vector2d ParameterPolicy::normalizeTheta(SkillId skill, double x, double y) const {
  const ParamBounds& b = spec_.boundsOf(skill);
  return {2.0 * (x - b.x[0]) / (b.x[1] - b.x[0]) - 1.0, 2.0 * (y - b.y[0]) / (b.y[1] - b.y[0]) - 1.0};
}

std::array<double, 2> ParameterPolicy::predict(const Observation& obs, SkillId skill) const {
  const Eigen::VectorXd out = nets_[static_cast<std::size_t>(networkOf(skill))].forward(input(obs, skill));
  const ParamBounds& b = spec_.boundsOf(skill);
  const double u = std::clamp(out[0], -1.0, 1.0), v = std::clamp(out[1], -1.0, 1.0);
  return {b.x[0] + 0.5 * (u + 1.0) * (b.x[1] - b.x[0]), b.y[0] + 0.5 * (v + 1.0) * (b.y[1] - b.y[0])};
}

std::array<double, 2> ParameterPolicy::sample(const Observation& obs, SkillId skill, double epsilon, Rng& rng,
                                              bool* explored) const {
  const bool explore = rng.uniform01() < epsilon;
  if (explored) *explored = explore;
  if (!explore) return predict(obs, skill);
  const ParamBounds& b = spec_.boundsOf(skill);
  const double x = rng.uniform(b.x[0], b.x[1]);
  const double y = rng.uniform(b.y[0], b.y[1]);
  return {x, y};
}

double ParameterPolicy::train(const Dataset& data, const std::vector<std::size_t>& indices, Rng& rng) {
  if (config_.shared) return trainNetwork(0, data, indices, rng);
  double total = 0.0;
  int trained = 0;
  for (int s = 0; s < kNumSkills; ++s) {
    std::vector<std::size_t> mine;
    for (std::size_t i : indices)
      if (skillIndex(data.samples()[i].skill) == s) mine.push_back(i);
    if (mine.empty()) continue;
    total += trainNetwork(s, data, std::move(mine), rng);
    ++trained;
  }
  return trained ? total / trained : 0.0;
}

double ParameterPolicy::trainNetwork(int net_index, const Dataset& data, std::vector<std::size_t> indices,
                                     Rng& rng) {
  if (indices.empty() || config_.epochs == 0) return 0.0;
  Mlp& net = nets_[static_cast<std::size_t>(net_index)];
  Adam& adam = adams_[static_cast<std::size_t>(net_index)];
  const std::size_t batch = static_cast<std::size_t>(config_.batch_size);
  Eigen::VectorXd grad;
  double last_epoch = 0.0;
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    for (std::size_t k = indices.size(); k > 1; --k)  // Fisher-Yates
      std::swap(indices[k - 1], indices[static_cast<std::size_t>(rng.below(k))]);
    double sum = 0.0;
    int batches = 0;
    for (std::size_t start = 0; start < indices.size(); start += batch) {
      const std::size_t end = std::min(indices.size(), start + batch);
      Eigen::MatrixXd x(net.inputs(), static_cast<Eigen::Index>(end - start));
      Eigen::MatrixXd y(2, static_cast<Eigen::Index>(end - start));
      for (std::size_t j = start; j < end; ++j) {
        const Sample& s = data.samples()[indices[j]];
        x.col(static_cast<Eigen::Index>(j - start)) = input(s.observation, s.skill);
        y.col(static_cast<Eigen::Index>(j - start)) = normalizeTheta(s.skill, s.x, s.y);
      }
      sum += net.lossAndGradient(x, y, grad);
      adam.step(net.parameters(), grad);
      ++batches;
    }
    last_epoch = sum / batches;
  }
  return last_epoch;
}

}  // namespace skillseq::learning
