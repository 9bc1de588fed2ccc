# Experiments of Sec. III: runs (a simulation, a source of servo targets, observers), their
# metrics and results, servo noise eta(v) (III-C), parallel runs and the paper's protocol.
target_sources(sensegraph_core PRIVATE
  com_trail.cpp
  decision_log.cpp
  graph_player_source.cpp
  graph_recorder_observer.cpp
  graph_runs.cpp
  kneeling_checks.cpp
  keyframe_source.cpp
  metrics.cpp
  noisy_transition_source.cpp
  online_learning_study.cpp
  open_loop_run.cpp
  paper_protocol.cpp
  paper_report.cpp
  parallel_runs.cpp
  run_loop.cpp
  run_meter.cpp
  run_result.cpp
  sweep.cpp
  job_spec.cpp
  noise_tuning.cpp
  job_run.cpp
  job_engine.cpp
  job_tasks.cpp
  local_engine.cpp
  parallel_engine.cpp
  slurm_engine.cpp
  subprocess.cpp
  sweep_parameters.cpp
  servo_noise.cpp
  sign_test.cpp
  timestep_study.cpp
)
