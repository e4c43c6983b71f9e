# The Python package's tests (pytest, python3-pytest), one ctest test per
# file, run by Debian's interpreter against build/python. They skip (ctest
# reports "Not Run", not a failure) only when that Python lacks pytest or
# numpy; with tools/build.sh's packages installed they run.
set(python_tests core env vector)
foreach(t IN LISTS python_tests)
  add_test(NAME python.${t}
    COMMAND ${CMAKE_COMMAND} -E env
            "PYTHONPATH=${TRACTION_PYTHON_DIR}"
            "TRACTION_CLI=$<TARGET_FILE:traction_cli>"
            "TRACTION_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
            "PYTHONDONTWRITEBYTECODE=1"
            ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.py"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(python.${t} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS python)
endforeach()

