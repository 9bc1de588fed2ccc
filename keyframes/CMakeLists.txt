# Key-frame motions: the data model, sampling q(t), the JSON motion file format and undoable
# edit operations. Deliberately free of simulation and GUI dependencies so that tools and tests
# can use it on their own.
add_subdirectory(io)
add_library(sensegraph_keyframes STATIC
  angle_units.cpp
  edit_history.cpp
  interpolation.cpp
  key_range_edit.cpp
  mirror.cpp
  motion.cpp
  motion_csv.cpp
  motion_edit.cpp
  motion_edit_checks.cpp
  motion_interchange.cpp
  motion_parse.cpp
  motion_validate.cpp
  motion_write.cpp
  robot_joint_names.cpp
  pose_decimation.cpp
  unkeyed_joints.cpp
  webots_motion.cpp
)
# The parent of this directory, so that includes read "keyframes/motion.h" whichever project
# (the sensegraph tree or a stand-alone build) adds this directory.
target_include_directories(sensegraph_keyframes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sensegraph_keyframes PUBLIC sensegraph_io Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_features(sensegraph_keyframes PUBLIC cxx_std_20)
