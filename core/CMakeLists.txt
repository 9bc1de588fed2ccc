# core/: robot description, ODE simulation, sensors, conditions, metrics, graph and experiments.
# No GL, GLFW or ImGui here (render/ and app/ build on top of it).
add_library(sensegraph_core STATIC
  condition.cpp
  graph_runs.cpp
  kinematics.cpp
  metrics.cpp
  ode_random.cpp
  ode_robot.cpp
  ode_runtime.cpp
  open_loop_run.cpp
  paper_protocol.cpp
  parallel_runs.cpp
  robot_loader.cpp
  robot_model.cpp
  robot_side_file.cpp
  run_meter.cpp
  run_result.cpp
  simulation.cpp
  terrain.cpp
  urdf_number_check.cpp
  urdf_structure_check.cpp
)
target_include_directories(sensegraph_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(sensegraph_core PRIVATE SG_SOURCE_DIR_FOR_ASSETS="${PROJECT_SOURCE_DIR}")
target_link_libraries(sensegraph_core
  PUBLIC sensegraph_keyframes Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::ODE Threads::Threads
  PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML2)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/graph/CMakeLists.txt)
  add_subdirectory(graph)
endif()
