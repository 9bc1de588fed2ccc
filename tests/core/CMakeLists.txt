sg_add_test(test_core_robot test_robot_loader.cpp LIBS sensegraph_core)
sg_add_test(test_core_physics test_physics.cpp LIBS sensegraph_core)
sg_add_test(test_core_determinism test_determinism.cpp LIBS sensegraph_core)
sg_add_test(test_core_metrics test_metrics.cpp test_conditions.cpp LIBS sensegraph_core)
sg_add_test(test_core_crawl test_crawl.cpp LIBS sensegraph_core)
sg_add_test(test_core_graph_runs test_graph_runs.cpp LIBS sensegraph_core)
sg_add_test(test_core_more_motions test_more_motions.cpp LIBS sensegraph_core)
# ODE's state after an internal error is left allocated on purpose (ode_failed_step.supp).
sg_add_test(test_core_blow_up test_blow_up.cpp LIBS sensegraph_core
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/ode_failed_step.supp")
sg_add_test(test_core_servo_noise test_servo_noise.cpp LIBS sensegraph_core)
sg_add_test(test_core_golden_state_hash test_golden_state_hash.cpp LIBS sensegraph_core)
sg_add_test(test_core_paper_report test_paper_report.cpp LIBS sensegraph_core)
sg_add_test(test_core_run_loop test_run_loop.cpp LIBS sensegraph_core)
