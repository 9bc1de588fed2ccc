# The robot: a URDF and its side file (servos, sensor errors) read into a RobotModel, with the
# checks that give bad robot files their file:line messages, forward kinematics and the
# damped-least-squares IK of one chain (the viewport drags a hand or a foot with it).
target_sources(sensegraph_core PRIVATE
  chain_ik.cpp
  kinematics.cpp
  mesh_file.cpp
  robot_loader.cpp
  resource_path.cpp
  robot_model.cpp
  robot_side_file.cpp
  urdf_number_check.cpp
  urdf_structure_check.cpp
)
