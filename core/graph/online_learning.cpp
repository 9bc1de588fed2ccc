#include "core/graph/online_learning.h"

#include <algorithm>
#include <stdexcept>

namespace sg {

std::int64_t offline_count(const Edge& e) {
  return e.origin == Origin::Offline ? e.weight : 0;
}

std::int64_t online_count(const Edge& e) {
  return e.origin == Origin::Offline ? e.online_weight : e.weight + e.online_weight;
}

std::int64_t offline_out_weight(const MotionGraph& graph, NodeId id) {
  std::int64_t sum = 0;
  for (const EdgeId e : graph.out_edges(id)) sum += offline_count(graph.edge(e));
  return sum;
}

namespace {

double score_given(const Edge& e, std::int64_t offline_out, double cap) {
  const auto on = static_cast<double>(online_count(e));
  if (offline_out <= 0) return on;
  return static_cast<double>(offline_count(e)) +
         std::min(on, cap * static_cast<double>(offline_out));
}

}  // namespace

double protected_edge_score(const MotionGraph& graph, const Edge& e, double cap) {
  return score_given(e, offline_out_weight(graph, e.from), cap);
}

std::optional<EdgeId> protected_later_out_edge(const MotionGraph& graph, NodeId id, double t_star,
                                               const VirtualTimeRule& rule, double cap) {
  const std::int64_t offline_out = offline_out_weight(graph, id);
  std::optional<EdgeId> best;
  double best_score = 0.0;
  for (const EdgeId e : graph.out_edges(id)) {
    const Edge& edge = graph.edge(e);
    if (!rule.is_later(graph.node(edge.to).time, t_star)) continue;
    const double score = score_given(edge, offline_out, cap);
    if (!(score > 0.0)) continue;
    if (!best || score > best_score) best = e, best_score = score;
  }
  return best;
}

namespace {

void require_trace(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("learn_from_trace: ") + what);
}

// The mean of two shapes, weighted by their traversals.
EdgeShape merged_shape(const EdgeShape& a, const EdgeShape& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  const auto na = static_cast<double>(a.count()), nb = static_cast<double>(b.count());
  EdgeShape out;
  out.set((na * a.offsets() + nb * b.offsets()) / (na + nb), a.count() + b.count());
  return out;
}

}  // namespace

MotionGraph learn_from_trace(const MotionGraph& played, const MotionGraph& trace) {
  require_trace(
      trace.node_count() >= played.node_count() && trace.edge_count() >= played.edge_count(),
      "the trace has fewer nodes or edges than the graph played");
  GraphMetadata metadata = played.metadata();
  metadata.online_episodes += 1;
  // Learning gives nodes more out-edges and edges more dwell bins than a pruned file may hold.
  metadata.pruned = false;
  MotionGraph learned(std::move(metadata));
  for (const Node& n : played.nodes()) {
    learned.add_node(SensoryState{n.angles, n.forces, n.time}, n.created_at, n.execution, n.origin,
                     n.commanded);
    learned.node(n.id).visits =
        n.visits + (n.origin == Origin::Online ? trace.node(n.id).visits : 0);
  }
  for (std::size_t i = played.node_count(); i < trace.node_count(); ++i) {
    const Node& n = trace.node(i);
    const NodeId id = learned.add_node(SensoryState{n.angles, n.forces, n.time}, n.created_at,
                                       n.execution, Origin::Online, n.commanded);
    learned.node(id).visits = n.visits;
  }
  for (const Edge& e : played.edges()) {
    const EdgeId id = learned.add_edge(e.from, e.to, e.origin);
    Edge& out = learned.edge(id);
    const Edge& online = trace.edge(id);
    require_trace(online.from == e.from && online.to == e.to,
                  "an edge of the trace has other ends");
    out.weight = e.weight;
    out.online_weight = e.online_weight;
    out.dwell = e.dwell;
    out.shape = e.shape;
    if (e.origin == Origin::Offline) {
      // The recorded weight, dwell and shape stay as recorded (the protection rule).
      out.online_weight += online.weight;
    } else {
      out.weight += online.weight;
      for (const auto& [bin, count] : online.dwell.bins()) out.dwell.add(bin, count);
      out.shape = merged_shape(e.shape, online.shape);
    }
  }
  for (std::size_t i = played.edge_count(); i < trace.edge_count(); ++i) {
    const Edge& e = trace.edge(i);
    if (e.weight <= 0) continue;
    const EdgeId id = learned.add_edge(e.from, e.to, Origin::Online);
    learned.edge(id).weight = e.weight;
    learned.edge(id).dwell = e.dwell;
    learned.edge(id).shape = e.shape;
  }
  return learned;
}

}  // namespace sg
