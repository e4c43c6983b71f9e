# The layers, lowest first (docs/architecture.md; cmake/layers.txt maps every
# file to one): each a static library that links only the layers below it, so
# a call that runs back up does not link, and the layer check (the
# traction_layers target, the layers.check test) fails an include that does.

# traction_layer_library(<layer> <source>...): the static library of a layer,
# traction_<layer> (traction::<layer>), built with the project's warnings.
function(traction_layer_library layer)
  add_library(traction_${layer} STATIC ${ARGN})
  add_library(traction::${layer} ALIAS traction_${layer})
  set_target_properties(traction_${layer} PROPERTIES EXPORT_NAME ${layer} OUTPUT_NAME traction_${layer})
  target_link_libraries(traction_${layer} PRIVATE $<BUILD_INTERFACE:traction_build_flags>)
  # A library never registers a package data folder itself (data_paths.hpp):
  # the program that links it does, with the folder of the package it found.
  target_compile_definitions(traction_${layer} PRIVATE TRACTION_BUILDING_LIBRARY)
endfunction()

# traction::physics — the thesis's formulas as small pure functions.
# No Box2D, no SDL, no JSON: testable on its own (tests/physics).
traction_layer_library(physics
  physics/assists.cpp
  physics/braking.cpp
  physics/gearbox.cpp
  physics/resistance.cpp
  physics/rpm_model.cpp
  physics/straight_line.cpp
  physics/torque_curve.cpp
  physics/traction_budget.cpp
  physics/vehicle_dynamics.cpp
  physics/wheel_dynamics.cpp
  physics/differential.cpp
  physics/drivetrain.cpp
  physics/flight.cpp
  physics/turning.cpp
  physics/tyre_curve.cpp
  physics/aligning_moment.cpp
  physics/magic_formula.cpp
  physics/weight_transfer.cpp
  physics/portable_math.cpp)
