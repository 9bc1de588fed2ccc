#include "app/gui/curve_axes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "keyframes/angle_units.h"

namespace sg {

std::pair<double, double> curve_value_range(const Motion& motion,
                                            const std::vector<JointLimit>& limits,
                                            const std::vector<std::size_t>& joints, int samples) {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  const auto take = [&](double degrees) {
    if (!std::isfinite(degrees)) return;
    low = std::min(low, degrees);
    high = std::max(high, degrees);
  };
  for (std::size_t j : joints) {
    if (j < limits.size()) {
      take(radians_to_degrees(limits[j].lower));
      take(radians_to_degrees(limits[j].upper));
    }
  }
  const double end = std::max(motion.duration(), 1e-9);
  for (int i = 0; i <= samples && !motion.keys.empty(); ++i) {
    const Eigen::VectorXd q = motion.sample(end * i / samples);
    for (std::size_t j : joints) {
      if (j < static_cast<std::size_t>(q.size()))
        take(radians_to_degrees(q[static_cast<Eigen::Index>(j)]));
    }
  }
  if (!(low <= high)) return {-90, 90};
  if (high - low < 1e-9) return {low - 10, high + 10};
  const double margin = 0.05 * (high - low);
  return {low - margin, high + margin};
}

}  // namespace sg
