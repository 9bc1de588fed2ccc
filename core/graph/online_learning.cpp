#include "core/graph/online_learning.h"

#include <algorithm>
#include <stdexcept>

namespace sg {

std::string_view learn_rule_name(LearnRule rule) {
  return rule == LearnRule::Progress ? "progress" : "count";
}

std::optional<LearnRule> learn_rule_from_name(std::string_view name) {
  if (name == "count") return LearnRule::Count;
  if (name == "progress") return LearnRule::Progress;
  return std::nullopt;
}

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

void require_trace_of(const MotionGraph& played, const MotionGraph& trace) {
  require_trace(
      trace.node_count() >= played.node_count() && trace.edge_count() >= played.edge_count(),
      "the trace has fewer nodes or edges than the graph played");
}

// The fold described in the header; trace is already restricted to what the rule credits.
MotionGraph fold_trace(const MotionGraph& played, const MotionGraph& trace, LearnRule rule) {
  require_trace_of(played, trace);
  // Counts of two rules in one graph could not be told apart.
  if (played.metadata().online_episodes > 0 && played.metadata().online_rule != rule)
    throw std::invalid_argument(std::string("learn_from_trace: the graph was learnt with rule ") +
                                std::string(learn_rule_name(played.metadata().online_rule)) +
                                ", not " + std::string(learn_rule_name(rule)));
  GraphMetadata metadata = played.metadata();
  metadata.online_episodes += 1;
  metadata.online_rule = rule;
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

}  // namespace

MotionGraph learn_from_trace(const MotionGraph& played, const MotionGraph& trace) {
  return fold_trace(played, trace, LearnRule::Count);
}

MotionGraph learn_from_trace(const MotionGraph& played, const MotionGraph& trace,
                             const TraceProgress& progress) {
  return fold_trace(played, credited_trace(played, trace, progress), LearnRule::Progress);
}

MotionGraph credited_trace(const MotionGraph& played, const MotionGraph& trace,
                           const TraceProgress& progress) {
  require_trace_of(played, trace);
  require_trace(progress.transitions.size() == progress.progress_m.size(),
                "not one progress value per transition");
  const double bin_width = trace.metadata().dwell_bin_width;
  std::vector<std::int64_t> credited(trace.edge_count(), 0), entered(trace.node_count(), 0);
  std::vector<DwellHistogram> dwell(trace.edge_count(), DwellHistogram(bin_width));
  for (std::size_t i = 0; i < progress.transitions.size(); ++i) {
    const TraceTransition& t = progress.transitions[i];
    require_trace(t.edge < trace.edge_count(), "a transition names an edge the trace has not");
    if (!(progress.progress_m[i] > kProgressThresholdM)) continue;
    ++credited[t.edge];
    ++entered[trace.edge(t.edge).to];
    dwell[t.edge].record(t.dwell);
  }
  // Online nodes beyond played's: kept when a credited transition touches them.
  std::vector<bool> keep(trace.node_count(), false);
  for (std::size_t i = 0; i < played.node_count(); ++i) keep[i] = true;
  for (std::size_t i = 0; i < trace.edge_count(); ++i)
    if (credited[i] > 0) keep[trace.edge(i).from] = keep[trace.edge(i).to] = true;
  MotionGraph out(trace.metadata());
  std::vector<NodeId> renumbered(trace.node_count(), 0);
  for (const Node& n : trace.nodes()) {
    if (!keep[n.id]) continue;
    renumbered[n.id] = out.add_node(SensoryState{n.angles, n.forces, n.time}, n.created_at,
                                    n.execution, n.origin, n.commanded);
    out.node(renumbered[n.id]).visits = entered[n.id];
  }
  for (std::size_t i = 0; i < trace.edge_count(); ++i) {
    if (i >= played.edge_count() && credited[i] == 0) continue;
    const Edge& e = trace.edge(i);
    const EdgeId id = out.add_edge(renumbered[e.from], renumbered[e.to], e.origin);
    Edge& kept = out.edge(id);
    kept.weight = credited[i];
    kept.dwell = dwell[i];
    if (credited[i] > 0 && !e.shape.empty()) kept.shape.set(e.shape.offsets(), credited[i]);
  }
  return out;
}

}  // namespace sg
