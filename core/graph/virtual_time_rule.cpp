#include "core/graph/virtual_time_rule.h"

#include <algorithm>
#include <cmath>

namespace sg {

VirtualTimeRule::VirtualTimeRule(const GraphMetadata& metadata, double Theta)
    : period_(metadata.period), Theta_(Theta >= 0.0 ? Theta : default_Theta(metadata)) {
  periodic_ = period_ > 0.0 && std::isfinite(Theta_);
  horizon_ = periodic_ ? std::max(period_ - Theta_, 2.0 * metadata.Delta * metadata.time_scale)
                       : std::numeric_limits<double>::infinity();
}

double VirtualTimeRule::time_ahead(double node_time, double t_star) const {
  const double d = node_time - t_star;
  if (!(period_ > 0.0)) return d;
  const double wrapped = std::fmod(d, period_);
  return wrapped < 0.0 ? wrapped + period_ : wrapped;
}

bool VirtualTimeRule::is_later(double node_time, double t_star) const {
  if (!periodic_) return node_time > t_star;
  const double ahead = time_ahead(node_time, t_star);
  return ahead > 0.0 && ahead < horizon_;
}

std::optional<EdgeId> heaviest_later_out_edge(const MotionGraph& graph, NodeId id, double t_star,
                                              const VirtualTimeRule& rule) {
  std::optional<EdgeId> best;
  for (EdgeId e : graph.out_edges(id)) {
    const Edge& edge = graph.edge(e);
    if (edge.weight <= 0) continue;
    if (!rule.is_later(graph.node(edge.to).time, t_star)) continue;
    if (!best || edge.weight > graph.edge(*best).weight) best = e;
  }
  return best;
}

}  // namespace sg
