#include "core/graph/motor_command.h"

#include <algorithm>

namespace sg {

Eigen::VectorXd MotorCommand::at_fraction(double fraction) const {
  const double f = std::clamp(fraction, 0.0, 1.0);
  // Exact end points, so that a finished command holds exactly the target it was sent to.
  if (f >= 1.0) return to;
  if (f <= 0.0) return from;
  if (shape.empty()) return from + f * (to - from);
  return from + f * (to - from) + shape.offset_at(f, from.size());
}

}  // namespace sg
