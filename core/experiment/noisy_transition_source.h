// The open-loop baseline of the noise experiment (Sec. III-C): "linear transitions (over time
// spans of t_T) between angle postures, where in each interval the target posture is given by
// the posture specified by the nominal trajectory plus a noise given by the eta(v) function".
// Every t_T a new target, the nominal posture at the end of the transition plus Gaussian noise
// of standard deviation eta(v); in between, targets move linearly from the previous (noisy)
// target. Before v(t) exists (t < 2T) no noise is added (interpretation: noise before 2T).
#pragma once

#include <cstdint>

#include "core/experiment/run_loop.h"
#include "core/experiment/run_meter.h"
#include "core/experiment/servo_noise.h"
#include "keyframes/motion.h"

namespace sg {

class NoisyTransitionSource : public TargetSource {
 public:
  // meter: where v(t) is read before each new target; it must observe the same run. The
  // nominal postures are the motion's at tempo * t (KeyFrameSource).
  NoisyTransitionSource(const Motion& motion, double dt, double transition_time,
                        std::uint64_t noise_seed, const RunMeter& meter, double tempo = 1.0,
                        const EtaParams& eta = EtaParams::paper());

  const Eigen::VectorXd& targets(const Simulation& sim, long step) override;

 private:
  const Motion& motion_;
  double dt_;
  double t_T_;
  double tempo_;
  EtaParams eta_;
  GaussianNoise noise_;
  const RunMeter& meter_;
  Eigen::VectorXd from_, to_, q_;
  double start_ = 0, next_start_ = 0;
};

}  // namespace sg
