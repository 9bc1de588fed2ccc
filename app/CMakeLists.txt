# app/: the sensegraph executable — command-line subcommands and the desktop app (sensegraph gui).
add_subdirectory(gui)
add_executable(sensegraph
  cli_args.cpp
  cmd_convert.cpp
  cmd_figures.cpp
  cmd_gui.cpp
  cmd_inspect.cpp
  cmd_noise_study.cpp
  cmd_paper.cpp
  cmd_play.cpp
  cmd_record.cpp
  cmd_replay.cpp
  cmd_snapshot.cpp
  cmd_sweep.cpp
  cmd_run_job.cpp
  cmd_tune_noise.cpp
  engine_options.cpp
  learn_options.cpp
  cmd_timestep_study.cpp
  cmd_disturbance_study.cpp
  cmd_learn_study.cpp
  main.cpp
  progress_bar.cpp
  sim_options.cpp
  study_options.cpp
)
# Not a unity build: every subcommand's file names its own option table kOptions and its
# command kCommand, the convention that makes the files read alike.
set_target_properties(sensegraph PROPERTIES UNITY_BUILD OFF)
target_include_directories(sensegraph PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sensegraph PRIVATE sensegraph_gui sensegraph_render sensegraph_core sensegraph_keyframes)
