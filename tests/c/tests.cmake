# The C API (include/traction/traction.h, docs/c-api.md): Python's ctypes
# binds the shared library libtraction_c.so with nothing but the header's
# types (examples.c_race is its C program, install.c_consumer the same
# against the installed package). Not in the sanitizer build: a sanitized
# library needs the sanitizers' runtime preloaded into Python.
if(NOT TRACTION_SANITIZE)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME c.ctypes_smoke
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/ctypes_smoke.py $<TARGET_FILE:traction_c>)
    # The build tree's library has no share/traction beside it.
    set_tests_properties(c.ctypes_smoke PROPERTIES ENVIRONMENT "TRACTION_DATA_DIR=${PROJECT_SOURCE_DIR}/levels"
      PASS_REGULAR_EXPRESSION "ctypes smoke test passed")
  endif()
endif()
