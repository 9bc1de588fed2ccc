#include "core/graph/linear_scan_index.h"

#include <limits>

namespace sg {

void LinearScanIndex::append(std::span<const double> points) {
  points_.insert(points_.end(), points.begin(), points.end());
}

std::optional<Neighbour> LinearScanIndex::find_nearest(const double* query,
                                                       const AcceptFn& accept) const {
  const std::size_t d = metric().dimension();
  std::optional<Neighbour> best;
  double best_distance = std::numeric_limits<double>::infinity();
  const std::size_t n = size();
  for (std::size_t i = 0; i < n; ++i) {
    const double dist = metric().distance(query, points_.data() + i * d, best_distance);
    // Strictly closer only: scanning in index order, the first of equal distances is kept.
    // The infinite initial bound still admits the first accepted point, at any distance.
    if (dist > best_distance || (best && dist == best_distance)) continue;
    if (accept && !accept(i)) continue;
    best = Neighbour{i, dist};
    best_distance = dist;
  }
  return best;
}

}  // namespace sg
