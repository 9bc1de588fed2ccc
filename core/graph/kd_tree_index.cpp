#include "core/graph/kd_tree_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace sg {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMinBuffer = 64;
constexpr std::uint32_t kSpreadSample = 256;
}  // namespace

struct KdTreeIndex::Search {
  const double* query;
  const AcceptFn* accept;
  bool found = false;
  std::size_t best_index = 0;
  double best_distance = kInf;

  // Lexicographic (distance, index): the rule every index answers by.
  void consider(std::size_t index, double distance) {
    if (found && (distance > best_distance || (distance == best_distance && index > best_index))) {
      return;
    }
    if (*accept && !(*accept)(index)) return;
    found = true;
    best_index = index;
    best_distance = distance;
  }
};

KdTreeIndex::KdTreeIndex(StateMetric metric, std::size_t leaf_size)
    : NearestNodeIndex(metric), leaf_size_(leaf_size) {
  if (leaf_size_ == 0) throw std::invalid_argument("KdTreeIndex: leaf size must be >= 1");
}

void KdTreeIndex::append(std::span<const double> points) {
  points_.insert(points_.end(), points.begin(), points.end());
  rebuild_if_needed();
}

void KdTreeIndex::rebuild_if_needed() {
  const auto limit = std::max<std::size_t>(
      kMinBuffer, static_cast<std::size_t>(2.0 * std::sqrt(static_cast<double>(tree_size_))));
  if (buffer_size() > limit) rebuild();
}

void KdTreeIndex::rebuild() {
  if (buffer_size() == 0) return;
  const std::size_t d = metric().dimension();
  const std::size_t n = size();
  if (n > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("KdTreeIndex: too many points");
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  lo_.resize(d);
  hi_.resize(d);
  cells_.clear();
  cells_.reserve(2 * (n / leaf_size_ + 1));
  build(0, static_cast<std::uint32_t>(n));

  // Appended rather than resized and overwritten: no pass zeroing memory about to be copied.
  tree_points_.clear();
  tree_points_.reserve(n * d);
  tree_ids_.resize(n);
  const std::size_t t = metric().time_axis();
  time_lo_ = kInf;
  time_hi_ = -kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = points_.data() + std::size_t{order_[i]} * d;
    tree_ids_[i] = order_[i];
    tree_points_.insert(tree_points_.end(), p, p + d);
    time_lo_ = std::min(time_lo_, p[t]);
    time_hi_ = std::max(time_hi_, p[t]);
  }
  tree_size_ = n;
}

std::int32_t KdTreeIndex::build(std::uint32_t begin, std::uint32_t end) {
  const std::size_t d = metric().dimension();
  const auto id = static_cast<std::int32_t>(cells_.size());
  cells_.push_back(Cell{begin, end});
  if (end - begin <= leaf_size_) return id;

  // Split along the axis of largest spread (the first such axis on ties), at the median.
  // In large cells the spread is estimated from an even sample of about kSpreadSample
  // points: the axis choice only steers pruning, never correctness.
  auto spread_axis = [&](std::uint32_t stride) {
    std::fill(lo_.begin(), lo_.end(), kInf);
    std::fill(hi_.begin(), hi_.end(), -kInf);
    for (std::uint32_t i = begin; i < end; i += stride) {
      const double* p = points_.data() + std::size_t{order_[i]} * d;
      for (std::size_t k = 0; k < d; ++k) {
        lo_[k] = std::min(lo_[k], p[k]);
        hi_[k] = std::max(hi_[k], p[k]);
      }
    }
    std::size_t best = 0;
    for (std::size_t k = 1; k < d; ++k) {
      if (hi_[k] - lo_[k] > hi_[best] - lo_[best]) best = k;
    }
    return best;
  };
  const std::uint32_t stride = std::max<std::uint32_t>(1, (end - begin) / kSpreadSample);
  std::size_t axis = spread_axis(stride);
  // A flat sample may hide spread elsewhere in the cell: look at every point before deciding
  // the cell cannot be split (all points equal: a leaf however large).
  if (!(hi_[axis] > lo_[axis]) && stride > 1) axis = spread_axis(1);
  if (!(hi_[axis] > lo_[axis])) return id;

  auto coordinate = [&](std::uint32_t row) { return points_[std::size_t{row} * d + axis]; };
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) { return coordinate(a) < coordinate(b); });
  double low_max = -kInf;
  for (std::uint32_t i = begin; i < mid; ++i) low_max = std::max(low_max, coordinate(order_[i]));
  const double high_min = coordinate(order_[mid]);

  const std::int32_t low = build(begin, mid);
  const std::int32_t high = build(mid, end);
  Cell& cell = cells_[static_cast<std::size_t>(id)];
  cell.low = low;
  cell.high = high;
  cell.axis = static_cast<std::uint32_t>(axis);
  cell.low_max = low_max;
  cell.high_min = high_min;
  return id;
}

std::optional<Neighbour> KdTreeIndex::find_nearest(const double* query,
                                                   const AcceptFn& accept) const {
  const std::size_t d = metric().dimension();
  Search s{query, &accept};
  // Recent points first: while recording they are usually the nearest, which tightens the
  // bound before the tree is entered.
  for (std::size_t i = tree_size_; i < size(); ++i) {
    s.consider(i, metric().distance(query, points_.data() + i * d, s.best_distance));
  }
  if (!cells_.empty() && tree_size_ > 0) search(0, 0.0, time_lo_, time_hi_, s);
  if (!s.found) return std::nullopt;
  return Neighbour{s.best_index, s.best_distance};
}

void KdTreeIndex::search(std::int32_t index, double bound, double time_lo, double time_hi,
                         Search& s) const {
  const Cell& cell = cells_[static_cast<std::size_t>(index)];
  const std::size_t d = metric().dimension();
  if (cell.low < 0) {
    for (std::uint32_t i = cell.begin; i < cell.end; ++i) {
      s.consider(tree_ids_[i], metric().distance(s.query, tree_points_.data() + std::size_t{i} * d,
                                                 s.best_distance));
    }
    return;
  }
  const std::size_t axis = cell.axis;
  const bool on_time = axis == metric().time_axis();
  // Extent of each child along the split axis; only the time axis needs its outer ends (for
  // the way round the cycle), elsewhere the open side cannot tighten the bound.
  const double low_lo = on_time ? time_lo : -kInf;
  const double high_hi = on_time ? time_hi : kInf;
  const double q = s.query[axis];
  const double low_bound = std::max(bound, metric().axis_gap(axis, q, low_lo, cell.low_max));
  const double high_bound = std::max(bound, metric().axis_gap(axis, q, cell.high_min, high_hi));

  // Nearer child first. A child whose bound equals the best distance is still visited: it may
  // hold an equally distant point with a smaller index.
  auto visit_low = [&] {
    if (!s.found || low_bound <= s.best_distance) {
      search(cell.low, low_bound, time_lo, on_time ? cell.low_max : time_hi, s);
    }
  };
  auto visit_high = [&] {
    if (!s.found || high_bound <= s.best_distance) {
      search(cell.high, high_bound, on_time ? cell.high_min : time_lo, time_hi, s);
    }
  };
  if (low_bound <= high_bound) {
    visit_low();
    visit_high();
  } else {
    visit_high();
    visit_low();
  }
}

}  // namespace sg
