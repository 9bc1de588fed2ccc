// Open-loop playback (feed-forward, no sensory feedback): the key-frame motion q(K t), sampled
// at the start of every step, is the servo targets. The tempo K is 1 for the motion as
// authored; the robustness study plays it at the graph replay's own tempo (docs/robustness.md)
// to tell a gain of tempo from a gain of correction.
#pragma once

#include "core/experiment/run_loop.h"
#include "keyframes/motion.h"

namespace sg {

class KeyFrameSource : public TargetSource {
 public:
  // q(tempo * step * dt): the clock of every open-loop run, recordings included. tempo > 0.
  KeyFrameSource(const Motion& motion, double dt, double tempo = 1.0);

  const Eigen::VectorXd& targets(const Simulation& sim, long step) override;
  // Motion time at the start of step `step`: tempo * step * dt.
  double motion_time(long step) const;

 private:
  const Motion& motion_;
  double dt_;
  double tempo_;
  Eigen::VectorXd q_;
};

}  // namespace sg
