// Which edges the graph view shows: all, or those at least as heavy as a minimum weight (the
// times the transition was taken), or those that carry at least a minimum share of their tail
// node's outgoing weight (a node's rare branches hidden, its usual ones kept, however often
// the node itself was passed). Pure, so it is tested without a window.
#pragma once

#include <vector>

#include "core/graph/motion_graph.h"

namespace sg {

struct EdgeFilter {
  enum class By { Weight, Share };
  By by = By::Weight;
  double minimum = 0;  // weight (By::Weight), or share in [0, 1] (By::Share)

  bool hides_nothing() const { return minimum <= 0; }
  bool operator==(const EdgeFilter&) const = default;
};

// One flag per edge of graph, in edge order: true where the edge is shown.
std::vector<bool> shown_edges(const MotionGraph& graph, const EdgeFilter& filter);

}  // namespace sg
