// Pruning before replay (Sec. II-B): "leaving a single outgoing edge from every node (the one
// with the highest weight) and storing just the mode instead of the complete waiting time
// statistics". Replay then needs no per-node choice at all.
#pragma once

#include "core/graph/motion_graph.h"

namespace sg {

// A copy of graph with, for every node, only its heaviest out-edge among those whose head is
// later in the cycle than the node itself (the virtual-time rule, virtual_time_rule.h; ties go
// to the edge created first; edges never taken are dropped). An edge back in time would be
// refused by the player anyway, and keeping it could drop the forward edge the motion needs.
// The kept edge's histogram is replaced by a single bin at its mode holding the edge's whole
// weight, so that weight and histogram total still agree. Nodes are kept as they are, with their
// ids; edges are renumbered in their original order. The result is marked pruned.
MotionGraph prune(const MotionGraph& graph);

// What a replay plays (the paper prunes first): graph itself when it is already pruned, else
// prune(graph).
MotionGraph prune_unless_pruned(const MotionGraph& graph);

}  // namespace sg
