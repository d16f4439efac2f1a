# One Boost.Test executable per module; each is one ctest entry.
function(skillseq_add_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE skillseq::world Boost::unit_test_framework)
  add_test(NAME ${name} COMMAND ${name} --color_output=no)
endfunction()

skillseq_add_test(world_test)
skillseq_add_test(predicates_test)
skillseq_add_test(free_motion_test)
skillseq_add_test(config_test)
skillseq_add_test(determinism_test)
target_compile_definitions(determinism_test PRIVATE SKILLSEQ_CLI="$<TARGET_FILE:skillseq>")

# planning
skillseq_add_test(kinematics_test)
target_link_libraries(kinematics_test PRIVATE skillseq::planning)
skillseq_add_test(collision_test)
target_link_libraries(collision_test PRIVATE skillseq::planning)
skillseq_add_test(planner_test)
target_link_libraries(planner_test PRIVATE skillseq::planning ompl::ompl)
skillseq_add_test(reachability_test)
target_link_libraries(reachability_test PRIVATE skillseq::planning)

# skills: task files, skill instances and the symbolic planner
skillseq_add_test(task_definition_test)
target_link_libraries(task_definition_test PRIVATE skillseq::skills)
skillseq_add_test(rigid_carry_test)
target_link_libraries(rigid_carry_test PRIVATE skillseq::skills)
add_dependencies(determinism_test skillseq)

# bench: episode recording and the replay viewer
skillseq_add_test(recording_test)
target_link_libraries(recording_test PRIVATE skillseq_bench_record)
if(TARGET skillseq)
  target_compile_definitions(recording_test PRIVATE SKILLSEQ_CLI="$<TARGET_FILE:skillseq>")
  add_dependencies(recording_test skillseq)
endif()
if(TARGET skillseq)
  # Headless Chromium render of a recorded episode; exits 77 (skipped) without
  # chromium, python3 or the viewer bundle.
  add_test(NAME viewer_render_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_render_test.sh $<TARGET_FILE:skillseq>
                   ${SKILLSEQ_VIEWER_BUNDLE} ${CMAKE_CURRENT_BINARY_DIR}/viewer_render)
  set_tests_properties(viewer_render_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS heavy)
endif()

# skills
skillseq_add_test(skills_test)
target_link_libraries(skills_test PRIVATE skillseq::skills)

# bench: plan-bench's query set and planners on the real scene (runs the CLI too)
skillseq_add_test(planning_bench_test)
target_link_libraries(planning_bench_test PRIVATE skillseq_bench_experiment ompl::ompl)
target_compile_definitions(planning_bench_test PRIVATE SKILLSEQ_CLI="$<TARGET_FILE:skillseq>")
add_dependencies(planning_bench_test skillseq)
# The OMPL-log round trip through ompl_benchmark_statistics (ompl-demos) is its
# own entry, skipped (77) without the tool; the main entry leaves it out.
set_tests_properties(planning_bench_test PROPERTIES TIMEOUT 300
                     ENVIRONMENT "BOOST_TEST_RUN_FILTERS=!ompl_log_converts_to_a_sqlite_database")
add_test(NAME planning_bench_ompl_log_test
         COMMAND planning_bench_test --run_test=ompl_log_converts_to_a_sqlite_database --color_output=no)
set_tests_properties(planning_bench_ompl_log_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS heavy)

