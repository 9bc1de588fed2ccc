#include "core/experiment/keyframe_source.h"

namespace sg {

KeyFrameSource::KeyFrameSource(const Motion& motion, double dt) : motion_(motion), dt_(dt) {}

double KeyFrameSource::motion_time(long step) const {
  return static_cast<double>(step) * dt_;
}

const Eigen::VectorXd& KeyFrameSource::targets(const Simulation& /*sim*/, long step) {
  q_ = motion_.sample(motion_time(step));
  return q_;
}

}  // namespace sg
