# skillseq::learning: the paper's learner (skill-history Q-learning, MLP
# parameter policy, random under-sampling, exploration schemes), the
# environment interface with its TaskEnv adapter and a toy env, the trainer.
set(_rev_header ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.h)
add_custom_target(skillseq_learning_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${_rev_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${_rev_header}
  COMMENT "Reading the git revision"
  VERBATIM)

add_library(skillseq_learning
  environment.cpp
  task_environment.cpp
  toy_env.cpp
  history.cpp
  q_table.cpp
  mlp.cpp
  adam.cpp
  dataset.cpp
  parameter_policy.cpp
  grid_head.cpp
  learner_config.cpp
  checkpoint.cpp
  agent.cpp
  skill_seq_agent.cpp
  random_agent.cpp
  ppo.cpp
  task_schema.cpp
  evaluation.cpp
  trainer.cpp
  revision.cpp
  provenance.cpp
  run_lock.cpp
  run_request.cpp
)
add_library(skillseq::learning ALIAS skillseq_learning)
add_dependencies(skillseq_learning skillseq_learning_revision)
target_include_directories(skillseq_learning PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(skillseq_learning PUBLIC skillseq::skills skillseq::world Eigen3::Eigen)
