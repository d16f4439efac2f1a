#include "learning/parameter_policy.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "learning/grid_head.h"
#include "world/error.h"

namespace skillseq::learning {
namespace {

// "put:on:blue" -> "put": an instance's skill.
std::string_view skillKindName(const std::string& instance) {
  return std::string_view(instance).substr(0, instance.find(':'));
}

}  // namespace

ParameterPolicy::ParameterPolicy(const LowLevelConfig& config, const EnvSpec& spec, Rng& init)
    : config_(config),
      spec_(spec),
      object_frame_(config.parameter_frame == "object"),
      gaussian_(config.exploration == "gaussian"),
      sampled_inputs_(config.input_bounds == "randomization"),
      target_inputs_(config.input == "target" || config.input == "target_contents"),
      contents_inputs_(config.input == "target_contents") {
  SKILLSEQ_DEMAND(static_cast<int>(spec_.observation_low.size()) == spec_.observation_size &&
                  static_cast<int>(spec_.observation_high.size()) == spec_.observation_size);
  if (sampled_inputs_ && (static_cast<int>(spec_.sampled_low.size()) != spec_.observation_size ||
                          static_cast<int>(spec_.sampled_high.size()) != spec_.observation_size))
    throw ConfigError("low_level.input_bounds: randomization, but the environment gives no sampled ranges");
  if (sampled_inputs_)
    for (int i = 0; i < spec_.observation_size; ++i)
      SKILLSEQ_DEMAND(spec_.sampled_high[static_cast<std::size_t>(i)] > spec_.sampled_low[static_cast<std::size_t>(i)]);
  if (object_frame_)
    for (SkillIndex s = 0; s < spec_.num_skills; ++s) {
      // An entry of the observation, or -1: a fixed point (dx, dy), as a table region's centre.
      const ReferencePoint& r = spec_.referenceOf(s);
      SKILLSEQ_DEMAND(r.x_index >= -1 && r.x_index < spec_.observation_size && r.y_index >= -1 &&
                      r.y_index < spec_.observation_size && (r.x_index < 0) == (r.y_index < 0));
      const ParamBounds& b = spec_.relativeBoundsOf(s);
      SKILLSEQ_DEMAND(b.x[0] < b.x[1] && b.y[0] < b.y[1]);
    }
  if (target_inputs_)
    for (SkillIndex s = 0; s < spec_.num_skills; ++s) {
      const ReferencePoint& r = spec_.referenceOf(s);
      SKILLSEQ_DEMAND(r.x_index == -1 || (r.x_index >= 0 && r.x_index + 2 < spec_.observation_size));
      SKILLSEQ_DEMAND(!contents_inputs_ || spec_.contentsOf(s)[0] <= 0.0 || r.x_index >= 0);
      skill_kinds_.push_back(static_cast<int>(skills::skillFromString(skillKindName(spec_.skillName(s)))));
    }
  const Activation act = activationFromString(config_.activation);
  const int count = config_.shared ? 1 : spec_.num_skills;
  const int inputs = target_inputs_ ? targetInputs() + (config_.shared ? skills::kNumSkills : 0)
                                    : spec_.observation_size + (config_.shared ? spec_.num_skills : 0);
  for (int i = 0; i < count; ++i) {
    Mlp net(inputs, config_.hidden, 2, act);
    net.initialize(init);
    adams_.emplace_back(config_.adam, net.numParameters());
    nets_.push_back(std::move(net));
  }
  regression_nets_ = count;
  // Grid heads after the regression networks, so that with no grid skills the
  // draws from `init` (and every run's weights) are what they were before.
  grid_net_.assign(static_cast<std::size_t>(spec_.num_skills), -1);
  const int cells = config_.grid_cells * config_.grid_cells;
  for (SkillIndex s = 0; s < spec_.num_skills; ++s) {
    const std::string_view kind = skillKindName(spec_.skillName(s));
    if (std::find(config_.grid_skills.begin(), config_.grid_skills.end(), kind) == config_.grid_skills.end())
      continue;
    if (config_.shared && count < static_cast<int>(nets_.size())) {
      grid_net_[static_cast<std::size_t>(s)] = count;
      continue;
    }
    Mlp net(inputs, config_.hidden, cells, act);
    net.initialize(init);
    adams_.emplace_back(config_.adam, net.numParameters());
    grid_net_[static_cast<std::size_t>(s)] = static_cast<int>(nets_.size());
    nets_.push_back(std::move(net));
  }
}

Eigen::VectorXd ParameterPolicy::input(const Observation& obs, SkillIndex skill) const {
  SKILLSEQ_DEMAND(static_cast<int>(obs.size()) == spec_.observation_size);
  const std::vector<double>& low = sampled_inputs_ ? spec_.sampled_low : spec_.observation_low;
  const std::vector<double>& high = sampled_inputs_ ? spec_.sampled_high : spec_.observation_high;
  if (target_inputs_) {
    // The target's x, y, z at its reference point's observation entries; a
    // region (no entries) is its fixed centre on the table top, scaled by the
    // workspace bounds of the first entries (every object's are the table's).
    const ReferencePoint& r = spec_.referenceOf(skill);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(targetInputs() + (config_.shared ? skills::kNumSkills : 0));
    for (int i = 0; i < kTargetInputs; ++i) {
      const bool fixed = r.x_index < 0;
      const std::size_t at = static_cast<std::size_t>(fixed ? i : r.x_index + i);
      const double lo = fixed ? spec_.observation_low[at] : low[at];
      const double hi = fixed ? spec_.observation_high[at] : high[at];
      const double v = fixed ? (i == 0 ? r.dx : i == 1 ? r.dy : spec_.observation_low[at]) : obs[at];
      x[i] = 2.0 * (v - lo) / (hi - lo) - 1.0;
    }
    const std::array<double, 3> half = spec_.contentsOf(skill);
    if (contents_inputs_ && half[0] > 0.0) {
      // The blocks whose centre is inside the target's box about its reference
      // point (x, y) and height (its z entry), in block order.
      const auto at = r.at(obs);
      const double z = obs[static_cast<std::size_t>(r.x_index + 2)];
      int slot = 0;
      for (const int b : spec_.block_entries) {
        if (slot == kContentSlots) break;
        const std::size_t i = static_cast<std::size_t>(b);
        const double dx = obs[i] - at[0], dy = obs[i + 1] - at[1], dz = obs[i + 2] - z;
        if (std::abs(dx) >= half[0] || std::abs(dy) >= half[1] || std::abs(dz) >= half[2]) continue;
        x[kTargetInputs + 3 * slot] = dx / half[0];
        x[kTargetInputs + 3 * slot + 1] = dy / half[1];
        x[kTargetInputs + 3 * slot + 2] = 1.0;
        ++slot;
      }
    }
    if (config_.shared) x[targetInputs() + skill_kinds_[static_cast<std::size_t>(skill)]] = 1.0;
    return x;
  }
  const int n = spec_.observation_size;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n + (config_.shared ? spec_.num_skills : 0));
  for (int i = 0; i < n; ++i) {
    const double lo = low[static_cast<std::size_t>(i)];
    const double hi = high[static_cast<std::size_t>(i)];
    x[i] = 2.0 * (obs[static_cast<std::size_t>(i)] - lo) / (hi - lo) - 1.0;
  }
  if (config_.shared) x[n + skill] = 1.0;
  return x;
}

