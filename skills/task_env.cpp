#include "skills/task_env.h"

#include <algorithm>

#include "skills/detail/skill_motions.h"
#include "world/error.h"
#include "world/fnv_hash.h"

namespace skillseq::skills {

int observationSize(const world::SceneObjects& objects) {
  return 3 * static_cast<int>(objects.blocks.size() + objects.drawers.size());
}

TaskEnv::TaskEnv(const TaskConfig& config)
    : config_(config),
      world_(config_.scene),
      kinematics_(std::make_shared<const planning::Kinematics>(world_.robotPtr())),
      executor_(world_, config_, kinematics_) {
  world_.setGraspAttach(config_.grasp.mode == "attach");
}

Observation TaskEnv::observation() const {
  const world::WorldState s = world_.state();
  Observation o;
  o.reserve(static_cast<std::size_t>(observationSize(config_.scene.objects)));
  for (const world::BlockState& b : s.blocks) {
    const Eigen::Vector3d p = b.X_WB.translation();
    o.insert(o.end(), {p.x(), p.y(), p.z()});
  }
  for (const world::DrawerState& d : s.drawers) o.insert(o.end(), {d.handle.x(), d.handle.y(), d.handle.z()});
  return o;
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
  const int i = config_.task.uniqueInstanceOf(skill);
  if (i < 0)
    throw Error("TaskEnv::step: task '" + config_.task.name + "' has no single instance of skill '" +
                std::string(toString(skill)) + "'; step by instance index instead");
  return step(i, x, y);
}

StepResult TaskEnv::step(SkillIndex skill, double x, double y) {
  if (done_) throw Error("TaskEnv::step called on a finished episode; call reset first");
  if (skill < 0 || skill >= config_.task.numSkills())
    throw Error("TaskEnv::step: no skill instance " + std::to_string(skill) + " (the task has " +
                std::to_string(config_.task.numSkills()) + ")");
  StepResult r;
  const SkillInstance& k = config_.task.skills[static_cast<std::size_t>(skill)];
  executor_.begin(Rng(seed_).fork("skills").fork(static_cast<std::uint64_t>(steps_)));
  switch (k.skill) {
    case SkillId::kPull: detail::runPull(executor_, x, y, k); break;
    case SkillId::kGrasp: detail::runGrasp(executor_, x, y, k); break;
    case SkillId::kPush: detail::runPush(executor_, x, y, k); break;
    case SkillId::kPut: detail::runPut(executor_, x, y, k); break;
  }
  r.outcome = executor_.finish();
  ++steps_;

  // Stages count once, in order (paper §IV): each when its conjunction holds.
  const world::WorldState s = world_.state();
  const world::SceneConfig& sc = config_.scene;
  const world::PartIds& ids = world_.partIds();
  const std::vector<GoalStage>& goal = config_.task.stages;
  const int stages = static_cast<int>(goal.size());
  double reward = 0.0;
  while (stage_ < stages) {
    const Conjunction& c = goal[static_cast<std::size_t>(stage_)].when;
    if (!std::all_of(c.begin(), c.end(), [&](const world::Predicate& p) { return world::holds(p, s, sc, ids); })) break;
    reward += goal[static_cast<std::size_t>(stage_)].reward;
    ++stage_;
    r.new_stage = stage_;
  }
  const bool off_table = world::anyBlockOffTable(s, sc);
  r.collision = r.outcome.collision || off_table;
  r.invalid = r.new_stage == 0;
  if (r.collision) reward += config_.env.rewards.collision;
  else if (r.invalid) reward += config_.env.rewards.invalid;
  r.reward = reward;
  r.stage = stage_;

  if (stage_ == stages) r.end_reason = "task_done";
  else if (s.diverged) r.end_reason = "physics_diverged";
  else if (off_table) r.end_reason = "block_off_table";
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
