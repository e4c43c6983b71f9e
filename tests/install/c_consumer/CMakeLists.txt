# A C program against the installed package (issue 31): the C API alone,
# traction::c (libtraction_c.so), in a project whose only language is C. It
# is examples/c_race.c: two AI cars race, the race is saved and restored into
# a second world, both end at one hash; a missing level is named.
cmake_minimum_required(VERSION 3.20)
project(traction_c_consumer LANGUAGES C)
find_package(traction 0.1 REQUIRED)
if(NOT TARGET traction::c)
  message(FATAL_ERROR "the package has no traction::c")
endif()
add_executable(c_race ${CMAKE_CURRENT_SOURCE_DIR}/../../../examples/c_race.c)
set_target_properties(c_race PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(c_race PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(c_race PRIVATE traction::c)
