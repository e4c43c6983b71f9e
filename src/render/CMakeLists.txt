# traction::render (placeholder until the renderer lands).
add_library(traction_render STATIC render_placeholder.cpp)
add_library(traction::render ALIAS traction_render)
target_link_libraries(traction_render PUBLIC traction::traction)
