// Measures a run from periodic samples of the simulation: v(t), torso roll variance, COM
// height, torso elevation, and the first time the robot rolled over. Shared by open-loop
// runs and graph replays so both are measured the same way.
#pragma once

#include "core/experiment/metrics.h"
#include "core/experiment/run_result.h"
#include "core/sim/simulation.h"

namespace sg {

class RunMeter {
 public:
  // period: seconds between sample() calls.
  RunMeter(double period, RunResult& result, bool keep_trajectory,
           bool keep_velocity_series = true);

  void start(const Simulation& sim);             // at the motion's t = 0
  void sample(const Simulation& sim, double t);  // t: seconds since start
  void finish(const Simulation& sim);            // fills the result's metrics
  // v(t) now, cm/s; NaN before 2T (the noise eta(v) needs it before each command).
  double velocity_cm_s() const;

 private:
  VelocityMeter velocity_;
  RunningVariance roll_, elevation_, height_;
  RunResult& result_;
  bool keep_trajectory_;
  double last_heading_ = 0, heading_turned_ = 0;  // unwrapped sum of heading changes
};

}  // namespace sg
