# Level sources, the traction_level library (owned by the levels work): the level
# model, its loader and checks, the painted ground behind its grid, the
# checkpoint tracker and the driving line. No Box2D and no SDL in any of them.
target_sources(traction_level PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/level.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_checkpoints.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_drivability.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_driving_line.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_generate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_ground.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_io.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_save.cpp
  ${CMAKE_CURRENT_LIST_DIR}/level_validate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/track_shape.cpp)
