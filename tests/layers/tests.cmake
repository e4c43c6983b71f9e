# The layer checks (cmake/TractionLayers.cmake, docs/architecture.md): the
# tree keeps its layers, and each check fails where it must, on a tiny tree
# that breaks the rules on purpose (tests/layers/fixture/).
set(layer_check ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set(layer_fixture ${CMAKE_CURRENT_LIST_DIR}/fixture)

add_test(NAME layers.check COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${layer_check})

# The include check on the fixture: exit 1, each problem named at file:line.
function(layer_fixture_case name output)
  add_test(NAME layers.fixture.${name}
    COMMAND ${CMAKE_COMMAND} -DCOMMAND=${CMAKE_COMMAND} "-DARGS=-DROOT=${layer_fixture}|-P|${layer_check}"
      -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=${output}" -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
endfunction()
layer_fixture_case(public_header_up
  "include/fixture/low.hpp:4: low -> high: includes \"fixture/high.hpp\" (include/fixture/high.hpp), but low may include only low")
layer_fixture_case(private_header_up
  "src/low/low.cpp:5: low -> high: includes \"high/high_impl.hpp\" (src/high/high_impl.hpp)")
layer_fixture_case(file_without_layer "src/stray/stray.cpp: belongs to no layer")
# Those three and no more: the includes that run down or stay put pass.
layer_fixture_case(only_those "layer check: 3 problem(s) in 7 files")

# The link check on the fixture's project: configuring it fails.
add_test(NAME layers.fixture.link_up
  COMMAND ${CMAKE_COMMAND} -DCOMMAND=${CMAKE_COMMAND}
    "-DARGS=-S|${layer_fixture}|-B|${CMAKE_CURRENT_BINARY_DIR}/layer_fixture|-G|${CMAKE_GENERATOR}|-DTRACTION_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=fixture_low (low) links fixture_high (high): low may use only low"
    -P ${PROJECT_SOURCE_DIR}/tests/expect_exit.cmake)