target_include_directories(traction_physics PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(traction_physics PUBLIC cxx_std_17)

# traction::defs — what things are: surfaces and the Ground a vehicle asks,
# vehicles and engines and their loaders, data paths, limits, LoadError; and
# the strict JSON reader (src/json/) every loader above uses, privately.
traction_layer_library(defs
  defs/atomic_file.cpp
  defs/data_paths.cpp
  defs/ground.cpp
  defs/load_error.cpp
  defs/read_file.cpp
  defs/surface.cpp
  defs/vehicle_def.cpp
  defs/vehicle_io.cpp
  defs/version.cpp
  json/json_reader.cpp)
# The version, from project(VERSION) alone (include/traction/version.hpp).
set_source_files_properties(defs/version.cpp PROPERTIES COMPILE_DEFINITIONS "TRACTION_VERSION=\"${PROJECT_VERSION}\"")
target_include_directories(traction_defs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Where bundled data is found (include/traction/data_paths.hpp): the library
# knows only the prefix it was configured for; each program that links the
# build tree's targets registers the source tree's levels/, and the installed
# package's config gives its programs <prefix>/share/traction instead
# (cmake/tractionConfig.cmake.in), so an installed package never reads the tree.
target_compile_definitions(traction_defs
  PRIVATE TRACTION_CONFIGURED_DATA_DIR="${TRACTION_INSTALL_DATA_DIR}"
  INTERFACE $<BUILD_INTERFACE:TRACTION_PACKAGE_DATA_DIR="${TRACTION_SOURCE_DATA_DIR}">)
target_link_libraries(traction_defs
  PUBLIC traction_physics
  PRIVATE nlohmann_json::nlohmann_json)

# traction::level — the painted map (src/level/sources.cmake).
traction_layer_library(level)
include(${CMAKE_CURRENT_SOURCE_DIR}/level/sources.cmake)
target_include_directories(traction_level PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(traction_level
  PUBLIC traction_defs
  PRIVATE nlohmann_json::nlohmann_json)

# traction::world — the Box2D world a level or a Ground makes, the inputs it
# takes (input tapes: the world records them) and the states it reports.
# Box2D is private: no public header names it (pimpl).
traction_layer_library(world
  world/input_tape.cpp
  world/level_bodies.cpp
  world/state_bytes.cpp
  world/static_pairing.cpp
  world/static_pieces.cpp
  world/state_hash.cpp
  world/vehicle_runtime.cpp
  world/world.cpp)
target_include_directories(traction_world PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(traction_world
  PUBLIC traction_level
  PRIVATE box2d::box2d nlohmann_json::nlohmann_json)

# traction::driver — the racing AI: the racing line a level gives, the speed
# plan a car's data give along it, and the driver that races on them
# (docs/ai.md). Above the World (it reads it), below the replays (the race
# runner records it).
traction_layer_library(driver
  driver/racing_line.cpp
  driver/race_driver.cpp
  driver/recovery_path.cpp
  driver/driver_set.cpp
  driver/driver_state_bytes.cpp
  driver/speed_plan.cpp)
target_include_directories(traction_driver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(traction_driver PUBLIC traction_world)

# traction::race — a race's standings from a World: positions, laps, gaps,
# wrong way and off track, the nearest point on the track (docs/race.md).
# Above the driver (it may use the racing line), below the replays.
traction_layer_library(race
  race/standings.cpp)
target_include_directories(traction_race PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(traction_race PUBLIC traction_driver)

# traction::c — the C API (include/traction/traction.h, docs/c-api.md): one
# shared library, libtraction_c.so, with the core inside it (linked from the
# static layers, built position-independent) and only the traction_* symbols
# exported (a version script), so C, C#, Rust or Python's ctypes bind it.
# It finds its data in <libdir>/../share/traction, worked out from where the
# library is (the relative path below; no absolute path is compiled in).
file(RELATIVE_PATH traction_c_data_from_lib "${CMAKE_INSTALL_FULL_LIBDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/traction")
add_library(traction_c SHARED c/traction_c.cpp)
add_library(traction::c ALIAS traction_c)
set_target_properties(traction_c PROPERTIES EXPORT_NAME c OUTPUT_NAME traction_c
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/c/traction_c.map)
target_include_directories(traction_c PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(traction_c PRIVATE TRACTION_BUILDING_LIBRARY TRACTION_C_BUILDING
  TRACTION_C_DATA_FROM_LIB="${traction_c_data_from_lib}" TRACTION_C_VERSION="${PROJECT_VERSION}")
target_link_libraries(traction_c PRIVATE traction_race ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:traction_build_flags>)
target_link_options(traction_c PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/c/traction_c.map")
if(NOT TRACTION_SANITIZE)
  # Every symbol resolved in the library itself (a sanitized one takes the
  # sanitizers' runtime from the program that loads it).
  target_link_options(traction_c PRIVATE "LINKER:--no-undefined")
endif()

# traction::replay — replays, their io and runner, the autopilot and races.
traction_layer_library(replay
  replay/autopilot.cpp
  replay/race.cpp
  replay/replay_events.cpp
  replay/replay_io.cpp
  replay/replay_runner.cpp)
target_include_directories(traction_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(traction_replay
  PUBLIC traction_race
  PRIVATE nlohmann_json::nlohmann_json)

# traction::traction — what a game links: every layer above, from the
# definitions to the replays (and traction::physics under them), the race's
# standings among them. One target;
# Box2D and nlohmann-json stay private to the layers that use them.
add_library(traction_core INTERFACE)
add_library(traction::traction ALIAS traction_core)
set_target_properties(traction_core PROPERTIES EXPORT_NAME traction)
target_link_libraries(traction_core INTERFACE
  traction_physics traction_defs traction_level traction_world traction_driver traction_race traction_replay)

# traction::tiled — Tiled maps in and out (src/tiled/).
add_subdirectory(tiled)

# traction::netplay — online play over UDP with rollback (src/netplay/).
if(TRACTION_BUILD_NETPLAY)
  add_subdirectory(netplay)
endif()

# traction::render — the SDL2 offscreen renderer, its own library so the core
# stays free of SDL (src/render/, owned by the renderer work).
if(TRACTION_BUILD_RENDER)
  add_subdirectory(render)
endif()

# traction::editor — the level editor above the renderer (src/editor/).
if(TRACTION_BUILD_EDITOR)
  add_subdirectory(editor)
endif()

# The core of the package: what plain find_package(traction) gives (Box2D and
# nlohmann-json are all it needs). tiled, render and editor are components,
# each its own export set (CMakeLists.txt, cmake/tractionConfig.cmake.in).
install(TARGETS traction_physics traction_defs traction_level traction_world traction_driver traction_race
                traction_replay traction_c
                traction_core
        EXPORT tractionTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
