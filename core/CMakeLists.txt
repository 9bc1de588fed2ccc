# core/: everything of the paper that is not drawing or UI. One library, in four parts, each
# folder with its own source list; includes point one way only (tests/check_include_layers.sh):
#   graph/      the graph of Sec. II            -> nothing else of core
#   robot/      URDF + side file -> RobotModel  -> keyframes
#   sim/        the ODE world, servos, sensors  -> robot
#   experiment/ runs, metrics, the protocol     -> sim + graph
# No GL, GLFW or ImGui here (render/ and app/ build on top of it).
add_library(sensegraph_core STATIC)
target_include_directories(sensegraph_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(sensegraph_core PRIVATE SG_SOURCE_DIR_FOR_ASSETS="${PROJECT_SOURCE_DIR}")
target_link_libraries(sensegraph_core
  PUBLIC sensegraph_keyframes Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::ODE Threads::Threads
  PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML2 PkgConfig::ASSIMP)
add_subdirectory(graph)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(experiment)
