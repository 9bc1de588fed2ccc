// An exact k-d tree under the infinity norm, for graphs far larger than the paper's few
// hundred nodes (the paper points at Best Bin First [26]; nanoflann and FLANN do not offer
// the max norm in their trees, and an approximate answer would change which node replay
// takes). Same answers as LinearScanIndex, to the bit and the tie.
//
// Layout: the points of the tree sit contiguously in leaf order, so a leaf is one linear scan;
// points added since the last build wait in a small buffer that every query scans too (the
// tail of a second copy of all points kept in index order, which rebuilds read without
// allocating: memory for speed, 2 x 8 x dimension bytes per point). The
// tree is rebuilt when the buffer outgrows max(64, 2 sqrt(n)) points: a query then scans
// O(sqrt n) extra points while a recorder adding nodes one by one pays O(sqrt(n) log n)
// per node in amortised rebuild cost -- queries (every sample) far outnumber new nodes.
//
// Pruning: each cell keeps, along its split axis, the largest coordinate of its low child and
// the smallest of its high child. A child is skipped when the best distance found so far is
// below the max-norm lower bound of every point in it; on the (periodic) time axis the bound
// is measured around the cycle, which needs the cell's full extent along time, so that extent
// is carried down the search.
#pragma once

#include <cstdint>
#include <vector>

#include "core/graph/nearest_node_index.h"

namespace sg {

class KdTreeIndex final : public NearestNodeIndex {
 public:
  // leaf_size: points per leaf (>= 1).
  explicit KdTreeIndex(StateMetric metric, std::size_t leaf_size = 12);

  std::size_t size() const override { return points_.size() / metric().dimension(); }

  // Points in the tree proper and in the not-yet-indexed buffer (for tests and tuning).
  std::size_t tree_size() const { return tree_size_; }
  std::size_t buffer_size() const { return size() - tree_size_; }
  // Indexes every buffered point now.
  void rebuild();

 private:
  struct Cell {
    std::uint32_t begin = 0, end = 0;  // range of tree points (leaf order)
    std::int32_t low = -1, high = -1;  // children; -1 for a leaf
    std::uint32_t axis = 0;
    double low_max = 0.0;   // largest coordinate along axis in the low child
    double high_min = 0.0;  // smallest coordinate along axis in the high child
  };
  struct Search;

  void append(std::span<const double> points) override;
  std::optional<Neighbour> find_nearest(const double* query, const AcceptFn& accept) const override;

  std::int32_t build(std::uint32_t begin, std::uint32_t end);
  void search(std::int32_t cell, double bound, double time_lo, double time_hi, Search& s) const;
  void rebuild_if_needed();

  std::size_t leaf_size_;
  std::vector<double> tree_points_;    // row-major, leaf order
  std::vector<std::size_t> tree_ids_;  // index of each tree point
  std::vector<Cell> cells_;            // cells_[0] is the root when the tree is not empty
  std::size_t tree_size_ = 0;
  double time_lo_ = 0.0, time_hi_ = 0.0;  // extent of the tree's points along the time axis
  std::vector<double> points_;            // every point, index order; the tail is the buffer
  // Scratch of the build, kept to avoid reallocating at every rebuild.
  std::vector<std::uint32_t> order_;
  std::vector<double> lo_, hi_;
};

}  // namespace sg
