sg_add_test(test_png_io test_png_io.cpp LIBS sensegraph_render)
sg_add_test(test_osmesa_context test_osmesa_context.cpp LIBS sensegraph_render)
sg_add_test(test_render_geometry test_render_geometry.cpp LIBS sensegraph_render)
sg_add_test(test_robot_render test_robot_render.cpp LIBS sensegraph_render)
# Runs the sensegraph executable itself.
sg_add_test(test_snapshot_command test_snapshot_command.cpp LIBS sensegraph_render)
target_compile_definitions(test_snapshot_command PRIVATE SG_SENSEGRAPH_EXE="$<TARGET_FILE:sensegraph>")
add_dependencies(test_snapshot_command sensegraph)
