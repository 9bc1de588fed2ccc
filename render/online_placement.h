// Where Fig. 4 draws the states a replay met only online: next to the offline node nearest to
// each of them in the normalised sensory space (the node the player would have measured it
// against), on the first free spot of a lattice spiralling out from that node. Offline nodes
// keep their places exactly, so the five panels share one offline layout.
//
// Deterministic and overlap-free by construction, and no Graphviz engine runs: neato with
// pinned offline nodes spread 1,000 online states over a drawing three times the size of the
// offline graph, and its overlap removal aborted the process on coincident start positions.
#pragma once

#include "core/graph/motion_graph.h"
#include "render/graph_layout.h"

namespace sg {

// The nearest Offline node to node id of graph (ties: the lowest id), by the graph's metric.
// graph must hold at least one offline node.
NodeId nearest_offline_node(const MotionGraph& graph, NodeId id);

// A layout of every node of trace: offline nodes where offline_layout has them, online nodes
// beside their nearest offline node, at least one node diameter plus gap_pt apart from every
// other node. Throws std::invalid_argument unless every Offline node of the trace has a
// placement in offline_layout. The offline edges keep offline_layout's curves; the edges met
// online get none (drawn straight).
GraphLayout place_online_nodes(const MotionGraph& trace, const GraphLayout& offline_layout,
                               double gap_pt = 4);

}  // namespace sg
