cmake_minimum_required(VERSION 3.20)
project(traction VERSION 0.1.0
        DESCRIPTION "Top-down vehicle dynamics on painted ground surfaces, on Box2D"
        LANGUAGES CXX C)  # C: the C API's example and tests (traction/traction.h)

# Everything comes from Debian 12's packages: no FetchContent, no downloads.
option(TRACTION_BUILD_TOOLS "Build the traction command-line tool" ON)
option(TRACTION_BUILD_RENDER "Build the SDL2 renderer (traction::render) and the render/play commands" ON)
# Online play (traction::netplay, traction netplay, play --host/--join; docs/netplay.md): ENet from libenet-dev.
option(TRACTION_BUILD_NETPLAY "Build the netplay layer (traction::netplay) and the netplay commands" ON)
option(TRACTION_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
# The Python package (python/, docs/python.md): skipped with a message when
# Python's headers or pybind11 are missing. In the sanitizer build it is
# instrumented too, and its tests run with the ASan runtime preloaded into
# Debian's (uninstrumented) Python (python/tests/CMakeLists.txt).
option(TRACTION_BUILD_PYTHON "Build the Python package traction (pybind11) into build/python" ON)
include(CMakeDependentOption)
cmake_dependent_option(TRACTION_BUILD_EDITOR
  "Build the level editor (traction::editor, traction edit; Dear ImGui from libimgui-dev)" ON
  "TRACTION_BUILD_RENDER" OFF)
# The sanitizer build (tools/sanitize.sh): AddressSanitizer and
# UndefinedBehaviorSanitizer, float-cast-overflow included, on every target;
# with TRACTION_BUILD_FUZZERS (clang only) the libFuzzer targets in fuzz/.
option(TRACTION_SANITIZE "Build everything with -fsanitize=address,undefined,float-cast-overflow" OFF)
option(TRACTION_BUILD_FUZZERS "Build the libFuzzer targets (clang) and run each as a test" OFF)
set(TRACTION_FUZZ_SECONDS 30 CACHE STRING "How long each fuzz test fuzzes, s")
include(CTest)  # BUILD_TESTING, default ON

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TractionWarnings)
include(TractionLayers)

set(TRACTION_SANITIZER_FLAGS "")
if(TRACTION_SANITIZE)
  list(APPEND TRACTION_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow
       -fno-sanitize-recover=all -fno-omit-frame-pointer)
endif()
if(TRACTION_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRACTION_BUILD_FUZZERS needs clang (CXX=clang++-14)")
  endif()
  # Coverage for libFuzzer in everything the targets link.
  list(APPEND TRACTION_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
endif()
add_compile_options(${TRACTION_SANITIZER_FLAGS})
add_link_options(${TRACTION_SANITIZER_FLAGS})

find_package(box2d 2.4 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# Bundled data (vehicles, engines, levels): found in the source tree when run
# from a build, in share/traction when installed (src/defs/data_paths.cpp).
set(TRACTION_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/levels")
set(TRACTION_INSTALL_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/traction")

# The video plugin (src/render/video_ffmpeg.cpp, opened with dlopen when a
# video is written): built into build/LIBDIR/traction, on the RUNPATH of
# every binary of the build tree so each finds it; installed to
# LIBDIR/traction, which the installed tool has on its RUNPATH ($ORIGIN).
set(TRACTION_VIDEO_PLUGIN_RELDIR "${CMAKE_INSTALL_LIBDIR}/traction")
set(TRACTION_VIDEO_PLUGIN_BUILD_DIR "${PROJECT_BINARY_DIR}/${TRACTION_VIDEO_PLUGIN_RELDIR}")
if(TRACTION_BUILD_RENDER)
  list(APPEND CMAKE_BUILD_RPATH "${TRACTION_VIDEO_PLUGIN_BUILD_DIR}")
endif()

add_subdirectory(src)
if(TRACTION_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(TRACTION_BUILD_PYTHON AND TRACTION_BUILD_RENDER)
  add_subdirectory(python)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()
if(TRACTION_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TRACTION_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# The layers keep their order (docs/architecture.md, cmake/layers.txt): no
# layer's target links a higher one (checked now), and no file includes a
# higher layer's header (checked by every build, and by the test layers.check).
traction_check_layer_links(${CMAKE_CURRENT_SOURCE_DIR}/cmake/layers.txt)
traction_add_layer_check(${CMAKE_CURRENT_SOURCE_DIR}/cmake/layers.txt)

# ---- install and package config ------------------------------------------
# The core (traction::traction and its layers) is one export set; each
# component is another, installed only when built: find_package(traction)
# gives the core and needs only Box2D and nlohmann-json, find_package(traction
# COMPONENTS render) also finds SDL2 and what the renderer links
# (cmake/tractionConfig.cmake.in; the install.* tests build consumers of both).
set(TRACTION_INSTALLED_COMPONENTS tiled)
set(header_excludes "")
if(TRACTION_BUILD_RENDER)
  list(APPEND TRACTION_INSTALLED_COMPONENTS render)
else()
  list(APPEND header_excludes PATTERN render EXCLUDE)
endif()
if(TRACTION_BUILD_EDITOR)
  list(APPEND TRACTION_INSTALLED_COMPONENTS editor)
else()
  list(APPEND header_excludes PATTERN editor EXCLUDE)
endif()
set(TRACTION_CONFIG_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/traction)
install(DIRECTORY include/traction DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${header_excludes})
install(DIRECTORY levels/ DESTINATION ${CMAKE_INSTALL_DATADIR}/traction)
# The project's own code is MIT-licensed (LICENSE), as Box2D is: the licence
# goes with every install, where a packager and a game's credits look for it.
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/traction)
install(EXPORT tractionTargets
        NAMESPACE traction::
        DESTINATION ${TRACTION_CONFIG_INSTALL_DIR})
foreach(component ${TRACTION_INSTALLED_COMPONENTS})
  install(EXPORT traction-${component}Targets
          NAMESPACE traction::
          DESTINATION ${TRACTION_CONFIG_INSTALL_DIR})
endforeach()
include(CMakePackageConfigHelpers)
# The data folder relative to the prefix: the config makes it absolute from
# where it finds itself, so a moved prefix still finds its data.
set(TRACTION_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/traction)
configure_package_config_file(cmake/tractionConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/tractionConfig.cmake"
  INSTALL_DESTINATION ${TRACTION_CONFIG_INSTALL_DIR}
  PATH_VARS TRACTION_DATA_INSTALL_DIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/tractionConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/tractionConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/tractionConfigVersion.cmake"
        DESTINATION ${TRACTION_CONFIG_INSTALL_DIR})
