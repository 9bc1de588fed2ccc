# Graphviz, pango and fontconfig keep some memory until exit: see lsan_third_party.supp.
set(SG_RENDER_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_third_party.supp")

sg_add_test(test_png_io test_png_io.cpp LIBS sensegraph_render)
sg_add_test(test_graph_layout test_graph_layout.cpp LIBS sensegraph_render
  ENVIRONMENT ${SG_RENDER_TEST_ENV})
sg_add_test(test_online_placement test_online_placement.cpp LIBS sensegraph_render)
sg_add_test(test_graph_figures test_graph_figures.cpp LIBS sensegraph_render PkgConfig::TINYXML2
  ENVIRONMENT ${SG_RENDER_TEST_ENV})
sg_add_test(test_figure_region test_figure_region.cpp LIBS sensegraph_render)
sg_add_test(test_scene_picture test_scene_picture.cpp LIBS sensegraph_render)
sg_add_test(test_plots test_plots.cpp LIBS sensegraph_render PkgConfig::TINYXML2
  ENVIRONMENT ${SG_RENDER_TEST_ENV})
sg_add_test(test_decision_figure test_decision_figure.cpp LIBS sensegraph_render PkgConfig::TINYXML2
  ENVIRONMENT ${SG_RENDER_TEST_ENV})
sg_add_test(test_sweep_figure test_sweep_figure.cpp LIBS sensegraph_render PkgConfig::TINYXML2
  ENVIRONMENT ${SG_RENDER_TEST_ENV})
sg_add_test(test_paper_figures test_paper_figures.cpp LIBS sensegraph_render
  ENVIRONMENT ${SG_RENDER_TEST_ENV})
# Runs the sensegraph executable itself (which inherits the environment).
sg_add_test(test_figures_command test_figures_command.cpp LIBS sensegraph_render
  ENVIRONMENT ${SG_RENDER_TEST_ENV})
target_compile_definitions(test_figures_command PRIVATE SG_SENSEGRAPH="$<TARGET_FILE:sensegraph>")
add_dependencies(test_figures_command sensegraph)
# Runs the sensegraph executable itself: a tiny sweep, a few seconds.
sg_add_test(test_sweep_command test_sweep_command.cpp LIBS sensegraph_render
  ENVIRONMENT ${SG_RENDER_TEST_ENV})
target_compile_definitions(test_sweep_command PRIVATE SG_SENSEGRAPH="$<TARGET_FILE:sensegraph>")
add_dependencies(test_sweep_command sensegraph)
sg_add_test(test_osmesa_context test_osmesa_context.cpp LIBS sensegraph_render)
sg_add_test(test_render_geometry test_render_geometry.cpp LIBS sensegraph_render)
sg_add_test(test_link_pick test_link_pick.cpp LIBS sensegraph_render)
sg_add_test(test_shadow_region test_shadow_region.cpp LIBS sensegraph_render)
sg_add_test(test_robot_render test_robot_render.cpp LIBS sensegraph_render)
# Runs the sensegraph executable itself.
sg_add_test(test_snapshot_command test_snapshot_command.cpp LIBS sensegraph_render)
target_compile_definitions(test_snapshot_command PRIVATE SG_SENSEGRAPH_EXE="$<TARGET_FILE:sensegraph>")
add_dependencies(test_snapshot_command sensegraph)
# Edges routed as splines by neato in a child process, read back from their "pos" attribute.
sg_add_test(test_edge_splines test_edge_splines.cpp LIBS sensegraph_render
  ENVIRONMENT ${SG_RENDER_TEST_ENV})
