#include "core/experiment/graph_recorder_observer.h"

#include <cmath>

namespace sg {

namespace {
SensoryState sense(const Simulation& sim, double motion_time) {
  return SensoryState{sim.joint_angles(), sim.fsr_forces(), motion_time};
}
}  // namespace

GraphRecorderObserver::GraphRecorderObserver(GraphRecorder& recorder, MotionGraph& graph,
                                             const Motion& motion, int steps_per_sample,
                                             double sample_period, long samples_per_run,
                                             long warmup_samples)
    : recorder_(recorder),
      graph_(graph),
      motion_(motion),
      steps_per_sample_(steps_per_sample),
      sample_period_(sample_period),
      samples_per_run_(samples_per_run),
      warmup_samples_(warmup_samples) {}

void GraphRecorderObserver::begin(const Simulation& sim) {
  if (warmup_samples_ == 0) recorder_.begin_execution(sense(sim, 0.0), clock_, sim.servo_targets());
}

bool GraphRecorderObserver::after_step(const Simulation& sim, long steps_done) {
  if (steps_done % steps_per_sample_ != 0) return true;
  const long s = steps_done / steps_per_sample_;  // samples of this run so far
  const double t0 = static_cast<double>(s - 1) * sample_period_;
  const double t = static_cast<double>(s) * sample_period_;
  if (s < warmup_samples_) return true;
  if (s == warmup_samples_ && s > 0) {
    // The execution begins here, at a period boundary, in the state the warm-up left.
    recorder_.begin_execution(sense(sim, t), clock_, sim.servo_targets());
    return true;
  }
  clock_ += sample_period_;
  // A new period of a periodic motion counts as a new execution (interpretation (8)).
  if (motion_.loop && s < samples_per_run_ &&
      std::floor(t / motion_.period) > std::floor(t0 / motion_.period))
    graph_.count_execution();
  recorder_.observe(sense(sim, t), clock_, sim.servo_targets());
  simulated_s_ += sample_period_;
  return true;
}

}  // namespace sg
