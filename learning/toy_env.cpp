#include "learning/toy_env.h"

#include <cmath>

#include "world/error.h"
#include "world/rng.h"

namespace skillseq::learning {
namespace {

using skills::SkillId;

// The toy's four skills, one instance each, and its four stages.
constexpr int kToySkills = 4;
constexpr int kToyStages = 4;
constexpr SkillId kOrder[kToyStages] = {SkillId::kPull, SkillId::kGrasp, SkillId::kPut, SkillId::kPush};
int at(SkillId s) { return static_cast<int>(s); }

}  // namespace

void ToyConfig::validate() const {
  requireThat(tolerance > 0.0 && tolerance <= 0.5, "environment.toy.tolerance", tolerance, "must be in (0, 0.5]");
  requireThat(travel >= 0.0 && travel <= 0.5, "environment.toy.travel", travel, "must be in [0, 0.5]");
  requireThat(max_steps >= 1 && max_steps <= 1000, "environment.toy.max_steps", max_steps, "must be in [1, 1000]");
}

ToyConfig ToyConfig::read(ConfigMap& map) {
  ToyConfig c;
  map.read("tolerance", c.tolerance, 1e-9, 0.5);
  map.read("travel", c.travel, 0.0, 0.5);
  map.read("max_steps", c.max_steps, 1, 1000);
  ConfigMap rewards = map.section("rewards");
  rewards.read("stage", c.rewards.stage);
  rewards.read("invalid", c.rewards.invalid);
  rewards.read("collision", c.rewards.collision);
  c.validate();
  return c;
}

ToyEnv::ToyEnv(const ToyConfig& config) : config_(config) {
  config_.validate();
  spec_.task = "toy";
  spec_.num_skills = kToySkills;
  for (SkillId s : skills::kAllSkills) spec_.skill_names.emplace_back(skills::toString(s));
  spec_.num_stages = kToyStages;
  spec_.stage_names = {"drawer_open", "block_grasped", "block_in_drawer", "drawer_closed"};
  spec_.bounds.resize(kToySkills);
  spec_.reference.resize(kToySkills);
  spec_.relative_bounds.resize(kToySkills);
  spec_.observation_size = 6;
  spec_.observation_low = {0, 0, 0, 0, 0, 0};
  spec_.observation_high = {1, 1, 1, 1, 1, 1};
  spec_.bounds[at(SkillId::kPull)] = {{0.5, 0.9}, {0.1, 0.5}};
  spec_.bounds[at(SkillId::kGrasp)] = {{0.1, 0.5}, {0.5, 0.9}};
  spec_.bounds[at(SkillId::kPut)] = {{0.4, 1.0}, {0.1, 0.5}};
  spec_.bounds[at(SkillId::kPush)] = {{0.3, 0.8}, {0.1, 0.5}};
  // What reset() samples; the handle's x also covers the open drawer (- travel).
  spec_.sampled_low = {0.2, 0.6, 0, 0.6 - config_.travel, 0.2, 0};
  spec_.sampled_high = {0.4, 0.8, 1, 0.8, 0.4, 1};
  // Reference points: the handle (pull, push), the block (grasp), the toy's
  // drawer point 0.1 behind the handle (put), each target() at a fixed offset.
  spec_.reference[at(SkillId::kPull)] = {3, 4, 0.0, 0.0};
  spec_.reference[at(SkillId::kGrasp)] = {0, 1, 0.0, 0.0};
  spec_.reference[at(SkillId::kPut)] = {3, 4, 0.1, 0.0};
  spec_.reference[at(SkillId::kPush)] = {3, 4, 0.0, 0.0};
  spec_.relative_bounds[at(SkillId::kPull)] = {{-0.1, 0.1}, {-0.1, 0.1}};
  spec_.relative_bounds[at(SkillId::kGrasp)] = {{-0.1, 0.1}, {-0.1, 0.1}};
  spec_.relative_bounds[at(SkillId::kPut)] = {{-0.1, 0.1}, {-0.1, 0.1}};
  spec_.relative_bounds[at(SkillId::kPush)] = {{-0.15, 0.05}, {-0.1, 0.1}};
  spec_.max_steps = config_.max_steps;
}

Observation ToyEnv::observation() const { return {bx_, by_, bz_, hx_, hy_, 0.5}; }

Observation ToyEnv::reset(std::uint64_t seed) {
  Rng rng = Rng(seed).fork("toy");
  hx_ = rng.uniform(0.6, 0.8);
  hy_ = rng.uniform(0.2, 0.4);
  bx_ = rng.uniform(0.2, 0.4);
  by_ = rng.uniform(0.6, 0.8);
  bz_ = 0.0;
  stage_ = 0;
  steps_ = 0;
  done_ = false;
  return observation();
}

std::array<double, 2> ToyEnv::target(SkillId skill) const {
  switch (skill) {
    case SkillId::kPull: return {hx_, hy_};
    case SkillId::kGrasp: return {bx_, by_};
    case SkillId::kPut: return {hx_ + 0.1, hy_};
    case SkillId::kPush: return {hx_ - 0.05, hy_};
  }
  return {0, 0};
}

EnvStep ToyEnv::step(SkillIndex index, double x, double y) {
  if (done_) throw Error("ToyEnv::step called on a finished episode; call reset first");
  if (index < 0 || index >= kToySkills) throw Error("ToyEnv::step: no skill " + std::to_string(index));
  const SkillId skill = static_cast<SkillId>(index);
  const auto near = [&](std::array<double, 2> t) {
    return std::abs(x - t[0]) < config_.tolerance && std::abs(y - t[1]) < config_.tolerance;
  };
  EnvStep r;
  ++steps_;
  if (stage_ < kToyStages && skill == kOrder[stage_] && near(target(skill))) {
    switch (skill) {
      case SkillId::kPull: hx_ -= config_.travel; break;
      case SkillId::kGrasp: bz_ = 0.3; break;
      case SkillId::kPut: bx_ = hx_ + 0.1; by_ = hy_; bz_ = 0.1; break;
      case SkillId::kPush: hx_ += config_.travel; bx_ += config_.travel; break;
    }
    ++stage_;
    r.new_stage = stage_;
    r.reward = config_.rewards.stage[static_cast<std::size_t>(stage_ - 1)];
  } else if (skill != SkillId::kPull && skill != SkillId::kPush && near({hx_, hy_})) {
    r.collision = true;  // grasping or putting into the handle
  }
  r.invalid = r.new_stage == 0;
  if (r.collision) r.reward += config_.rewards.collision;
  else if (r.invalid) r.reward += config_.rewards.invalid;
  r.stage = stage_;
  if (stage_ == kToyStages) r.end_reason = "task_done";
  else if (steps_ >= config_.max_steps) r.end_reason = "step_limit";
  r.done = !r.end_reason.empty();
  done_ = r.done;
  r.observation = observation();
  return r;
}

std::optional<Action> ToyEnv::expertParameters(SkillIndex skill) const {
  const auto t = target(static_cast<SkillId>(skill));
  return Action{skill, t[0], t[1]};
}

std::optional<Action> ToyEnv::expertAction() const {
  return expertParameters(at(kOrder[stage_ < kToyStages ? stage_ : kToyStages - 1]));
}

}  // namespace skillseq::learning
