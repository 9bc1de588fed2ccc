#include "core/graph/motion_graph.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sg {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("MotionGraph: " + what);
}

bool positive(double x) {
  return x > 0.0 && std::isfinite(x);
}

const GraphMetadata& checked(const GraphMetadata& m) {
  require(m.encoder_sigma.size() == static_cast<Eigen::Index>(m.joint_names.size()),
          "one encoder sigma per joint name is required");
  require(m.fsr_sigma.size() == static_cast<Eigen::Index>(m.fsr_names.size()),
          "one FSR sigma per FSR name is required");
  require(positive(m.Delta), "Delta must be finite and > 0");
  require(positive(m.sample_period), "sample period must be finite and > 0");
  require(positive(m.dwell_bin_width), "dwell bin width must be finite and > 0");
  require(m.executions >= 0, "executions must be >= 0");
  require(m.online_episodes >= 0, "online episodes must be >= 0");
  return m;
}

}  // namespace

MotionGraph::MotionGraph(GraphMetadata metadata)
    : metadata_(std::move(metadata)),
      normaliser_(checked(metadata_).encoder_sigma, metadata_.fsr_sigma, metadata_.time_scale,
                  metadata_.period) {}

NodeId MotionGraph::add_node(const SensoryState& state, double created_at, int execution,
                             Origin origin, const Eigen::VectorXd& commanded) {
  require(commanded.size() == 0 || commanded.size() == state.angles.size(),
          "the commanded targets must be empty or one per joint");
  Node node;
  node.id = nodes_.size();
  node.centre = normaliser_.normalise(state);  // also checks the sizes
  node.angles = state.angles;
  node.forces = state.forces;
  node.commanded = commanded;
  node.time = normaliser_.cycle_time(state.time);
  node.created_at = created_at;
  node.execution = execution;
  node.origin = origin;
  nodes_.push_back(std::move(node));
  out_edges_.emplace_back();
  return nodes_.back().id;
}

EdgeId MotionGraph::add_edge(NodeId from, NodeId to, Origin origin) {
  require(from < nodes_.size() && to < nodes_.size(), "edge references a missing node");
  // The recorder's first test (Sec. II-A) rules self loops out; a graph never holds one.
  require(from != to, "self loop on node " + std::to_string(from));
  require(!find_edge(from, to),
          "duplicate edge " + std::to_string(from) + " -> " + std::to_string(to));
  edges_.push_back(Edge{from, to, 0, 0, DwellHistogram(metadata_.dwell_bin_width), origin, {}});
  out_edges_[from].push_back(edges_.size() - 1);
  return edges_.size() - 1;
}

std::optional<EdgeId> MotionGraph::find_edge(NodeId from, NodeId to) const {
  if (from >= out_edges_.size()) return std::nullopt;
  for (EdgeId e : out_edges_[from]) {
    if (edges_[e].to == to) return e;
  }
  return std::nullopt;
}

std::optional<EdgeId> MotionGraph::heaviest_out_edge(NodeId id) const {
  std::optional<EdgeId> best;
  for (EdgeId e : out_edges(id)) {
    if (edges_[e].weight <= 0) continue;
    if (!best || edges_[e].weight > edges_[*best].weight) best = e;
  }
  return best;
}

}  // namespace sg
