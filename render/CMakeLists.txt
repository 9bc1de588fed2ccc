# render/: drawing what core/ exposes — graph colouring now; OpenGL robot and terrain drawing,
# the OSMesa offscreen context and Graphviz layout build on it (issue 4).
add_library(sensegraph_render STATIC
  hsv_color.cpp
)
target_include_directories(sensegraph_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sensegraph_render PUBLIC sensegraph_core)