# learning: unit tests and toy-env runs (fast), then the real-env runs
skillseq_add_test(learning_test)
target_link_libraries(learning_test PRIVATE skillseq::learning)
target_compile_definitions(learning_test PRIVATE SKILLSEQ_CLI="$<TARGET_FILE:skillseq>")
add_dependencies(learning_test skillseq)
# every key of every shipped YAML mutated, and every subcommand with bad arguments
skillseq_add_test(config_fuzz_test)
target_link_libraries(config_fuzz_test PRIVATE skillseq_bench_experiment skillseq_bench_report)
target_compile_definitions(config_fuzz_test PRIVATE SKILLSEQ_CLI="$<TARGET_FILE:skillseq>"
                           SKILLSEQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(config_fuzz_test skillseq)
set_tests_properties(config_fuzz_test PROPERTIES TIMEOUT 900)
if(SKILLSEQ_SANITIZE)  # a third of the mutations (every third, per file): the release run takes them all
  set_tests_properties(config_fuzz_test PROPERTIES ENVIRONMENT SKILLSEQ_FUZZ_STRIDE=3)
endif()

# run provenance: revision and input hashes in config.yaml; stale runs refused (toy env CLI runs)
skillseq_add_test(provenance_test)
target_link_libraries(provenance_test PRIVATE skillseq::learning)
target_compile_definitions(provenance_test PRIVATE SKILLSEQ_CLI="$<TARGET_FILE:skillseq>"
                           SKILLSEQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(provenance_test skillseq)
set_tests_properties(provenance_test PROPERTIES TIMEOUT 300)

# the built-in defaults equal the shipped YAML files (scene, task, learner)
skillseq_add_test(defaults_test)
target_link_libraries(defaults_test PRIVATE skillseq::learning)
skillseq_add_test(learning_real_test)
target_link_libraries(learning_real_test PRIVATE skillseq::learning)
# "heavy": end-to-end runs on the real environment; the sanitizer build skips them
# (`make asan` runs ctest -LE heavy) to keep CI within its time budget.
# learning_test only runs the toy environment (~10 s) and stays in.
set_tests_properties(learning_real_test PROPERTIES TIMEOUT 600 LABELS heavy)

# learning baselines (PPO, task schema): toy-env and bandit runs, ~50 real-env skill calls
skillseq_add_test(baselines_test)
target_link_libraries(baselines_test PRIVATE skillseq::learning)
set_tests_properties(baselines_test PROPERTIES TIMEOUT 300)

# bench: the statistics module against known values (fast; in `make asan` too)
skillseq_add_test(statistics_test)
target_link_libraries(statistics_test PRIVATE skillseq_bench_report)

# bench: experiment aggregation, and `skillseq compare` on
# data/experiments/smoke.yaml (-j 1 vs -j 2, kill + resume, config errors)
skillseq_add_test(bench_test)
target_link_libraries(bench_test PRIVATE skillseq_bench_report)
target_compile_definitions(bench_test PRIVATE SKILLSEQ_CLI="$<TARGET_FILE:skillseq>"
                           SKILLSEQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_test skillseq)
set_tests_properties(bench_test PROPERTIES TIMEOUT 400 LABELS heavy)

# bench: `skillseq claims` on synthetic results directories (fast; runs the CLI for its exit codes)
skillseq_add_test(claims_test)
target_link_libraries(claims_test PRIVATE skillseq_bench_report)
target_compile_definitions(claims_test PRIVATE SKILLSEQ_CLI="$<TARGET_FILE:skillseq>")
add_dependencies(claims_test skillseq)

# chaos: `compare` on smoke.yaml killed (SIGKILL) at seeded random moments and
# restarted ends byte-identical to an uninterrupted run (heavy: a few minutes)
if(TARGET skillseq)
  add_test(NAME chaos_compare_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/chaos_compare.sh $<TARGET_FILE:skillseq> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/chaos_compare 7 8)
  set_tests_properties(chaos_compare_test PROPERTIES TIMEOUT 900 LABELS heavy)
endif()

# One run, one process: two compares on one directory, one job list twice by
# GNU parallel, a live and a killed lock holder, and a run's config.yaml as
# `train --config` (learning/run_lock.h; a minute, so the sanitizer build runs it too)
if(TARGET skillseq)
  add_test(NAME run_lock_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_lock_test.sh $<TARGET_FILE:skillseq> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/run_lock)
  set_tests_properties(run_lock_test PROPERTIES TIMEOUT 900)
endif()

# A real single-node Slurm runs docs/experiments.md's array script over a
# sweep, with one task scancel'led and resubmitted; skipped (77) without
# slurm-wlm, munge or root (heavy: about two minutes)
if(TARGET skillseq)
  add_test(NAME slurm_array_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:skillseq> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/slurm_array)
  set_tests_properties(slurm_array_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS heavy)
endif()

# The layout the docs promise: bench/ by role with an opening comment per file,
# OMPL only inside planning/ (grep over the sources; no build needed)
add_test(NAME layout_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout_test.sh ${PROJECT_SOURCE_DIR})

# README.md's quick start, run line by line as written (each finishes in seconds)
if(TARGET skillseq)
  add_test(NAME readme_quickstart_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_quickstart_test.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:skillseq> ${CMAKE_BINARY_DIR}/python ${CMAKE_CURRENT_BINARY_DIR}/readme_quickstart)
  set_tests_properties(readme_quickstart_test PROPERTIES TIMEOUT 600)
endif()

# The committed claims table and results.md's mapping tables regenerate from
# the committed runs in docs/results/ (about a second)
if(TARGET skillseq)
  add_test(NAME committed_results_check
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/committed_results_check.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:skillseq> ${CMAKE_CURRENT_BINARY_DIR}/committed_results)
endif()

# The task family: >= 10 shipped tasks, 1 to >= 8 skills, the expert >= 0.99
# on 100 scenes of each (about a minute)
if(TARGET skillseq)
  add_test(NAME tasks_expert_check
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tasks_expert_check.py $<TARGET_FILE:skillseq>)
  set_tests_properties(tasks_expert_check PROPERTIES TIMEOUT 600 LABELS heavy)
endif()

# A three-stage task from a temporary directory, no C++: compare (train and
# aggregate), eval, record and viewer on it (a few seconds)
if(TARGET skillseq)
  add_test(NAME task_family_e2e_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/task_family_e2e_test.sh $<TARGET_FILE:skillseq> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/task_family_e2e)
endif()

# Every method of the family benchmark on every shipped task at a tiny budget (~30 s)
if(TARGET skillseq)
  add_test(NAME family_smoke_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/family_smoke_test.sh $<TARGET_FILE:skillseq> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/family_smoke)
  set_tests_properties(family_smoke_test PROPERTIES LABELS heavy)
endif()

# The confirmatory claims study: its pre-registration was committed before any
# of its runs and is unchanged since (git history; skipped outside a clone)
add_test(NAME claims_confirm_check
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/claims_confirm_check.py ${PROJECT_SOURCE_DIR})
set_tests_properties(claims_confirm_check PROPERTIES SKIP_RETURN_CODE 77)

# The confirmatory statistics recomputed with scipy and rliable from the
# committed per-seed values (skipped where rliable is not installed)
if(TARGET skillseq AND SKILLSEQ_TEST_PYTHON)
  add_test(NAME claims_stats_check
           COMMAND ${SKILLSEQ_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/claims_stats_check.py ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:skillseq> ${CMAKE_CURRENT_BINARY_DIR}/claims_stats)
  set_tests_properties(claims_stats_check PROPERTIES SKIP_RETURN_CODE 77 LABELS python)
endif()

# docs/config-reference.md documents every key of the shipped scene, task and
# learner files, and no key they lack
add_test(NAME config_reference_check
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/config_reference_check.py ${PROJECT_SOURCE_DIR})

# every relative link and anchor in README.md and docs/ resolves
add_test(NAME docs_links_check COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_links_check.py ${PROJECT_SOURCE_DIR})
