# The graph layer of Sec. II: sensory states and their normalisation, the state-transition
# graph, its recorder (II-A), pruning, the player (II-B), nearest-node search and the graph
# file. Pure algorithms: no simulation, no GUI.
target_sources(sensegraph_core PRIVATE
  decision.cpp
  dwell_histogram.cpp
  graph_compatibility.cpp
  graph_dot.cpp
  graph_file_read.cpp
  graph_file_write.cpp
  graph_player.cpp
  graph_pruning.cpp
  edge_shape.cpp
  graph_recorder.cpp
  heaviest_route.cpp
  kd_tree_index.cpp
  linear_scan_index.cpp
  motion_graph.cpp
  motor_command.cpp
  nearest_node_index.cpp
  node_centre_index.cpp
  normaliser.cpp
  online_learning.cpp
  replay_trace.cpp
  state_metric.cpp
  virtual_time_rule.cpp
)
