#include "core/graph/nearest_node_index.h"

#include <stdexcept>
#include <string>

#include "core/graph/kd_tree_index.h"
#include "core/graph/linear_scan_index.h"

namespace sg {

void NearestNodeIndex::add(std::span<const double> point) {
  if (point.size() != metric_.dimension()) {
    throw std::invalid_argument("NearestNodeIndex: a point has " + std::to_string(point.size()) +
                                " coordinates, expected " + std::to_string(metric_.dimension()));
  }
  append(point);
}

void NearestNodeIndex::add_many(std::span<const double> points) {
  if (points.size() % metric_.dimension() != 0) {
    throw std::invalid_argument("NearestNodeIndex: " + std::to_string(points.size()) +
                                " coordinates are not whole points of dimension " +
                                std::to_string(metric_.dimension()));
  }
  if (!points.empty()) append(points);
}

std::optional<Neighbour> NearestNodeIndex::nearest(std::span<const double> query,
                                                   const AcceptFn& accept) const {
  if (query.size() != metric_.dimension()) {
    throw std::invalid_argument("NearestNodeIndex: a query has " + std::to_string(query.size()) +
                                " coordinates, expected " + std::to_string(metric_.dimension()));
  }
  return find_nearest(query.data(), accept);
}

std::unique_ptr<NearestNodeIndex> make_nearest_node_index(IndexKind kind, StateMetric metric) {
  switch (kind) {
    case IndexKind::LinearScan:
      return std::make_unique<LinearScanIndex>(metric);
    case IndexKind::KdTree:
      return std::make_unique<KdTreeIndex>(metric);
  }
  throw std::invalid_argument("make_nearest_node_index: unknown index kind");
}

}  // namespace sg
