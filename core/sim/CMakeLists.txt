# The simulation: one ODE world with one robot on one terrain, its servos and sensors
# (encoders, FSRs), the conditions of Sec. III-B, and ODE's process-wide state.
target_sources(sensegraph_core PRIVATE
  condition.cpp
  ode_random.cpp
  ode_robot.cpp
  ode_runtime.cpp
  ode_terrain.cpp
  simulation.cpp
  terrain.cpp
  torso_frame.cpp
)
