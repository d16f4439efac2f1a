# One Boost.Test executable per module; each is one ctest entry.
function(skillseq_add_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE skillseq::world Boost::unit_test_framework)
  add_test(NAME ${name} COMMAND ${name} --color_output=no)
endfunction()

skillseq_add_test(world_test)
skillseq_add_test(config_test)
skillseq_add_test(determinism_test)
target_compile_definitions(determinism_test PRIVATE SKILLSEQ_CLI="$<TARGET_FILE:skillseq>")

# planning
skillseq_add_test(kinematics_test)
target_link_libraries(kinematics_test PRIVATE skillseq::planning)
skillseq_add_test(collision_test)
target_link_libraries(collision_test PRIVATE skillseq::planning)
skillseq_add_test(planner_test)
target_link_libraries(planner_test PRIVATE skillseq::planning)
add_dependencies(determinism_test skillseq)
