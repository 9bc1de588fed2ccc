#include "core/graph/node_centre_index.h"

#include <vector>

namespace sg {

std::unique_ptr<NearestNodeIndex> index_node_centres(const MotionGraph& graph, IndexKind kind) {
  auto index = make_nearest_node_index(kind, graph.normaliser().metric());
  std::vector<double> centres;
  centres.reserve(graph.node_count() * graph.normaliser().dimension());
  for (const Node& n : graph.nodes())
    centres.insert(centres.end(), n.centre.begin(), n.centre.end());
  index->add_many(centres);  // one build for a tree, rather than one insertion per node
  return index;
}

}  // namespace sg
