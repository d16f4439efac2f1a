// Environment adapter over skills::TaskEnv (a task in ODE/OMPL), with its spec
// read from the task: its skill instances, stages and objects.
#pragma once

#include <memory>

#include "learning/environment.h"
#include "skills/task_env.h"

namespace skillseq::learning {

/// Observation = skills::Observation (each block's xyz, then each handle's
/// xyz) [m], and with env.observe_block_yaw each block's yaw folded into
/// [-pi/4, pi/4) [rad] after them (the paper's task: index 6); normalization
/// bounds are the workspace: the table's x and y extents, z from the table top
/// to 0.5 m above it (the yaw: its fold).
class TaskEnvironment final : public Environment {
 public:
  explicit TaskEnvironment(const skills::TaskConfig& config);
  const EnvSpec& spec() const override { return spec_; }
  Observation reset(std::uint64_t seed) override;
  EnvStep step(SkillIndex skill, double x, double y) override;
  std::optional<Action> expertParameters(SkillIndex skill) const override;
  std::optional<Action> expertAction() const override;
  int stage() const override { return env_->stage(); }

  skills::TaskEnv& taskEnv() { return *env_; }
  /// The last step's full result (skill outcome, failure reason, collision pair).
  const skills::StepResult& lastResult() const { return last_; }
  /// Wall time of the last step's skill execution [ms] (measured, never decisive).
  double lastSkillMs() const { return last_ms_; }

 private:
  /// The learner's observation; `w` (the world's state after `o`) saves a snapshot.
  Observation observe(const skills::Observation& o, const world::WorldState* w = nullptr) const;

  std::unique_ptr<skills::TaskEnv> env_;
  bool observe_yaw_{false};
  EnvSpec spec_;
  double last_ms_{0.0};
  skills::StepResult last_;
};

}  // namespace skillseq::learning
