// Reading a finished Graphviz layout back into the plain data of graph_layout.h. Internal to
// render/ (it takes Graphviz types).
#pragma once

#include "render/graph_layout.h"
#include "render/graphviz_session.h"

namespace sg {

// ND_coord and the node's size, converted from inches to points.
NodePlacement placement_of(Agnode_t* node, NodeId id);
// The edge's first Bezier piece (Graphviz splits an edge only around clusters); empty when the
// engine routed no curve.
EdgeCurve curve_of(Agedge_t* edge, NodeId from, NodeId to);
// GD_bb: covers nodes, edges, labels and the graph's own label.
LayoutBox bounds_of(Agraph_t* graph);

}  // namespace sg
