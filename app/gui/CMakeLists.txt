# app/gui/: the desktop app (sensegraph gui) as a static library the executable and the tests
# link: the platform adapter (GLFW window, headless OSMesa), Dear ImGui's backends, the
# editor / experiment / layout state, the panels and the script runner.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 3.3 REQUIRED)

# Dear ImGui's GLFW and OpenGL 3 backends, compiled from the source Debian's libimgui-dev ships
# (its libimgui.a holds prebuilt ones whose GL loader opens libGL.so.1 itself, which an OSMesa
# context cannot be reached through: STACK.md). The OpenGL 3 backend gets the project's glad
# loader (IMGUI_IMPL_OPENGL_LOADER_CUSTOM, glad's header forced in first), so ImGui's GL calls
# go wherever the current platform's loader points: glfwGetProcAddress or OSMesaGetProcAddress.
# Linked before libimgui.a, these objects define the backend symbols and the archive's copies
# are never pulled in.
find_path(IMGUI_BACKENDS_DIR imgui_impl_opengl3.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH REQUIRED)
add_library(sensegraph_imgui_backends STATIC
  ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
  ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp)
target_include_directories(sensegraph_imgui_backends PUBLIC /usr/include/imgui/backends)
target_link_libraries(sensegraph_imgui_backends PUBLIC PkgConfig::IMGUI sensegraph_gl glfw)
set_source_files_properties(${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;glad/gl.h")
# Third-party source: its warnings are not ours to fix (and -Werror must not stop on them).
target_compile_options(sensegraph_imgui_backends PRIVATE -w)

add_library(sensegraph_gui STATIC
  # state without drawing (unit-tested)
  app_settings.cpp
  editor.cpp
  experiment.cpp
  frame_info.cpp
  graph_layout_worker.cpp
  edge_filter.cpp
  graph_node_style.cpp
  graph_view_transform.cpp
  layout_alignment.cpp
  node_search.cpp
  messages.cpp
  motion_document.cpp
  panel_layout.cpp
  pose_drag.cpp
  sim_worker.cpp
  key_chord.cpp
  mouse_action.cpp
  mouse_gesture.cpp
  ui_script.cpp
  # platforms and the frame loop
  glfw_platform.cpp
  gui_main.cpp
  headless_platform.cpp
  imgui_session.cpp
  key_press.cpp
  mouse_press.cpp
  script_runner.cpp
  offscreen_texture.cpp
  # the app and its panels
  canvas_layer.cpp
  curve_axes.cpp
  curve_editor_panel.cpp
  dope_sheet_panel.cpp
  experiment_panel.cpp
  graph_panel.cpp
  node_thumbnails.cpp
  gui_app.cpp
  help_window.cpp
  menu_bar.cpp
  path_dialog.cpp
  file_browser.cpp
  graph_view_actions.cpp
  message_banner.cpp
  node_panel.cpp
  pose_panel.cpp
  transport_panel.cpp
  viewport_panel.cpp
  viewport_posing.cpp
  viewport_scene.cpp
  widget_names.cpp
)
target_include_directories(sensegraph_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sensegraph_gui
  PUBLIC sensegraph_render sensegraph_core sensegraph_keyframes sensegraph_imgui_backends
         PkgConfig::IMGUI glfw nlohmann_json::nlohmann_json Threads::Threads)