const ParamBounds& ParameterPolicy::box(SkillIndex skill) const {
  return object_frame_ ? spec_.relativeBoundsOf(skill) : spec_.boundsOf(skill);
}

std::array<double, 2> ParameterPolicy::origin(const Observation& obs, SkillIndex skill) const {
  if (!object_frame_) return {0.0, 0.0};
  return spec_.referenceOf(skill).at(obs);
}

std::array<double, 2> ParameterPolicy::toFrame(const Observation& obs, SkillIndex skill, double x, double y) const {
  if (!object_frame_) return {x, y};
  const auto o = origin(obs, skill);
  return {x - o[0], y - o[1]};
}

std::array<double, 2> ParameterPolicy::toWorld(const Observation& obs, SkillIndex skill, double u, double v) const {
  if (!object_frame_) return {u, v};
  const auto o = origin(obs, skill);
  return {o[0] + u, o[1] + v};
}

Eigen::Vector2d ParameterPolicy::normalizeTheta(SkillIndex skill, double x, double y) const {
  const ParamBounds& b = box(skill);
  return {2.0 * (x - b.x[0]) / (b.x[1] - b.x[0]) - 1.0, 2.0 * (y - b.y[0]) / (b.y[1] - b.y[0]) - 1.0};
}

std::array<double, 2> ParameterPolicy::fromUnits(const Observation& obs, SkillIndex skill, double u, double v) const {
  const ParamBounds& b = box(skill);
  u = std::clamp(u, -1.0, 1.0);
  v = std::clamp(v, -1.0, 1.0);
  return toWorld(obs, skill, b.x[0] + 0.5 * (u + 1.0) * (b.x[1] - b.x[0]), b.y[0] + 0.5 * (v + 1.0) * (b.y[1] - b.y[0]));
}

Eigen::Vector2d ParameterPolicy::outputUnits(const Observation& obs, SkillIndex skill) const {
  const int grid = gridNetworkOf(skill);
  if (grid >= 0)
    return gridCentre(mostProbableCell(nets_[static_cast<std::size_t>(grid)].forward(input(obs, skill))),
                      config_.grid_cells);
  const Eigen::VectorXd out = nets_[static_cast<std::size_t>(networkOf(skill))].forward(input(obs, skill));
  return {out[0], out[1]};
}

std::array<double, 2> ParameterPolicy::predict(const Observation& obs, SkillIndex skill) const {
  const Eigen::Vector2d out = outputUnits(obs, skill);
  return fromUnits(obs, skill, out[0], out[1]);
}

