// A scripted expert that reads the true state and picks the right skill and
// parameters: it proves the task solvable and anchors the tolerance curves.
#pragma once

#include "skills/skill.h"
#include "skills/task_env.h"

namespace skillseq::skills {

struct Action {
  SkillId skill{SkillId::kPull};
  double x{0.0}, y{0.0};
};

/// The expert's next action for the env's current stage.
Action oracleAction(const TaskEnv& env);

/// The expert's parameters for `skill` in the current state (whatever the stage).
Action oracleParameters(const TaskEnv& env, SkillId skill);

}  // namespace skillseq::skills
