#include "render/online_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace sg {

namespace {

// Points already placed, bucketed by cells one spacing wide, so a free-spot test looks at
// nine buckets only.
class OccupiedSpots {
 public:
  explicit OccupiedSpots(double spacing) : spacing_(spacing) {}

  void add(LayoutPoint p) { cells_[cell_of(p)].push_back(p); }

  bool free(LayoutPoint p) const {
    const auto [cx, cy] = cell_of(p);
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find({cx + dx, cy + dy});
        if (it == cells_.end()) continue;
        for (const LayoutPoint& q : it->second)
          if (std::hypot(p.x - q.x, p.y - q.y) < spacing_) return false;
      }
    }
    return true;
  }

 private:
  std::pair<long, long> cell_of(LayoutPoint p) const {
    return {std::lround(std::floor(p.x / spacing_)), std::lround(std::floor(p.y / spacing_))};
  }
  double spacing_;
  std::map<std::pair<long, long>, std::vector<LayoutPoint>> cells_;
};

// Offsets of a hexagonal lattice of the given spacing within rings lattice steps of the
// origin, nearest first (ties by angle, so the order is fixed), the origin left out.
std::vector<LayoutPoint> lattice_offsets(double spacing, int rings) {
  std::vector<LayoutPoint> out;
  for (int j = -rings; j <= rings; ++j) {
    for (int i = -rings; i <= rings; ++i) {
      if (i == 0 && j == 0) continue;
      const LayoutPoint p{spacing * (i + 0.5 * j), spacing * (std::sqrt(3.0) / 2.0) * j};
      if (std::hypot(p.x, p.y) <= spacing * rings + 1e-9) out.push_back(p);
    }
  }
  std::sort(out.begin(), out.end(), [](const LayoutPoint& a, const LayoutPoint& b) {
    const double da = std::hypot(a.x, a.y), db = std::hypot(b.x, b.y);
    if (std::abs(da - db) > 1e-9) return da < db;
    return std::atan2(a.y, a.x) < std::atan2(b.y, b.x);
  });
  return out;
}

}  // namespace

NodeId nearest_offline_node(const MotionGraph& graph, NodeId id) {
  const StateMetric metric = graph.normaliser().metric();
  const Eigen::VectorXd& c = graph.node(id).centre;
  NodeId best = id;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Node& n : graph.nodes()) {
    if (n.origin != Origin::Offline) continue;
    const double d = metric.distance(c.data(), n.centre.data(), best_distance);
    if (d < best_distance) {
      best_distance = d;
      best = n.id;
    }
  }
  if (best_distance == std::numeric_limits<double>::infinity())
    throw std::invalid_argument("nearest_offline_node: the graph has no offline node");
  return best;
}

GraphLayout place_online_nodes(const MotionGraph& trace, const GraphLayout& offline_layout,
                               double gap_pt) {
  GraphLayout out;
  out.engine = offline_layout.engine;
  double diameter = 0;
  for (const Node& n : trace.nodes()) {
    if (n.origin != Origin::Offline) continue;
    const NodePlacement* p = offline_layout.find(n.id);
    if (!p)
      throw std::invalid_argument("offline node " + std::to_string(n.id) +
                                  " of the trace is not in the offline graph's layout");
    out.nodes.push_back(*p);
    diameter = std::max({diameter, p->width, p->height});
  }
  if (out.nodes.empty()) throw std::invalid_argument("the trace has no offline node");
  const double spacing = diameter + gap_pt;
  OccupiedSpots occupied(spacing);
  for (const NodePlacement& p : out.nodes) occupied.add(p.centre);

  std::vector<LayoutPoint> offsets = lattice_offsets(spacing, 12);
  for (const Node& n : trace.nodes()) {
    if (n.origin == Origin::Offline) continue;
    const LayoutPoint anchor = out.find(nearest_offline_node(trace, n.id))->centre;
    std::optional<LayoutPoint> spot;
    for (int rings = 12; !spot; rings *= 3) {
      if (static_cast<int>(offsets.size()) < 3 * rings * (rings + 1))
        offsets = lattice_offsets(spacing, rings);
      for (const LayoutPoint& o : offsets) {
        const LayoutPoint candidate{anchor.x + o.x, anchor.y + o.y};
        if (occupied.free(candidate)) {
          spot = candidate;
          break;
        }
      }
    }
    occupied.add(*spot);
    out.nodes.push_back({n.id, *spot, diameter, diameter});
  }
  std::sort(out.nodes.begin(), out.nodes.end(),
            [](const NodePlacement& a, const NodePlacement& b) { return a.id < b.id; });
  // The offline edges keep their curves (a trace lists them first, in the offline order).
  for (std::size_t i = 0; i < offline_layout.edges.size() && i < trace.edge_count(); ++i) {
    const EdgeCurve& c = offline_layout.edges[i];
    if (c.from != trace.edge(i).from || c.to != trace.edge(i).to) break;
    out.edges.push_back(c);
  }
  out.bounds = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const NodePlacement& p : out.nodes) {
    out.bounds.x0 = std::min(out.bounds.x0, p.centre.x - p.width / 2);
    out.bounds.y0 = std::min(out.bounds.y0, p.centre.y - p.height / 2);
    out.bounds.x1 = std::max(out.bounds.x1, p.centre.x + p.width / 2);
    out.bounds.y1 = std::max(out.bounds.y1, p.centre.y + p.height / 2);
  }
  return out;
}

}  // namespace sg
