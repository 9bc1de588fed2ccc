// Measures a run from periodic samples of the simulation: v(t), torso roll variance, COM
// height, torso elevation, and the first time the robot rolled over. An observer of the run
// loop, shared by open-loop runs and graph replays so both are measured the same way.
#pragma once

#include "core/experiment/metrics.h"
#include "core/experiment/run_loop.h"
#include "core/experiment/run_result.h"
#include "core/sim/simulation.h"

namespace sg {

class RunMeter : public RunObserver {
 public:
  // Samples every sample_every steps of dt seconds; fills result's metrics at finish.
  RunMeter(int sample_every, double dt, RunResult& result, bool keep_trajectory,
           bool keep_velocity_series = true);

  void begin(const Simulation& sim) override;  // at the motion's t = 0
  bool after_step(const Simulation& sim, long steps_done) override;
  void finish(const Simulation& sim) override;  // fills the result's metrics
  // v(t) now, cm/s; NaN before 2T (the noise eta(v) needs it before each command).
  double velocity_cm_s() const;

 private:
  void sample(const Simulation& sim, double t);  // t: seconds since start

  int sample_every_;
  double dt_;
  VelocityMeter velocity_;
  RunningVariance roll_, elevation_, height_;
  RunResult& result_;
  bool keep_trajectory_;
  double last_heading_ = 0, heading_turned_ = 0;  // unwrapped sum of heading changes
};

}  // namespace sg
