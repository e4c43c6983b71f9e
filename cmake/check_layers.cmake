# The include check of the layers (cmake/TractionLayers.cmake):
#   cmake -DROOT=<tree> [-DTABLE=<table>] [-DSTAMP=<file>] -P cmake/check_layers.cmake
# TABLE defaults to <tree>/cmake/layers.txt; STAMP is touched when the check
# passes (the build's traction_layers target). Exit 1 with one line a problem,
# file:line first.
cmake_minimum_required(VERSION 3.20)
include(${CMAKE_CURRENT_LIST_DIR}/TractionLayers.cmake)
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<tree> [-DTABLE=<table>] [-DSTAMP=<file>] -P check_layers.cmake")
endif()
if(NOT DEFINED TABLE)
  set(TABLE "${ROOT}/cmake/layers.txt")
endif()
traction_check_layer_includes("${ROOT}" "${TABLE}")
if(DEFINED STAMP)
  file(TOUCH "${STAMP}")
endif()
