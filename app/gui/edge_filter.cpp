#include "app/gui/edge_filter.h"

namespace sg {

std::vector<bool> shown_edges(const MotionGraph& graph, const EdgeFilter& filter) {
  std::vector<bool> shown(graph.edge_count(), true);
  if (filter.hides_nothing()) return shown;
  std::vector<double> out_weight;
  if (filter.by == EdgeFilter::By::Share) {
    out_weight.assign(graph.node_count(), 0);
    for (const Edge& e : graph.edges()) out_weight[e.from] += static_cast<double>(e.weight);
  }
  for (EdgeId i = 0; i < graph.edge_count(); ++i) {
    const Edge& e = graph.edge(i);
    const double w = static_cast<double>(e.weight);
    if (filter.by == EdgeFilter::By::Weight)
      shown[i] = w >= filter.minimum;
    else
      shown[i] = out_weight[e.from] > 0 && w / out_weight[e.from] >= filter.minimum - 1e-12;
  }
  return shown;
}

}  // namespace sg
