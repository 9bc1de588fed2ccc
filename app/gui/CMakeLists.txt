# app/gui/: the desktop app's parts that tests link against (issue 5).
add_library(sensegraph_gui STATIC
  motion_document.cpp
  sim_worker.cpp
  ui_script.cpp
)
target_include_directories(sensegraph_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sensegraph_gui PUBLIC sensegraph_render sensegraph_core sensegraph_keyframes)
