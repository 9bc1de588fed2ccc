// The paper's own search (Sec. II-B: "the complexity of the algorithm becomes O(P)"): every
// node is compared with the query. Simple enough to be obviously right, so it is the
// reference the tree index is tested against, and fast enough for the few hundred nodes the
// paper's graphs had.
#pragma once

#include <vector>

#include "core/graph/nearest_node_index.h"

namespace sg {

class LinearScanIndex final : public NearestNodeIndex {
 public:
  explicit LinearScanIndex(StateMetric metric) : NearestNodeIndex(metric) {}

  std::size_t size() const override { return points_.size() / metric().dimension(); }

 private:
  void append(std::span<const double> points) override;
  std::optional<Neighbour> find_nearest(const double* query, const AcceptFn& accept) const override;

  std::vector<double> points_;  // row-major, one point after another
};

}  // namespace sg
