# render/: drawing what core/ exposes — images and PNG files, graph colouring, the paper's
# figures (Graphviz for the graphs, cairo for the plots); the OpenGL robot and terrain renderer
# and the OSMesa offscreen context come with issue 4.
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc libcgraph)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(sensegraph_render STATIC
  cairo_output.cpp
  figure_legend.cpp
  figure_region.cpp
  graph_figure_render.cpp
  graph_figures.cpp
  graph_layout.cpp
  graphviz_readback.cpp
  graphviz_session.cpp
  hsv_color.cpp
  image.cpp
  online_placement.cpp
  paper_figures.cpp
  path_figure.cpp
  plot_axes.cpp
  png_io.cpp
  posture_sketch.cpp
  time_hue.cpp
  velocity_bars.cpp
  velocity_results.cpp
  velocity_series.cpp
)
target_include_directories(sensegraph_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sensegraph_render
  PUBLIC sensegraph_core
  PRIVATE PkgConfig::LIBPNG PkgConfig::GVC PkgConfig::CAIRO)
