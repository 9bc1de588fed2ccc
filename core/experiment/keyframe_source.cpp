#include "core/experiment/keyframe_source.h"

#include <cmath>
#include <stdexcept>

namespace sg {

KeyFrameSource::KeyFrameSource(const Motion& motion, double dt, double tempo)
    : motion_(motion), dt_(dt), tempo_(tempo) {
  if (!(tempo > 0.0) || !std::isfinite(tempo))
    throw std::invalid_argument("the tempo must be finite and > 0");
}

double KeyFrameSource::motion_time(long step) const {
  // tempo 1 is exactly step * dt, the clock every recorded graph and golden hash was made on.
  const double t = static_cast<double>(step) * dt_;
  return tempo_ == 1.0 ? t : tempo_ * t;
}

const Eigen::VectorXd& KeyFrameSource::targets(const Simulation& /*sim*/, long step) {
  q_ = motion_.sample(motion_time(step));
  return q_;
}

}  // namespace sg
