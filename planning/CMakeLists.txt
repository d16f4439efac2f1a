# skillseq::planning: kinematics, IK, FCL collision checking, OMPL planning.
add_library(skillseq_planning
  kinematics.cpp
  ik.cpp
  cartesian_path.cpp
  collision_model.cpp
  planner_registry.cpp
  motion_planner.cpp
  ompl_benchmark.cpp
  trajectory.cpp
  reachability.cpp
)
add_library(skillseq::planning ALIAS skillseq_planning)
# OMPL is PRIVATE: no public header includes it (planning/ompl_access.h is for
# code that drives OMPL itself, which links ompl::ompl too).
target_link_libraries(skillseq_planning
  PUBLIC skillseq::world Eigen3::Eigen
  PRIVATE ompl::ompl fcl ccd)
