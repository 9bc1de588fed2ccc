# The robot: a URDF and its side file (servos, sensor errors) read into a RobotModel, with the
# checks that give bad robot files their file:line messages, and forward kinematics.
target_sources(sensegraph_core PRIVATE
  kinematics.cpp
  robot_loader.cpp
  robot_model.cpp
  robot_side_file.cpp
  urdf_number_check.cpp
  urdf_structure_check.cpp
)
