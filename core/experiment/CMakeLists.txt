# Experiments of Sec. III: runs (a simulation, a source of servo targets, observers), their
# metrics and results, servo noise eta(v) (III-C), parallel runs and the paper's protocol.
target_sources(sensegraph_core PRIVATE
  graph_runs.cpp
  metrics.cpp
  open_loop_run.cpp
  paper_protocol.cpp
  parallel_runs.cpp
  run_meter.cpp
  run_result.cpp
  servo_noise.cpp
)
