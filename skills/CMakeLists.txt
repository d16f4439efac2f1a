# skillseq::skills: the four skills, the tasks, the task environment, the oracle.
add_library(skillseq_skills
  skill.cpp
  skill_instance.cpp
  symbolic_planner.cpp
  task_definition.cpp
  task_config.cpp
  motion_executor.cpp
  skill_motions.cpp
  pull.cpp
  grasp.cpp
  push.cpp
  put.cpp
  task_env.cpp
  oracle.cpp
)
add_library(skillseq::skills ALIAS skillseq_skills)
target_link_libraries(skillseq_skills PUBLIC skillseq::planning skillseq::world)
