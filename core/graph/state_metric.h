// The distance between two normalised sensory states: the infinity norm the paper chose for
// its low cost (Sec. II-A, footnote 1), with one refinement for periodic motions: the time
// coordinate, always the last one, is measured around the cycle, so that a state 10 ms before
// the end of a cycle and one 10 ms after its start are 20 ms apart, not a whole period.
//
// Both nearest-node indexes and the recorder use this one class, so their distances agree to
// the last bit, which is what lets the tree index and the linear scan return identical answers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace sg {

class StateMetric {
 public:
  // dimension counts every coordinate, time included. time_period is the motion period in
  // normalised time units (period / time scale); 0 for a motion that does not repeat.
  // For a periodic metric every time coordinate must lie in [0, time_period].
  StateMetric(std::size_t dimension, double time_period);

  std::size_t dimension() const { return dimension_; }
  std::size_t time_axis() const { return dimension_ - 1; }
  double time_period() const { return time_period_; }
  bool periodic() const { return time_period_ > 0.0; }

  // |a - b| along one axis; around the cycle on the time axis of a periodic metric.
  double axis_distance(std::size_t axis, double a, double b) const {
    const double d = std::fabs(a - b);
    if (axis == time_axis() && periodic()) return std::min(d, time_period_ - d);
    return d;
  }

  // A lower bound of axis_distance(axis, q, p) over every p in [lo, hi]: what a k-d tree cell
  // spanning [lo, hi] along that axis can at best offer. Exact in floating point: it never
  // exceeds the distance computed for a point inside the interval.
  double axis_gap(std::size_t axis, double q, double lo, double hi) const;

  // Infinity-norm distance of two points of dimension() coordinates. Stops as soon as the
  // running maximum exceeds bound and returns that partial value (still > bound), so callers
  // that only want points closer than bound can reject the rest cheaply.
  double distance(const double* a, const double* b,
                  double bound = std::numeric_limits<double>::infinity()) const {
    double m = 0.0;
    const std::size_t last = time_axis();
    std::size_t k = 0;
    // Blocks of eight keep the inner loop branch-free (and vectorisable); the early exit is
    // tested once per block.
    for (; k + 8 <= last; k += 8) {
      for (std::size_t j = 0; j < 8; ++j) m = std::max(m, std::fabs(a[k + j] - b[k + j]));
      if (m > bound) return m;
    }
    for (; k < last; ++k) m = std::max(m, std::fabs(a[k] - b[k]));
    return std::max(m, axis_distance(last, a[last], b[last]));
  }

 private:
  std::size_t dimension_;
  double time_period_;
};

}  // namespace sg
