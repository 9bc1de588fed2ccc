# Tests of the graph layer (core/graph): each file checks one part against behaviour worked
# out by hand in its comments.
sg_add_test(test_graph_normaliser test_normaliser.cpp LIBS sensegraph_core)
sg_add_test(test_graph_dwell_histogram test_dwell_histogram.cpp LIBS sensegraph_core)
sg_add_test(test_graph_edge_shape test_edge_shape.cpp LIBS sensegraph_core)
sg_add_test(test_graph_recorder test_graph_recorder.cpp LIBS sensegraph_core)
sg_add_test(test_graph_pruning test_graph_pruning.cpp LIBS sensegraph_core)
sg_add_test(test_graph_player test_graph_player.cpp LIBS sensegraph_core)
sg_add_test(test_graph_replay_trace test_replay_trace.cpp LIBS sensegraph_core)
sg_add_test(test_graph_nearest_node_index test_nearest_node_index.cpp LIBS sensegraph_core)
sg_add_test(test_graph_file test_graph_file.cpp LIBS sensegraph_core)
sg_add_test(test_graph_dot test_graph_dot.cpp LIBS sensegraph_core)
sg_add_test(test_graph_virtual_time_rule test_virtual_time_rule.cpp LIBS sensegraph_core)
sg_add_test(test_graph_decisions test_decisions.cpp LIBS sensegraph_core)
