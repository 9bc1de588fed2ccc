# render/: drawing what core/ exposes — images and PNG files, graph colouring; the OpenGL robot
# and terrain renderer, the OSMesa offscreen context, Graphviz figures and plots (issue 4).
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

add_library(sensegraph_render STATIC
  hsv_color.cpp
  image.cpp
  png_io.cpp
)
target_include_directories(sensegraph_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sensegraph_render PUBLIC sensegraph_core PRIVATE PkgConfig::LIBPNG)
