# render/: drawing what core/ exposes — images and PNG files, graph colouring, the paper's
# figures (Graphviz for the graphs, cairo for the plots); the OpenGL robot and terrain renderer
# and the OSMesa offscreen context.
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc libcgraph)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# The OpenGL 3.3 core loader, generated at build time by Debian's python3-glad (glad 2) from
# the Khronos XML it ships (--reproducible: no download). Every GL call in render/ goes through
# it: one executable links libGL (GLFW window) and libOSMesa (headless), and direct GL calls
# then reach the wrong library (STACK.md, "One binary, two kinds of context"). Extensions:
# only KHR_debug (core in 4.3, handy to diagnose a context); add here what a backend needs.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(SG_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${SG_GLAD_DIR}/src/gl.c ${SG_GLAD_DIR}/include/glad/gl.h
         ${SG_GLAD_DIR}/include/KHR/khrplatform.h
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --extensions GL_KHR_debug --out-path ${SG_GLAD_DIR}
          --reproducible --quiet c
  COMMENT "Generating the OpenGL 3.3 core loader (glad)"
  VERBATIM)
add_library(sensegraph_gl STATIC ${SG_GLAD_DIR}/src/gl.c)
target_include_directories(sensegraph_gl PUBLIC ${SG_GLAD_DIR}/include)
set_target_properties(sensegraph_gl PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(sensegraph_render STATIC
  # images, colours
  hsv_color.cpp
  image.cpp
  png_io.cpp
  time_hue.cpp
  # the OpenGL robot and terrain renderer, the offscreen context
  camera.cpp
  gl_loader.cpp
  gpu_mesh.cpp
  limb_chains.cpp
  link_pick.cpp
  mesh_data.cpp
  osmesa_context.cpp
  posture_image.cpp
  posture_thumbnails.cpp
  render_target.cpp
  robot_camera.cpp
  robot_renderer.cpp
  scene_colors.cpp
  scene_picture.cpp
  shader_program.cpp
  screen_rect.cpp
  shadow_footprint.cpp
  shadow_map.cpp
  shape_bounds.cpp
  simulation_scene.cpp
  terrain_geometry.cpp
  tile_batch.cpp
  tile_mesh.cpp
  # the paper's figures: Graphviz graphs, cairo plots
  cairo_output.cpp
  decision_figure.cpp
  decision_shares.cpp
  figure_legend.cpp
  figure_region.cpp
  graph_figure_render.cpp
  graph_figures.cpp
  graph_layout.cpp
  edge_splines.cpp
  graphviz_readback.cpp
  graphviz_session.cpp
  online_placement.cpp
  paper_figures.cpp
  path_figure.cpp
  plot_axes.cpp
  posture_sketch.cpp
  sweep_figure.cpp
  line_chart.cpp
  tune_noise_figures.cpp
  sensor_noise_figures.cpp
  sweep_plot_data.cpp
  velocity_bars.cpp
  velocity_results.cpp
  velocity_series.cpp
)
target_include_directories(sensegraph_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sensegraph_render
  PUBLIC sensegraph_core sensegraph_gl
  PRIVATE PkgConfig::LIBPNG PkgConfig::GVC PkgConfig::CAIRO PkgConfig::OSMESA)
