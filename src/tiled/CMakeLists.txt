# traction::tiled — Tiled maps in and out (include/traction/tiled.hpp,
# docs/tiled.md). Pure functions on text above the level loader and writer;
# nlohmann-json stays private, as in the core.
find_package(ZLIB REQUIRED)  # tile layers saved as Base64 (zlib or gzip); Debian: zlib1g-dev
add_library(traction_tiled STATIC
  decimal.cpp
  tile_data.cpp
  tiled_export.cpp
  tiled_import.cpp)
add_library(traction::tiled ALIAS traction_tiled)
target_compile_definitions(traction_tiled PRIVATE TRACTION_BUILDING_LIBRARY)  # data_paths.hpp
set_target_properties(traction_tiled PROPERTIES EXPORT_NAME tiled OUTPUT_NAME traction_tiled)
target_include_directories(traction_tiled PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(traction_tiled
  PUBLIC traction::level
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB $<BUILD_INTERFACE:traction_build_flags>)

install(TARGETS traction_tiled
        EXPORT traction-tiledTargets  # the package's component "tiled"
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
