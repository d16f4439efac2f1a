// A task as an environment: reset(seed) and step(skill instance, x, y), with
// the task's goal stages and rewards. Learners see only this interface.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planning/kinematics.h"
#include "skills/motion_executor.h"
#include "skills/skill.h"
#include "skills/task_config.h"
#include "world/world.h"

namespace skillseq::skills {

/// The paper's state, for every object: the Cartesian coordinates of each
/// block's centre (in the task's block order), then of each drawer's handle
/// bar centre (drawer order), world frame [m]. The paper's task: (block_x,
/// block_y, block_z, handle_x, handle_y, handle_z).
using Observation = std::vector<double>;

/// 3 per block and 3 per drawer.
int observationSize(const world::SceneObjects& objects);
/// Index of block b's x in the observation (y, z follow).
inline int blockObservationIndex(int block) { return 3 * block; }
/// Index of drawer d's handle x in the observation (y, z follow).
inline int handleObservationIndex(const world::SceneObjects& objects, int drawer) {
  return 3 * static_cast<int>(objects.blocks.size()) + 3 * drawer;
}

struct StepResult {
  double reward{0.0};
  Observation observation;
  bool done{false};
  int stage{0};              ///< Highest stage reached so far in this episode (0..stages).
  int new_stage{0};          ///< Stage finished by this step, 0 if none.
  bool invalid{false};       ///< The step finished no stage (or could not run).
  bool collision{false};     ///< A contact outside the skill's allowed ones, or a block fell.
  std::string end_reason;    ///< "task_done", "step_limit", "block_off_table", "physics_diverged" when done.
  SkillOutcome outcome;      ///< Execution details of the skill.
};

class TaskEnv {
 public:
  explicit TaskEnv(const TaskConfig& config);

  /// Samples the scene of `seed` (World::reset) and starts an episode.
  Observation reset(std::uint64_t seed);
  /// Runs skill instance `skill` (an index into config().task.skills) with
  /// parameter (x, y) [m]. Calling it after done throws.
  StepResult step(SkillIndex skill, double x, double y);
  /// The task's one instance of `skill`. @throws skillseq::Error if it has
  /// none or several.
  StepResult step(SkillId skill, double x, double y);

  Observation observation() const;
  int stage() const { return stage_; }
  int numStages() const { return config_.task.numStages(); }
  int steps() const { return steps_; }
  bool done() const { return done_; }
  std::uint64_t seed() const { return seed_; }
  /// FNV-1a over the world's state hash and every step result so far.
  std::uint64_t resultHash() const { return result_hash_; }

  world::World& world() { return world_; }
  const world::World& world() const { return world_; }
  const TaskConfig& config() const { return config_; }
  const planning::Kinematics& kinematics() const { return *kinematics_; }

 private:
  TaskConfig config_;
  world::World world_;
  std::shared_ptr<const planning::Kinematics> kinematics_;
  MotionExecutor executor_;
  std::uint64_t seed_{0};
  int stage_{0};
  int steps_{0};
  bool done_{true};
  std::uint64_t result_hash_{0};
};

}  // namespace skillseq::skills
