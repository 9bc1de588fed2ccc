#include "core/experiment/keyframe_source.h"

namespace sg {

KeyFrameSource::KeyFrameSource(const Motion& motion, double dt) : motion_(motion), dt_(dt) {}

KeyFrameSource KeyFrameSource::sampled(const Motion& motion, double dt, int steps_per_sample,
                                       double sample_period) {
  KeyFrameSource s(motion, dt);
  s.steps_per_sample_ = steps_per_sample;
  s.sample_period_ = sample_period;
  return s;
}

double KeyFrameSource::motion_time(long step) const {
  if (steps_per_sample_ == 0) return static_cast<double>(step) * dt_;
  const long sample = step / steps_per_sample_;
  const long i = step % steps_per_sample_;
  return static_cast<double>(sample) * sample_period_ + static_cast<double>(i) * dt_;
}

const Eigen::VectorXd& KeyFrameSource::targets(const Simulation& /*sim*/, long step) {
  q_ = motion_.sample(motion_time(step));
  return q_;
}

}  // namespace sg
