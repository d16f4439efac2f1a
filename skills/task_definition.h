// What a task asks for, as data (LIBERO's BDDL and PDDL's :objects, :init and
// :goal): the objects and where they start (world::SceneObjects, in the
// scene), the goal as ordered stages that are conjunctions of predicates with
// a reward each, and the skill instances the task allows.
#pragma once

#include <string>
#include <vector>

#include "skills/skill_instance.h"
#include "skills/symbolic_planner.h"
#include "world/predicates.h"
#include "world/scene_config.h"

namespace skillseq {
class ConfigMap;
}

namespace skillseq::skills {

struct GoalStage {
  std::string name;           ///< e.g. "drawer_open".
  Conjunction when;           ///< Every predicate holds after a step.
  double reward{0.0};         ///< Paid once, when the stage is first reached.
};

struct TaskDefinition {
  std::string name{"drawer_block"};  ///< The task file's stem (the default: the paper's task).
  std::string description;           ///< One line for `skillseq tasks`.
  std::vector<GoalStage> stages;
  std::vector<SkillInstance> skills;
  /// The expert's plan from the initial state (filled and checked at load).
  std::vector<int> plan;

  int numStages() const { return static_cast<int>(stages.size()); }
  int numSkills() const { return static_cast<int>(skills.size()); }
  /// The index of a skill instance by name, -1 if the task has none.
  int skillIndex(const std::string& name) const;
  /// The one instance of `skill`, -1 if there is none or more than one.
  int uniqueInstanceOf(SkillId skill) const;
  std::vector<Conjunction> conjunctions() const;
};

/// The paper's task on the default objects: open the drawer (60), grasp the
/// block (70), block in the drawer (80), drawer closed over it (100).
TaskDefinition defaultTaskDefinition(const std::array<double, 4>& rewards = {60.0, 70.0, 80.0, 100.0});

/// Reads `objects:` into scene.objects and `init:` over them (each key
/// optional: defaults are the scene's objects, closed drawers, blocks on the
/// table), then checks the placements: inside the table, regions and blocks
/// clear of each other and of every cabinet and its opened drawer, cabinets
/// clear of each other. @throws ConfigError with file:line.
void readSceneObjects(ConfigMap& top, world::SceneConfig& scene);

/// Reads `goal:` and `skills:` over `objects` (absent: `fallback`).
/// @throws ConfigError with file:line.
TaskDefinition readTaskDefinition(ConfigMap& top, const world::SceneObjects& objects, const TaskDefinition& fallback);

/// Plans the task from its initial state and stores the plan. @throws
/// ConfigError naming the first stage no sequence of the allowed skills
/// reaches, or the plan's length if it exceeds `max_steps`, at `goal:`'s line.
void checkReachable(ConfigMap& top, TaskDefinition& task, const world::SceneObjects& objects, int max_steps);

}  // namespace skillseq::skills
