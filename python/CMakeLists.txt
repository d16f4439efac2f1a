# The Python package `skillseq`: the _skillseq extension (pybind11) and the
# plain-Python files, assembled in ${CMAKE_BINARY_DIR}/python/skillseq so that
# PYTHONPATH=build/python finds it. Built for ${Python3_EXECUTABLE} (Debian's
# /usr/bin/python3 unless Python3_EXECUTABLE says otherwise).
set(SKILLSEQ_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "Where the Python package is assembled")

# pybind11 adds -flto unless this is defined; the libraries are not LTO-built,
# so it only slows the link (and warns about serial LTRANS jobs).
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_skillseq MODULE
  src/module.cpp
  src/task_overrides.cpp
)
target_include_directories(_skillseq PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(_skillseq PRIVATE SKILLSEQ_VERSION="${PROJECT_VERSION}")
# The recorder (`env.record`) comes from bench/record/.
target_link_libraries(_skillseq PRIVATE skillseq_bench_record skillseq::learning skillseq::skills skillseq::world
                      yaml-cpp)
set_target_properties(_skillseq PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SKILLSEQ_PYTHON_DIR}/skillseq)
# The static libraries' symbols stay inside the module: calls between them bind
# directly (no PLT or interposition), as in the executables, and cannot clash
# with another extension's.
target_link_options(_skillseq PRIVATE -Wl,--exclude-libs,ALL)

# Plain-Python files: copied at configure time (CMake re-runs when one changes).
set(_py_files __init__.py _spaces.py _env.py _world.py _vector.py _runs.py)
foreach(f IN LISTS _py_files)
  configure_file(skillseq/${f} ${SKILLSEQ_PYTHON_DIR}/skillseq/${f} COPYONLY)
endforeach()

if(SKILLSEQ_BUILD_TESTS)
  # The C++ side of the parity and overhead measurements: replays a seed and an
  # action list through learning::TaskEnvironment, one JSON line per step.
  add_executable(skillseq_replay tests/replay.cpp)
  target_link_libraries(skillseq_replay PRIVATE skillseq::learning skillseq::skills)

  # One ctest entry per pytest file, run by the interpreter the module is built for.
  function(skillseq_add_pytest name)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/${name}.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    # No __pycache__ in the source tree (the tests run from python/tests).
    set(_env "PYTHONPATH=${SKILLSEQ_PYTHON_DIR}" "PYTHONDONTWRITEBYTECODE=1"
             "SKILLSEQ_REPLAY=$<TARGET_FILE:skillseq_replay>")
    if(TARGET skillseq)
      list(APPEND _env "SKILLSEQ_CLI=$<TARGET_FILE:skillseq>")
    endif()
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 300 LABELS python)
  endfunction()
  skillseq_add_pytest(test_spaces)
  skillseq_add_pytest(test_env)
  skillseq_add_pytest(test_errors)
  skillseq_add_pytest(test_vector)
  skillseq_add_pytest(test_train)
  skillseq_add_pytest(test_examples)
endif()
