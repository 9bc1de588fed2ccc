// Open-loop playback (feed-forward, no sensory feedback): the key-frame motion q(t), sampled
// at the start of every step, is the servo targets.
#pragma once

#include "core/experiment/run_loop.h"
#include "keyframes/motion.h"

namespace sg {

class KeyFrameSource : public TargetSource {
 public:
  // q(step * dt): the open-loop run's clock.
  KeyFrameSource(const Motion& motion, double dt);
  // The recording's clock, per sensor sample: sample s (from 0) starts at s * sample_period
  // and its steps add i * dt. In exact arithmetic it is the clock above; in floating point
  // the two differ in the last bit at about one step in seven, so each kind of run keeps its
  // own and recorded graphs stay bit-identical to those recorded before the loop was shared.
  static KeyFrameSource sampled(const Motion& motion, double dt, int steps_per_sample,
                                double sample_period);

  const Eigen::VectorXd& targets(const Simulation& sim, long step) override;
  // Motion time at the start of step `step`.
  double motion_time(long step) const;

 private:
  const Motion& motion_;
  double dt_;
  int steps_per_sample_ = 0;  // 0: the open-loop clock
  double sample_period_ = 0;
  Eigen::VectorXd q_;
};

}  // namespace sg
