// The nearest-node index over the centres of a graph's nodes, in node-id order: what the
// recorder (to extend a graph) and the player (to replay it) search, built in one place.
#pragma once

#include <memory>

#include "core/graph/motion_graph.h"
#include "core/graph/nearest_node_index.h"

namespace sg {

std::unique_ptr<NearestNodeIndex> index_node_centres(const MotionGraph& graph, IndexKind kind);

}  // namespace sg
