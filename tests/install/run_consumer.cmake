# Installs the build into a scratch prefix, then configures, builds and runs
# consumer projects that find_package(traction) against it (issue 11):
#
#   MODE=core        tests/install/consumer: the core alone, with SDL2, SDL2_image,
#                    PNG and ZLIB disabled, so a config that looked for them fails;
#                    the data must come from the scratch prefix (the source
#                    levels/ is named nowhere in the installed libraries or the
#                    consumer), an unknown level lists every folder searched, and
#                    a moved prefix still finds its data.
#   MODE=render      tests/install/render_consumer: COMPONENTS render tiled (and
#                    editor with WITH_EDITOR=ON), drawing a level picture.
#   MODE=c           tests/install/c_consumer: a C program (C99, the only
#                    language of its project) against traction::c, the C API's
#                    shared library; its data from the prefix.
#   MODE=components  configure-only: a component whose dependency is missing (or,
#                    with WITH_RENDER=OFF, that was not built), an optional one,
#                    the package found twice, and a component that does not exist.
#
# Nothing outside WORK_DIR is touched: the source tree stays as it is, so this
# runs beside every other test (ctest -j).
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${TRACTION_BINARY_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
# The same compiler and sanitizer flags as the build under test (CONSUMER_FLAGS
# holds them "|"-separated).
string(REPLACE "|" " " flags "${CONSUMER_FLAGS}")
string(REPLACE "|" " " link_flags "${CONSUMER_LINK_FLAGS}")  # (more for links only)
# A program run here sees no $TRACTION_DATA_DIR unless a step sets it.
unset(ENV{TRACTION_DATA_DIR})

# configure(<source> <build> <result-var> <output-var> [-D...]): configures a
# consumer against CMAKE_PREFIX_PATH ${prefix_path}.
function(configure source build result output)
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${source}" -B "${build}"
                          -G "${CMAKE_GENERATOR}" "-DCMAKE_PREFIX_PATH=${prefix_path}"
                          "-DCMAKE_CXX_COMPILER=${CONSUMER_CXX_COMPILER}" "-DCMAKE_C_COMPILER=${CONSUMER_C_COMPILER}"
                          "-DCMAKE_CXX_FLAGS=${flags}" "-DCMAKE_C_FLAGS=${flags}" "-DCMAKE_EXE_LINKER_FLAGS=${flags} ${link_flags}" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${result} "${rc}" PARENT_SCOPE)
  set(${output} "${out}${err}" PARENT_SCOPE)
endfunction()

