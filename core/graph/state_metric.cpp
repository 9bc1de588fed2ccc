#include "core/graph/state_metric.h"

#include <stdexcept>

namespace sg {

StateMetric::StateMetric(std::size_t dimension, double time_period)
    : dimension_(dimension), time_period_(time_period) {
  // Time is always present, so a state has at least one coordinate.
  if (dimension_ == 0) throw std::invalid_argument("StateMetric: dimension must be at least 1");
  if (!(time_period_ >= 0.0) || !std::isfinite(time_period_)) {
    throw std::invalid_argument("StateMetric: time period must be finite and >= 0");
  }
}

double StateMetric::axis_gap(std::size_t axis, double q, double lo, double hi) const {
  if (q >= lo && q <= hi) return 0.0;
  // Linear distance to the nearer end. fabs(q - x) is monotone in x under rounding, so for a
  // point p inside [lo, hi] the computed |q - p| is never below this.
  const double to_near = q < lo ? std::fabs(q - lo) : std::fabs(q - hi);
  if (axis != time_axis() || !periodic()) return to_near;
  // Around the cycle the best point is the farther end, reached the other way round:
  // period - |q - p| is smallest where |q - p| is largest.
  const double to_far = q < lo ? std::fabs(q - hi) : std::fabs(q - lo);
  return std::max(0.0, std::min(to_near, time_period_ - to_far));
}

}  // namespace sg
