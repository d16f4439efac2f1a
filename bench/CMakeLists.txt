# bench/: the skillseq program (cli/) on three libraries of its own, by role:
# record/ (episodes and JSON), report/ (aggregation, statistics, plots, the
# claims table) and experiment/ (experiment configs, compare, sweep, plan-bench).
# Tests and the Python module link the parts they exercise.
add_library(skillseq_bench_record STATIC
  record/json_writer.cpp
  record/episode_recorder.cpp
  record/episode_schema.cpp
  record/sweep_script.cpp
)
target_link_libraries(skillseq_bench_record PUBLIC skillseq::planning skillseq::world)

add_library(skillseq_bench_report STATIC
  report/statistics.cpp
  report/plots.cpp
  report/aggregate.cpp
  report/claims.cpp
  report/claims_confirm.cpp
  report/family_summary.cpp
  report/verdict.cpp
  report/report_text.cpp
  report/yaml_checks.cpp
)
target_link_libraries(skillseq_bench_report PUBLIC skillseq::world yaml-cpp)

add_library(skillseq_bench_experiment STATIC
  experiment/experiment_config.cpp
  experiment/run_spec.cpp
  experiment/compare.cpp
  experiment/sweep.cpp
  experiment/plan_bench.cpp
  experiment/planner_ablation.cpp
  experiment/task_family.cpp
)
target_link_libraries(skillseq_bench_experiment
  PUBLIC skillseq_bench_report skillseq_bench_record skillseq::learning skillseq::skills yaml-cpp)

if(NOT SKILLSEQ_BUILD_BENCH)
  return()
endif()

add_executable(skillseq
  cli/main.cpp
  cli/cmd_world.cpp
  cli/cmd_skills.cpp
  cli/cmd_plan_bench.cpp
  cli/cmd_learning.cpp
  cli/cmd_compare.cpp
  cli/cmd_perf.cpp
  cli/cmd_claims.cpp
  cli/cmd_record.cpp
  cli/cmd_viewer.cpp
)
target_link_libraries(skillseq PRIVATE skillseq_bench_experiment skillseq_bench_report skillseq_bench_record
                      skillseq::learning skillseq::skills skillseq::world CLI11::CLI11 yaml-cpp)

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
