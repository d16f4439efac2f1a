# skillseq::planning: kinematics, IK, FCL collision checking, OMPL planning.
add_library(skillseq_planning
  kinematics.cpp
  ik.cpp
  cartesian_path.cpp
  collision_model.cpp
  planner_registry.cpp
  motion_planner.cpp
  trajectory.cpp
  reachability.cpp
)
add_library(skillseq::planning ALIAS skillseq_planning)
# OMPL types appear in the public registry header, so OMPL is PUBLIC.
target_link_libraries(skillseq_planning
  PUBLIC skillseq::world ompl::ompl Eigen3::Eigen
  PRIVATE fcl ccd)
