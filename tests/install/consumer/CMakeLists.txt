# A game that links only the core: plain find_package(traction). The test
# configures it with SDL2, SDL2_image, PNG and ZLIB disabled
# (CMAKE_DISABLE_FIND_PACKAGE_<name>), so a config that looked for them fails.
cmake_minimum_required(VERSION 3.20)
project(traction_consumer LANGUAGES CXX)
find_package(traction 0.1 REQUIRED)
foreach(target traction::render traction::tiled traction::editor)
  if(TARGET ${target})
    message(FATAL_ERROR "${target} is defined, but no component was asked for")
  endif()
endforeach()
message(STATUS "traction_DATA_DIR: ${traction_DATA_DIR}")
if(NOT traction_LICENSE STREQUAL "MIT" OR NOT EXISTS "${traction_LICENSE_FILE}")
  message(FATAL_ERROR "traction_LICENSE '${traction_LICENSE}', file '${traction_LICENSE_FILE}'")
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE traction::traction)
