// Open-loop playback (feed-forward, no sensory feedback): the key-frame motion q(t), sampled
// at the start of every step, is the servo targets.
#pragma once

#include "core/experiment/run_loop.h"
#include "keyframes/motion.h"

namespace sg {

class KeyFrameSource : public TargetSource {
 public:
  // q(step * dt): the clock of every open-loop run, recordings included.
  KeyFrameSource(const Motion& motion, double dt);

  const Eigen::VectorXd& targets(const Simulation& sim, long step) override;
  // Motion time at the start of step `step`.
  double motion_time(long step) const;

 private:
  const Motion& motion_;
  double dt_;
  Eigen::VectorXd q_;
};

}  // namespace sg
