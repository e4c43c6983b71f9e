# The Python package `traction` (docs/python.md): the extension module
# traction._traction (pybind11) and the pure-Python modules beside it, put
# together in ${PROJECT_BINARY_DIR}/python/traction/ so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import traction"
# works after a plain build; `cmake --install` installs the package for the
# system's Python. Debian 12: python3-dev, python3-pybind11, python3-numpy.
#
# The interpreter: /usr/bin/python3 when it exists (Debian's, which has
# Debian's packages; a pyenv shim first on PATH has none), or
# -DPython3_EXECUTABLE=... .
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the traction package is built for")
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "traction Python package: skipped (no Python 3 with its headers: python3-dev)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET HINTS /usr/lib/cmake/pybind11)
if(NOT pybind11_FOUND)
  message(STATUS "traction Python package: skipped (no pybind11: python3-pybind11)")
  return()
endif()
message(STATUS "traction Python package: for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

set(TRACTION_PYTHON_DIR "${PROJECT_BINARY_DIR}/python" CACHE INTERNAL "")
set(package_dir "${TRACTION_PYTHON_DIR}/traction")

pybind11_add_module(traction_python MODULE NO_EXTRAS  # no LTO: its serial-compilation note is a warning
  src/module.cpp
  src/core_bindings.cpp
  src/env_bindings.cpp
  src/picture_bindings.cpp
  src/race_env.cpp
  src/window_bindings.cpp)
set_target_properties(traction_python PROPERTIES
  OUTPUT_NAME _traction
  LIBRARY_OUTPUT_DIRECTORY "${package_dir}")
# No package data folder compiled in (data_paths.hpp): the Python side gives
# it, the source tree's levels/ from the build tree and share/traction once
# installed (traction/_paths.py, written below for each).
target_compile_definitions(traction_python PRIVATE TRACTION_BUILDING_LIBRARY)
target_include_directories(traction_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(SDL2 REQUIRED)  # render_mode="human"'s window (window_bindings.cpp)
target_link_libraries(traction_python PRIVATE traction::traction traction::render SDL2::SDL2 traction_build_flags)
# pybind11's own headers are not warning-clean under -Wshadow/-Wconversion:
# they come in as system headers.
target_include_directories(traction_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS} ${Python3_INCLUDE_DIRS})

set(python_sources
  traction/__init__.py
  traction/env.py
  traction/sweep.py
  traction/_traction.pyi
  traction/py.typed)
set(copied)
foreach(f IN LISTS python_sources)
  add_custom_command(OUTPUT "${TRACTION_PYTHON_DIR}/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/${f}" "${TRACTION_PYTHON_DIR}/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${f}"
    VERBATIM)
  list(APPEND copied "${TRACTION_PYTHON_DIR}/${f}")
endforeach()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/paths_build.py.in"
  "# Written by CMake: where this build of the package finds the bundled data.\nDATA_DIR = \"@data_dir@\"\n")
set(data_dir "${TRACTION_SOURCE_DATA_DIR}")
configure_file("${CMAKE_CURRENT_BINARY_DIR}/paths_build.py.in" "${package_dir}/_paths.py" @ONLY)
add_custom_target(traction_python_files ALL DEPENDS ${copied})
add_dependencies(traction_python traction_python_files)

# Installed for the system's Python: <prefix>/lib/python3.X/dist-packages on
# Debian (on sys.path for /usr/local), site-packages elsewhere.
if(Python3_SITEARCH MATCHES "dist-packages")
  set(site dist-packages)
else()
  set(site site-packages)
endif()
set(TRACTION_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${site}"
  CACHE STRING "Where cmake --install puts the traction Python package (relative to the prefix)")
# The installed package finds <prefix>/share/traction from where it is, so
# `cmake --install --prefix P` (or a moved prefix) still finds its data.
if(IS_ABSOLUTE "${TRACTION_PYTHON_INSTALL_DIR}")
  set(installed_paths "DATA_DIR = \"${TRACTION_INSTALL_DATA_DIR}\"\n")
else()
  file(RELATIVE_PATH data_from_package "/prefix/${TRACTION_PYTHON_INSTALL_DIR}/traction"
       "/prefix/${CMAKE_INSTALL_DATADIR}/traction")
  set(installed_paths "import os\n\nDATA_DIR = os.path.normpath(os.path.join(os.path.dirname(__file__), \"${data_from_package}\"))\n")
endif()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py"
  "# Written by CMake: where the installed package finds the bundled data (<prefix>/share/traction).\n${installed_paths}")
install(TARGETS traction_python LIBRARY DESTINATION "${TRACTION_PYTHON_INSTALL_DIR}/traction" COMPONENT python)
foreach(f IN LISTS python_sources)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/${f}" DESTINATION "${TRACTION_PYTHON_INSTALL_DIR}/traction" COMPONENT python)
endforeach()
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py" DESTINATION "${TRACTION_PYTHON_INSTALL_DIR}/traction" COMPONENT python)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
