# skillseq::core: the header-only foundation every folder uses (Rng, errors).
add_library(skillseq_core INTERFACE)
add_library(skillseq::core ALIAS skillseq_core)
target_include_directories(skillseq_core INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(skillseq_core INTERFACE SKILLSEQ_DATA_DIR="${SKILLSEQ_DATA_DIR}")

add_library(skillseq_world
  config_reader.cpp
  robot_model.cpp
  scene_config.cpp
  scene_objects.cpp
  scene.cpp
  predicates.cpp
  world.cpp
  detail/contacts.cpp
  detail/grasp_assist.cpp
  detail/motion_bound.cpp
  detail/rigid_carry.cpp
  detail/ode_util.cpp
  detail/robot_bodies.cpp
  detail/scene_fixtures.cpp
)
add_library(skillseq::world ALIAS skillseq_world)
target_link_libraries(skillseq_world
  PUBLIC skillseq::core Eigen3::Eigen
  PRIVATE PkgConfig::ODE urdfdom::urdfdom_model yaml-cpp)
