// What the graph view's search field finds: a node by its id ("12", "#12") or the nodes whose
// time is nearest to a time ("t=0.8", "0.8s", "800ms", or a number with a decimal point,
// "0.8"; node ids are whole numbers). Times are taken around the period when the motion has
// one (1.6 s in a 1.5 s cycle is 0.1 s, and 1.45 s is 0.1 s from 0.05 s); node times lie in
// the cycle. Every node as near as the nearest, within a microsecond, is found: several
// hypercubes are often made at one sample. Pure, so it is tested without a window.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/graph/motion_graph.h"

namespace sg {

struct NodeSearch {
  std::vector<NodeId> nodes;  // found, in id order; empty when nothing matched
  std::string message;        // what was found, or why nothing was ("no node 99: ...")
};

NodeSearch search_nodes(const MotionGraph& graph, std::string_view query);

}  // namespace sg
