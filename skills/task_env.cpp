#include "skills/task_env.h"

#include "skills/detail/skill_motions.h"
#include "world/error.h"
#include "world/fnv_hash.h"

namespace skillseq::skills {

TaskEnv::TaskEnv(const TaskConfig& config)
    : config_(config),
      world_(config_.scene),
      kinematics_(std::make_shared<const planning::Kinematics>(world_.robotPtr())),
      executor_(world_, config_, kinematics_) {
  world_.setGraspAttach(config_.grasp.mode == "attach");
}

Observation TaskEnv::observation() const {
  const world::WorldState s = world_.state();
  const Eigen::Vector3d b = s.X_WBlock.translation();
  return {b.x(), b.y(), b.z(), s.handle.x(), s.handle.y(), s.handle.z()};
}

Observation TaskEnv::reset(std::uint64_t seed) {
  world_.reset(seed);
  seed_ = seed;
  stage_ = 0;
  steps_ = 0;
  done_ = false;
  FnvHash h;
  h.add(world_.stateHash());
  result_hash_ = h.value();
  return observation();
}

StepResult TaskEnv::step(SkillId skill, double x, double y) {
  if (done_) throw Error("TaskEnv::step called on a finished episode; call reset first");
  StepResult r;
  executor_.begin(Rng(seed_).fork("skills").fork(static_cast<std::uint64_t>(steps_)));
  switch (skill) {
    case SkillId::kPull: detail::runPull(executor_, x, y); break;
    case SkillId::kGrasp: detail::runGrasp(executor_, x, y); break;
    case SkillId::kPush: detail::runPush(executor_, x, y); break;
    case SkillId::kPut: detail::runPut(executor_, x, y); break;
  }
  r.outcome = executor_.finish();
  ++steps_;

  // Stages count once, in order (paper §IV).
  const world::StageFlags f = world_.stages();
  const bool reached[4] = {f.drawer_open, f.block_grasped, f.block_in_drawer, f.task_done};
  double reward = 0.0;
  while (stage_ < 4 && reached[stage_]) {
    reward += config_.env.rewards.stage[static_cast<std::size_t>(stage_)];
    ++stage_;
    r.new_stage = stage_;
  }
  r.collision = r.outcome.collision || f.block_off_table;
  r.invalid = r.new_stage == 0;
  if (r.collision) reward += config_.env.rewards.collision;
  else if (r.invalid) reward += config_.env.rewards.invalid;
  r.reward = reward;
  r.stage = stage_;

  if (stage_ == 4) r.end_reason = "task_done";
  else if (f.diverged) r.end_reason = "physics_diverged";
  else if (f.block_off_table) r.end_reason = "block_off_table";
  else if (steps_ >= config_.env.max_steps) r.end_reason = "step_limit";
  r.done = !r.end_reason.empty();
  done_ = r.done;
  r.observation = observation();

  FnvHash h;
  h.add(result_hash_);
  h.add(world_.stateHash());
  h.add(r.reward);
  h.add(static_cast<std::uint64_t>(r.stage));
  h.add(static_cast<std::uint64_t>(r.outcome.status));
  h.add(static_cast<std::uint64_t>(r.outcome.sim_steps));
  result_hash_ = h.value();
  return r;
}

}  // namespace skillseq::skills
