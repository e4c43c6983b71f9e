# The Python package's tests (pytest, python3-pytest), one ctest test per
# file, run by Debian's interpreter against build/python. They skip (ctest
# reports "Not Run", not a failure) only when that Python lacks pytest or
# numpy; with tools/build.sh's packages installed they run.
set(python_tests core env vector rl hardening sweep)
if(TRACTION_SANITIZE)
  # ASan's slowdown: the Dask sweep (worker processes) and the examples stay
  # in the plain build; every other pytest file runs on the instrumented module.
  list(REMOVE_ITEM python_tests sweep)
endif()

# The sanitizer build: the module is instrumented, Python is not, so the ASan
# runtime (with UBSan's) is preloaded; CPython's own allocations at exit are
# not leaks of ours. The generated-track tests take 3 seeds a style there
# (TRACTION_TEST_SEEDS), not 30: ASan's slowdown on 90 AI laps.
set(python_env)
if(TRACTION_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(python_env "LD_PRELOAD=${asan_runtime}" "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=1"
      "TRACTION_TEST_SEEDS=3")
  set(python_env_sh "LD_PRELOAD='${asan_runtime}' ASAN_OPTIONS=detect_leaks=0 ")
endif()

foreach(t IN LISTS python_tests)
  add_test(NAME python.${t}
    COMMAND ${CMAKE_COMMAND} -E env ${python_env}
            "PYTHONPATH=${TRACTION_PYTHON_DIR}"
            "TRACTION_CLI=$<TARGET_FILE:traction_cli>"
            "TRACTION_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
            "PYTHONDONTWRITEBYTECODE=1"
            ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.py"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(python.${t} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS python)
endforeach()

if(TEST python.sweep)
  set_tests_properties(python.sweep PROPERTIES RUN_SERIAL TRUE)  # its cluster wants both cores
endif()
set_tests_properties(python.rl PROPERTIES TIMEOUT 400)  # 90 AI laps on generated tracks, two at a time

# The examples run as they are (examples/python/), when this Python has what they import.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, distributed"
                RESULT_VARIABLE python_examples_missing OUTPUT_QUIET ERROR_QUIET)
if(python_examples_missing EQUAL 0 AND NOT TRACTION_SANITIZE)
  foreach(example hello race_loop braking_sweep)
    add_test(NAME python.example.${example}
      COMMAND ${CMAKE_COMMAND} -E env ${python_env} "PYTHONPATH=${TRACTION_PYTHON_DIR}" "PYTHONDONTWRITEBYTECODE=1"
              ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/examples/python/${example}.py"
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(python.example.${example} PROPERTIES TIMEOUT 120 LABELS python)
  endforeach()
  set_tests_properties(python.example.braking_sweep PROPERTIES RUN_SERIAL TRUE)
else()
  message(STATUS "traction Python package: the examples' tests need numpy and distributed in ${Python3_EXECUTABLE}")
endif()

# The CEM baseline trains for a few iterations on generated tracks and must
# improve (examples/python/train_cem.py --quick; numpy only, under a minute).
if(NOT TRACTION_SANITIZE)
add_test(NAME python.example.train_cem
  COMMAND ${CMAKE_COMMAND} -E env ${python_env} "PYTHONPATH=${TRACTION_PYTHON_DIR}" "PYTHONDONTWRITEBYTECODE=1"
          ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/examples/python/train_cem.py" --quick
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python.example.train_cem PROPERTIES TIMEOUT 120 LABELS python)
endif()

# `cmake --install` puts an importable package under a prefix that finds its
# data there (not in the source tree).
add_test(NAME python.install
  COMMAND sh -c "rm -rf python_install && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix python_install >/dev/null && cd / && ${python_env_sh}PYTHONPATH='${CMAKE_CURRENT_BINARY_DIR}/python_install/${TRACTION_PYTHON_INSTALL_DIR}' '${Python3_EXECUTABLE}' -c \"import traction; assert '/python_install/' in traction.__file__; assert any(d.endswith('python_install/share/traction') for d in traction.data_dirs()), traction.data_dirs(); assert '${TRACTION_SOURCE_DATA_DIR}' not in traction.data_dirs(); print(traction.load_level('snow').name, traction.run_replay('${TRACTION_SOURCE_DATA_DIR}/replays/snow_lap.json')['state_hash'])\""
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python.install PROPERTIES TIMEOUT 120 LABELS python)