# build_consumer(<source> <build> [-D...]): configures (must succeed) and builds.
function(build_consumer source build)
  configure("${source}" "${build}" rc out ${ARGN})
  if(rc)
    message(FATAL_ERROR "configuring ${source} failed: ${rc}\n${out}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build "${build}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(rc)
    message(FATAL_ERROR "building ${source} failed: ${rc}\n${out}")
  endif()
endfunction()

# run(<program> <expected-exit> <output-var> [args...]): runs in WORK_DIR.
function(run program expect output)
  execute_process(COMMAND "${program}" ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${program} ${ARGN}: exit ${rc}\n${out}${err}")
  if(NOT rc STREQUAL "${expect}")
    message(FATAL_ERROR "${program} exited ${rc}, expected ${expect}")
  endif()
  set(${output} "${out}" PARENT_SCOPE)
endfunction()

function(expect_in text what)
  string(FIND "${text}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected \"${what}\" in:\n${text}")
  endif()
endfunction()

# not_in_file(<file> <string>): the file (a binary too) never holds the string.
function(not_in_file file string)
  string(REGEX REPLACE "([][+.*?()^$|\\])" "\\\\\\1" pattern "${string}")
  file(STRINGS "${file}" hits REGEX "${pattern}")
  if(hits)
    message(FATAL_ERROR "${file} names ${string}")
  endif()
endfunction()

set(prefix_path "${prefix}")
if(MODE STREQUAL "core")
  # The core needs none of the components' packages: each is disabled, and
  # find_package of a disabled package finds nothing.
  set(no_render_packages -DCMAKE_DISABLE_FIND_PACKAGE_SDL2=ON -DCMAKE_DISABLE_FIND_PACKAGE_SDL2_image=ON
      -DCMAKE_DISABLE_FIND_PACKAGE_PNG=ON -DCMAKE_DISABLE_FIND_PACKAGE_ZLIB=ON
      -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON)
  build_consumer("${CONSUMER_SOURCE_DIR}" "${WORK_DIR}/build" ${no_render_packages})
  set(consumer "${WORK_DIR}/build/consumer")

  # The source tree's levels/ is out of reach: neither the installed
  # libraries nor the consumer name it, so only the prefix can give the data.
  file(GLOB_RECURSE libraries "${prefix}/libtraction*.a")
  if(NOT libraries)
    message(FATAL_ERROR "no libtraction*.a under ${prefix}")
  endif()
  foreach(f ${libraries} "${consumer}")
    not_in_file("${f}" "${SOURCE_LEVELS_DIR}")
  endforeach()

  # The licence is installed, and the package says which it is.
  file(READ "${prefix}/share/doc/traction/LICENSE" licence)
  expect_in("${licence}" "MIT License")
  # (the consumer's configure stops unless traction_LICENSE is MIT and its file exists)

  run("${consumer}" 0 out)
  expect_in("${out}" "buggy 2200 kg")
  expect_in("${out}" "data: ${prefix}/share/traction/city.json")

  # A name found nowhere lists every folder searched, the prefix's among them.
  run("${consumer}" 2 out atlantis)
  expect_in("${out}" "atlantis.json: no bundled level of that name (bundled: city, offroad, snow; searched ")
  expect_in("${out}" "${prefix}/share/traction")
  expect_in("${out}" "${WORK_DIR}/share/traction")  # the program's own prefix
  expect_in("${out}" "TRACTION_DATA_DIR")
  set(ENV{TRACTION_DATA_DIR} "${WORK_DIR}/elsewhere")
  run("${consumer}" 2 out atlantis)
  expect_in("${out}" "; searched ${WORK_DIR}/elsewhere, ")
  unset(ENV{TRACTION_DATA_DIR})

  # The prefix moved: a consumer configured against it finds the data there.
  set(moved "${WORK_DIR}/moved")
  file(RENAME "${prefix}" "${moved}")
  set(prefix_path "${moved}")
  build_consumer("${CONSUMER_SOURCE_DIR}" "${WORK_DIR}/build_moved" ${no_render_packages})
  run("${WORK_DIR}/build_moved/consumer" 0 out)
  expect_in("${out}" "data: ${moved}/share/traction/city.json")
  # The first consumer's prefix is gone: $TRACTION_DATA_DIR points it at the data.
  run("${consumer}" 2 out)
  set(ENV{TRACTION_DATA_DIR} "${moved}/share/traction")
  run("${consumer}" 0 out)
  expect_in("${out}" "data: ${moved}/share/traction/city.json")
  unset(ENV{TRACTION_DATA_DIR})

elseif(MODE STREQUAL "c")
  # A C program against the C API's shared library: the data from the prefix
  # (the library finds <libdir>/../share/traction from where it is), the
  # source tree named nowhere in it.
  build_consumer("${CONSUMER_SOURCE_DIR}" "${WORK_DIR}/build")
  file(GLOB_RECURSE shared "${prefix}/libtraction_c.so*")
  if(NOT shared)
    message(FATAL_ERROR "no libtraction_c.so under ${prefix}")
  endif()
  foreach(f ${shared})
    not_in_file("${f}" "${SOURCE_LEVELS_DIR}")
  endforeach()
  run("${WORK_DIR}/build/c_race" 0 out)
  expect_in("${out}" "the same after 1800 ticks: state hash ")
  expect_in("${out}" "a missing level: status 2 (TRACTION_NOT_FOUND is 2): ")
  expect_in("${out}" "atlantis")
  expect_in("${out}" "${prefix}/share/traction")  # among the folders it searched

elseif(MODE STREQUAL "render")
  build_consumer("${CONSUMER_SOURCE_DIR}" "${WORK_DIR}/build" "-DWITH_EDITOR=${WITH_EDITOR}")
  run("${WORK_DIR}/build/render_consumer" 0 out "${WORK_DIR}/level.png")
  expect_in("${out}" "drew City to ")
  expect_in("${out}" "video: 4 frames")
  if(NOT EXISTS "${WORK_DIR}/level.png" OR NOT EXISTS "${WORK_DIR}/level.png.mp4")
    message(FATAL_ERROR "no level.png or level.png.mp4")
  endif()
  if(WITH_EDITOR)
    expect_in("${out}" "editor: City, undo left a redo")
  endif()
  # The installed tool: a headless command in `traction` itself, one that
  # draws handed to libexec/traction-render, its video through the plugin.
  run("${prefix}/bin/traction" 0 out list levels)
  expect_in("${out}" "city ")
  run("${prefix}/bin/traction" 0 out render city --out "${WORK_DIR}/tool_city")
  if(NOT EXISTS "${WORK_DIR}/tool_city/level.png")
    message(FATAL_ERROR "the installed traction render wrote no level.png:\n${out}")
  endif()
  run("${prefix}/bin/traction" 0 out render "${prefix}/share/traction/replays/city_lap.json" --video
      "${WORK_DIR}/tool.mp4" --size 64x32 --fps 5 --preset ultrafast)
  expect_in("${out}" "tool.mp4: ")

elseif(MODE STREQUAL "components")
  # A tiny project per case, written here.
  function(case name find expect_rc expect_text)
    set(dir "${WORK_DIR}/${name}")
    file(WRITE "${dir}/CMakeLists.txt"
      "cmake_minimum_required(VERSION 3.20)\nproject(${name} LANGUAGES CXX)\n${find}\n"
      "message(STATUS \"render found: \${traction_render_FOUND}\")\n"
      "if(TARGET traction::render)\n  message(STATUS \"traction::render is defined\")\nendif()\n")
    configure("${dir}" "${dir}/build" rc out ${ARGN})
    message("${name}: exit ${rc}\n${out}")
    if(expect_rc EQUAL 0 AND rc)
      message(FATAL_ERROR "${name}: configuring failed")
    elseif(NOT expect_rc EQUAL 0 AND NOT rc)
      message(FATAL_ERROR "${name}: configuring should have failed")
    endif()
    expect_in("${out}" "${expect_text}")
    if(case_unexpected)
      string(FIND "${out}" "${case_unexpected}" at)
      if(NOT at EQUAL -1)
        message(FATAL_ERROR "${name}: \"${case_unexpected}\" in the output")
      endif()
    endif()
  endfunction()
  if(WITH_RENDER)
    # Render asked for, SDL2 missing: a clear failure naming what is missing.
    case(render_without_sdl "find_package(traction REQUIRED COMPONENTS render)" 1
         "The component \"render\" needs SDL2, not found." -DCMAKE_DISABLE_FIND_PACKAGE_SDL2=ON)
    # Optional: the core is found, render is not, and its target is not defined.
    set(case_unexpected "traction::render is defined")
    case(optional_render_without_sdl "find_package(traction REQUIRED OPTIONAL_COMPONENTS render)" 0
         "render found: FALSE" -DCMAKE_DISABLE_FIND_PACKAGE_SDL2=ON)
    unset(case_unexpected)
    # Found twice, the second time with a component (a game and a library of
    # it): the core is not defined again, the component is added.
    case(core_then_render "find_package(traction REQUIRED)\nfind_package(traction REQUIRED COMPONENTS render)" 0
         "traction::render is defined")
  else()
    # Built with -DTRACTION_BUILD_RENDER=OFF: render is not in the package.
    case(render_not_built "find_package(traction REQUIRED COMPONENTS render)" 1
         "The component \"render\" was not built into this package (installed: tiled).")
    set(case_unexpected "traction::render is defined")
    case(optional_render_not_built "find_package(traction REQUIRED OPTIONAL_COMPONENTS render)" 0
         "render found: FALSE")
    unset(case_unexpected)
  endif()
  # A component traction does not have.
  case(unknown_component "find_package(traction REQUIRED COMPONENTS warp_drive)" 1
       "traction has no component \"warp_drive\"")
  # The editor implies render.
  if(WITH_EDITOR)
    case(editor_without_sdl "find_package(traction REQUIRED COMPONENTS editor)" 1
         "The component \"editor\" needs the render component" -DCMAKE_DISABLE_FIND_PACKAGE_SDL2=ON)
  endif()
else()
  message(FATAL_ERROR "MODE must be core, render, c or components")
endif()
