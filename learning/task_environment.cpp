#include "learning/task_environment.h"

namespace skillseq::learning {
namespace {

Observation toVector(const skills::Observation& o) { return Observation(o.begin(), o.end()); }

}  // namespace

TaskEnvironment::TaskEnvironment(const skills::TaskConfig& config)
    : env_(std::make_unique<skills::TaskEnv>(config)) {
  const world::TableConfig& t = config.scene.table;
  spec_.observation_size = skills::kObservationSize;
  spec_.observation_low = {t.x[0], t.y[0], t.top_z, t.x[0], t.y[0], t.top_z};
  spec_.observation_high = {t.x[1], t.y[1], t.top_z + 0.5, t.x[1], t.y[1], t.top_z + 0.5};
  spec_.bounds = config.bounds;
  spec_.max_steps = config.env.max_steps;
}

Observation TaskEnvironment::reset(std::uint64_t seed) { return toVector(env_->reset(seed)); }

EnvStep TaskEnvironment::step(SkillId skill, double x, double y) {
  last_ = env_->step(skill, x, y);
  const skills::StepResult& r = last_;
  last_ms_ = r.outcome.totalMs();
  EnvStep s;
  s.reward = r.reward;
  s.observation = toVector(r.observation);
  s.done = r.done;
  s.stage = r.stage;
  s.new_stage = r.new_stage;
  s.invalid = r.invalid;
  s.collision = r.collision;
  s.end_reason = r.end_reason;
  const world::WorldState w = env_->world().state();
  s.solver_messages = w.solver_messages;
  s.diverged = w.diverged;
  return s;
}

std::optional<Action> TaskEnvironment::expertParameters(SkillId skill) const {
  return skills::oracleParameters(*env_, skill);
}

std::optional<Action> TaskEnvironment::expertAction() const { return skills::oracleAction(*env_); }

}  // namespace skillseq::learning
