add_executable(skillseq
  main.cpp
  json_writer.cpp
  cmd_world.cpp
  sweep_script.cpp
  episode_recorder.cpp
  cmd_record.cpp
  cmd_viewer.cpp
  episode_schema.cpp
  cmd_learning.cpp
  cmd_skills.cpp
  aggregate.cpp
  statistics.cpp
  plots.cpp
  cmd_compare.cpp
  experiment_config.cpp
  cmd_perf.cpp
  plan_bench.cpp
  cmd_plan_bench.cpp
  planner_ablation.cpp
  claims.cpp
  cmd_claims.cpp
)
target_link_libraries(skillseq PRIVATE skillseq::learning skillseq::skills skillseq::world CLI11::CLI11)
target_link_libraries(skillseq PRIVATE yaml-cpp)  # compare: experiment configs

# The replay viewer's JavaScript bundle (three.js + bench/viewer/src, by esbuild
# from npm). Optional: the program builds without it, and `skillseq viewer`
# says where the bundle is missing. `make deps` runs `npm ci` in bench/viewer.
set(SKILLSEQ_VIEWER_BUNDLE "${CMAKE_BINARY_DIR}/viewer/viewer.bundle.js" CACHE INTERNAL "The replay viewer bundle")
target_compile_definitions(skillseq PRIVATE SKILLSEQ_VIEWER_BUNDLE_PATH="${SKILLSEQ_VIEWER_BUNDLE}")
set(_viewer_dir "${CMAKE_CURRENT_SOURCE_DIR}/viewer")
find_program(SKILLSEQ_NODE node)
find_program(SKILLSEQ_NPM npm)
if(SKILLSEQ_NODE AND SKILLSEQ_NPM AND EXISTS "${_viewer_dir}/node_modules/three/package.json"
   AND EXISTS "${_viewer_dir}/node_modules/esbuild/package.json")
  add_custom_command(
    OUTPUT "${SKILLSEQ_VIEWER_BUNDLE}"
    COMMAND "${SKILLSEQ_NODE}" "${_viewer_dir}/build.mjs" "${SKILLSEQ_VIEWER_BUNDLE}"
    DEPENDS "${_viewer_dir}/build.mjs" "${_viewer_dir}/src/viewer.js" "${_viewer_dir}/package.json"
            "${_viewer_dir}/package-lock.json"
    WORKING_DIRECTORY "${_viewer_dir}"
    COMMENT "Bundling the episode viewer (esbuild)"
    VERBATIM)
  add_custom_target(skillseq_viewer_bundle ALL DEPENDS "${SKILLSEQ_VIEWER_BUNDLE}")
else()
  message(STATUS "skillseq: viewer bundle skipped (needs node, npm and bench/viewer/node_modules; run `make deps`)")
endif()
