// The expert: it reads the true state, abstracts it to the task's symbolic
// state, plans the shortest skill sequence through the remaining goal stages
// (symbolic_planner.h) and runs the first skill with the parameters that aim
// at its target. It proves every task solvable and anchors the tolerance curves.
#pragma once

#include <vector>

#include "skills/skill.h"
#include "skills/task_env.h"

namespace skillseq::skills {

/// A skill instance (an index into the task's skills) and its (x, y) [m].
struct Action {
  SkillIndex skill{0};
  double x{0.0}, y{0.0};
};

/// The expert's plan from the env's current state and stage (skill indices);
/// empty if the goal cannot be reached from there.
std::vector<SkillIndex> oraclePlan(const TaskEnv& env);

/// The expert's next action: the plan's first skill (if there is no plan, the
/// first skill whose preconditions hold, else skill 0).
Action oracleAction(const TaskEnv& env);

/// The expert's parameters for skill instance `skill` in the current state
/// (whatever the stage): the handle bar centre (Pull) or just in front of it
/// (Push), the block's centre (Grasp, Put on a block), a free spot of the
/// drawer (Put into a drawer: its centre when empty), the region's centre.
Action oracleParameters(const TaskEnv& env, SkillIndex skill);

}  // namespace skillseq::skills