std::array<double, 2> ParameterPolicy::sample(const Observation& obs, SkillIndex skill, double epsilon, Rng& rng,
                                              bool* explored) const {
  const bool explore = rng.uniform01() < epsilon;
  if (explored) *explored = explore;
  if (!explore) return predict(obs, skill);
  if (gaussian_) {
    const Eigen::Vector2d out = outputUnits(obs, skill);
    const double u = out[0] + config_.noise * rng.normal();
    const double v = out[1] + config_.noise * rng.normal();
    return fromUnits(obs, skill, u, v);
  }
  const ParamBounds& b = box(skill);
  const double x = rng.uniform(b.x[0], b.x[1]);
  const double y = rng.uniform(b.y[0], b.y[1]);
  return toWorld(obs, skill, x, y);
}

double ParameterPolicy::train(const Dataset& data, const std::vector<std::size_t>& indices, Rng& rng) {
  double total = 0.0;
  int trained = 0;
  if (config_.shared) {
    total = trainNetwork(0, false, data, indices, rng);
    trained = 1;
  } else {
    for (int s = 0; s < spec_.num_skills; ++s) {
      std::vector<std::size_t> mine;
      for (std::size_t i : indices)
        if (data.samples()[i].skill == s) mine.push_back(i);
      if (mine.empty()) continue;
      total += trainNetwork(s, false, data, std::move(mine), rng);
      ++trained;
    }
  }
  // Then each grid head on the samples of its skills (the regression network
  // keeps every sample: with no grid skills nothing here draws from rng).
  for (int g = regression_nets_; g < static_cast<int>(nets_.size()); ++g) {
    std::vector<std::size_t> mine;
    for (std::size_t i : indices)
      if (gridNetworkOf(data.samples()[i].skill) == g) mine.push_back(i);
    if (mine.empty()) continue;
    total += trainNetwork(g, true, data, std::move(mine), rng);
    ++trained;
  }
  return trained ? total / trained : 0.0;
}

double ParameterPolicy::trainStep(int net_index, bool grid, const Dataset& data,
                                  const std::vector<std::size_t>& indices, std::size_t begin, std::size_t end,
                                  Eigen::VectorXd& grad) {
  Mlp& net = nets_[static_cast<std::size_t>(net_index)];
  Eigen::MatrixXd x(net.inputs(), static_cast<Eigen::Index>(end - begin));
  Eigen::MatrixXd y(2, static_cast<Eigen::Index>(end - begin));
  for (std::size_t j = begin; j < end; ++j) {
    const Sample& s = data.samples()[indices[j]];
    x.col(static_cast<Eigen::Index>(j - begin)) = input(s.observation, s.skill);
    // The target: theta in the network's frame (relative to the reference point
    // of the observation it was chosen from, in the object frame).
    const auto t = toFrame(s.observation, s.skill, s.x, s.y);
    y.col(static_cast<Eigen::Index>(j - begin)) = normalizeTheta(s.skill, t[0], t[1]);
  }
  double loss = 0.0;
  if (grid) {
    std::vector<int> cells(static_cast<std::size_t>(y.cols()));
    for (Eigen::Index j = 0; j < y.cols(); ++j)
      cells[static_cast<std::size_t>(j)] = gridCell(y(0, j), y(1, j), config_.grid_cells);
    loss = gridLossAndGradient(net, x, cells, grad);
  } else {
    loss = net.lossAndGradient(x, y, grad);
  }
  adams_[static_cast<std::size_t>(net_index)].step(net.parameters(), grad);
  return loss;
}

double ParameterPolicy::trainNetwork(int net_index, bool grid, const Dataset& data,
                                     std::vector<std::size_t> indices, Rng& rng) {
  const std::size_t batch = static_cast<std::size_t>(config_.batch_size);
  Eigen::VectorXd grad;
  if (indices.empty()) return 0.0;
  if (config_.steps_per_update > 0) {
    // A fixed budget of Adam steps, whatever the training set's size.
    const std::size_t m = std::min(batch, indices.size());
    double sum = 0.0;
    for (int k = 0; k < config_.steps_per_update; ++k) {
      for (std::size_t j = 0; j < m; ++j)  // partial Fisher-Yates: m distinct samples in indices[0, m)
        std::swap(indices[j], indices[j + static_cast<std::size_t>(rng.below(indices.size() - j))]);
      sum += trainStep(net_index, grid, data, indices, 0, m, grad);
    }
    return sum / config_.steps_per_update;
  }
  if (config_.epochs == 0) return 0.0;
  double last_epoch = 0.0;
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    for (std::size_t k = indices.size(); k > 1; --k)  // Fisher-Yates
      std::swap(indices[k - 1], indices[static_cast<std::size_t>(rng.below(k))]);
    double sum = 0.0;
    int batches = 0;
    for (std::size_t start = 0; start < indices.size(); start += batch) {
      sum += trainStep(net_index, grid, data, indices, start, std::min(indices.size(), start + batch), grad);
      ++batches;
    }
    last_epoch = sum / batches;
  }
  return last_epoch;
}

}  // namespace skillseq::learning
