# Graphviz, fontconfig and Mesa keep some memory until exit (tests/render/lsan_third_party.supp).
set(SG_APP_TEST_ENV "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan_third_party.supp")
sg_add_test(test_app_ui_script test_ui_script.cpp LIBS sensegraph_gui)
sg_add_test(test_app_sim_worker test_sim_worker.cpp LIBS sensegraph_gui)
sg_add_test(test_app_motion_document test_motion_document.cpp LIBS sensegraph_gui)
sg_add_test(test_app_editor test_editor.cpp test_curve_axes.cpp LIBS sensegraph_gui)
sg_add_test(test_app_settings test_app_settings.cpp LIBS sensegraph_gui)
sg_add_test(test_app_file_browser test_file_browser.cpp LIBS sensegraph_gui)
sg_add_test(test_app_graph_view test_graph_view.cpp LIBS sensegraph_gui)
sg_add_test(test_app_graph_view_tools test_graph_view_tools.cpp LIBS sensegraph_gui)
sg_add_test(test_app_imgui_session test_imgui_session.cpp LIBS sensegraph_gui
  ENVIRONMENT ${SG_APP_TEST_ENV})
sg_add_test(test_app_graph_layout_worker test_graph_layout_worker.cpp LIBS sensegraph_gui
  ENVIRONMENT ${SG_APP_TEST_ENV})
# Runs the sensegraph executable itself: headless scripts, and once a GLFW window under Xvfb.
sg_add_test(test_app_gui test_gui_headless.cpp LIBS sensegraph_gui
  ENVIRONMENT ${SG_APP_TEST_ENV})
target_compile_definitions(test_app_gui PRIVATE SG_SENSEGRAPH_EXE="$<TARGET_FILE:sensegraph>")
add_dependencies(test_app_gui sensegraph)
# Runs the sensegraph executable on bad files and options: one line, exit code 2, nothing written.
sg_add_test(test_app_bad_input_commands test_bad_input_commands.cpp LIBS sensegraph_core
  ENVIRONMENT ${SG_APP_TEST_ENV})
target_compile_definitions(test_app_bad_input_commands PRIVATE
  SG_SENSEGRAPH_EXE="$<TARGET_FILE:sensegraph>")
add_dependencies(test_app_bad_input_commands sensegraph)
# sensegraph convert between JSON, Webots .motion and CSV.
sg_add_test(test_app_convert_command test_convert_command.cpp LIBS sensegraph_core
  ENVIRONMENT ${SG_APP_TEST_ENV})
target_compile_definitions(test_app_convert_command PRIVATE
  SG_SENSEGRAPH_EXE="$<TARGET_FILE:sensegraph>")
add_dependencies(test_app_convert_command sensegraph)
# Kills a headless edit session with SIGKILL and recovers its autosave in the next one.
sg_add_test(test_app_gui_crash_recovery test_gui_crash_recovery.cpp LIBS sensegraph_gui
  ENVIRONMENT ${SG_APP_TEST_ENV})
target_compile_definitions(test_app_gui_crash_recovery PRIVATE
  SG_SENSEGRAPH_EXE="$<TARGET_FILE:sensegraph>")
add_dependencies(test_app_gui_crash_recovery sensegraph)
# The viewport and the graph canvas are drawn only when what they show changed.
sg_add_test(test_app_redraw_on_change test_redraw_on_change.cpp LIBS sensegraph_gui
  ENVIRONMENT ${SG_APP_TEST_ENV})
target_compile_definitions(test_app_redraw_on_change PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Space pressed twice in one frame starts one play and pauses it.
sg_add_test(test_app_gui_transport test_gui_transport.cpp LIBS sensegraph_gui
  ENVIRONMENT ${SG_APP_TEST_ENV})
target_compile_definitions(test_app_gui_transport PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The script's mouse through Dear ImGui's input, on the app in-process: keys, box, sliders,
# camera, graph nodes, the path dialog.
sg_add_test(test_app_gui_mouse test_gui_mouse.cpp LIBS sensegraph_gui
  ENVIRONMENT ${SG_APP_TEST_ENV})
target_compile_definitions(test_app_gui_mouse PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The engines that hand jobs to GNU parallel and to Slurm (a one-node cluster started by the
# test as root, tests/slurm/one_node_cluster.sh), against the local engine's results. One at a
# time: each test process starts its own cluster, and they would share the machine's munged.
sg_add_test(test_app_job_engines test_job_engines.cpp LIBS sensegraph_core RESOURCE_LOCK slurm)
target_compile_definitions(test_app_job_engines PRIVATE
  SG_SENSEGRAPH_EXE="$<TARGET_FILE:sensegraph>")
add_dependencies(test_app_job_engines sensegraph)
# Posing in the 3D viewport, keying the simulated posture and the onion skin, in the headless app.
sg_add_test(test_app_viewport_posing test_viewport_posing.cpp LIBS sensegraph_gui
  ENVIRONMENT ${SG_APP_TEST_ENV})
target_compile_definitions(test_app_viewport_posing PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The graph view's tools in the running app, by their pixels.
sg_add_test(test_app_graph_view_app test_graph_view_app.cpp LIBS sensegraph_gui
  ENVIRONMENT ${SG_APP_TEST_ENV})
target_compile_definitions(test_app_graph_view_app PRIVATE SG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
