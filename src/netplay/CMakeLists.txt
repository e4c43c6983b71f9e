# traction::netplay — online play over UDP (include/traction/netplay/,
# docs/netplay.md): the wire format, the race behind a small game interface,
# prediction and rollback, time sync, the seeded link simulator, and the host
# and client over ENet. Above replay and driver (it runs RaceDrivers as bots
# and for `--ai`), no SDL. ENet is private: no public header names it.
# Debian 12: libenet-dev (pkg-config name libenet).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ENET REQUIRED IMPORTED_TARGET libenet)
add_library(traction_netplay STATIC
  game.cpp
  link_sim.cpp
  peer.cpp
  rollback.cpp
  time_sync.cpp
  transport.cpp
  wire.cpp)
add_library(traction::netplay ALIAS traction_netplay)
target_compile_definitions(traction_netplay PRIVATE TRACTION_BUILDING_LIBRARY)  # data_paths.hpp
set_target_properties(traction_netplay PROPERTIES EXPORT_NAME netplay OUTPUT_NAME traction_netplay)
target_include_directories(traction_netplay PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(traction_netplay
  PUBLIC traction::replay
  PRIVATE PkgConfig::ENET $<BUILD_INTERFACE:traction_build_flags>)
