// Keeping the graph view steady while a recording grows: every re-layout starts from scratch
// (Graphviz), so the new drawing may come out turned, mirrored or shifted against the last.
// Turning it back onto the previous one (a rigid 2D fit over the nodes both layouts have: the
// orthogonal Procrustes problem, reflections allowed) keeps the nodes the user was looking at
// roughly where they were. No scaling: node sizes are in points, and shrinking a layout would
// make its nodes overlap.
#pragma once

#include "render/graph_layout.h"

namespace sg {

// Moves every node of `layout` by the rotation (or reflection) and translation that best puts
// the nodes it shares with `previous` (by id) onto their previous places, and updates its
// bounds. Fewer than two shared nodes: only the translation of the shared one, or nothing.
// Edge curves are moved too.
void align_layout(GraphLayout& layout, const GraphLayout& previous);

// The bounding box of the node circles.
LayoutBox node_bounds(const GraphLayout& layout);

}  // namespace sg
