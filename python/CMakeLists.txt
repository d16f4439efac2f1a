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
set(_py_files __init__.py _spaces.py _env.py _world.py _vector.py _runs.py _registration.py wrappers.py)
foreach(f IN LISTS _py_files)
  configure_file(skillseq/${f} ${SKILLSEQ_PYTHON_DIR}/skillseq/${f} COPYONLY)
endforeach()

# pip install ./python (python/pyproject.toml, scikit-build-core sets SKBUILD):
# the wheel takes the .py files from python/skillseq/ and these from here. The
# package finds its data/ copy itself (skillseq/__init__.py sets SKILLSEQ_DATA).
if(SKBUILD)
  install(TARGETS _skillseq LIBRARY DESTINATION skillseq COMPONENT python)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION skillseq/data COMPONENT python)
endif()

if(SKILLSEQ_BUILD_TESTS)
  # The C++ side of the parity and overhead measurements: replays a seed and an
  # action list through learning::TaskEnvironment, one JSON line per step.
  add_executable(skillseq_replay tests/replay.cpp)
  target_link_libraries(skillseq_replay PRIVATE skillseq::learning skillseq::skills)

  # The pytest interpreter: the venv of `make deps` (Debian's python3, the one
  # the module is built for, with the pinned gymnasium, stable-baselines3 and
  # scikit-build-core of requirements-test.txt); without it, the module's own.
  set(SKILLSEQ_TEST_PYTHON "${Python3_EXECUTABLE}" CACHE FILEPATH "Interpreter of the pytest entries (make: .venv)")
  if(NOT EXISTS "${SKILLSEQ_TEST_PYTHON}")
    message(STATUS "skillseq: ${SKILLSEQ_TEST_PYTHON} missing (run `make deps`); pytest runs on ${Python3_EXECUTABLE}")
    set(SKILLSEQ_TEST_PYTHON "${Python3_EXECUTABLE}")
  endif()

  # One ctest entry per pytest file. NO_GYMNASIUM: a second entry with
  # gymnasium unimportable (tests/no_gymnasium/ first on the path), for the
  # package's own spaces and its promise to work without gymnasium.
  function(skillseq_add_pytest name)
    cmake_parse_arguments(PT "NO_GYMNASIUM" "TIMEOUT" "" ${ARGN})
    if(NOT PT_TIMEOUT)
      set(PT_TIMEOUT 300)
    endif()
    set(_variants python_${name})
    if(PT_NO_GYMNASIUM)
      list(APPEND _variants python_${name}_no_gymnasium)
    endif()
    foreach(test IN LISTS _variants)
      add_test(NAME ${test}
               COMMAND ${SKILLSEQ_TEST_PYTHON} -m pytest -q -p no:cacheprovider
                       ${CMAKE_CURRENT_SOURCE_DIR}/tests/${name}.py
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      # No __pycache__ in the source tree (the tests run from python/tests).
      set(_path "${SKILLSEQ_PYTHON_DIR}")
      if(test MATCHES "_no_gymnasium$")
        set(_path "${CMAKE_CURRENT_SOURCE_DIR}/tests/no_gymnasium:${_path}")
      endif()
      set(_env "PYTHONPATH=${_path}" "PYTHONDONTWRITEBYTECODE=1"
               "SKILLSEQ_REPLAY=$<TARGET_FILE:skillseq_replay>")
      if(TARGET skillseq)
        list(APPEND _env "SKILLSEQ_CLI=$<TARGET_FILE:skillseq>")
      endif()
      set_tests_properties(${test} PROPERTIES ENVIRONMENT "${_env}" TIMEOUT ${PT_TIMEOUT} LABELS python)
    endforeach()
  endfunction()
  skillseq_add_pytest(test_spaces NO_GYMNASIUM)
  skillseq_add_pytest(test_env NO_GYMNASIUM)
  skillseq_add_pytest(test_errors NO_GYMNASIUM)
  skillseq_add_pytest(test_vector)
  skillseq_add_pytest(test_train)
  skillseq_add_pytest(test_examples)
  skillseq_add_pytest(test_gymnasium)
  skillseq_add_pytest(test_task_family)
  skillseq_add_pytest(test_sb3)

  # pip install ./python into a fresh venv, imported from another directory
  # (heavy: the wheel's CMake build; its build tree is kept here, so a rerun
  # rebuilds only what changed).
  add_test(NAME python_pip_install_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install_test.sh ${SKILLSEQ_TEST_PYTHON}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pip_install)
  set_tests_properties(python_pip_install_test PROPERTIES TIMEOUT 1500 LABELS "python;heavy" PROCESSORS 2
                       SKIP_RETURN_CODE 77)
endif()
