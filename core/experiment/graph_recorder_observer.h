// Graph construction (Sec. II-A) as an observer of open-loop runs: at every sensor sample the
// sensed state (encoders, FSRs, motion time) goes to the GraphRecorder. One observer serves
// all the runs of a recording, so its clock (dwell and creation times) goes on across them.
#pragma once

#include "core/experiment/run_loop.h"
#include "core/graph/graph_recorder.h"
#include "keyframes/motion.h"

namespace sg {

class GraphRecorderObserver : public RunObserver {
 public:
  // samples_per_run: sensor samples in one run; a periodic motion counts an execution at
  // every period boundary inside the run (interpretation (8)). warmup_samples: samples of each
  // run the recorder does not see; its execution begins at the first sample after them.
  GraphRecorderObserver(GraphRecorder& recorder, MotionGraph& graph, const Motion& motion,
                        int steps_per_sample, double sample_period, long samples_per_run,
                        long warmup_samples = 0);

  void begin(const Simulation& sim) override;  // a new execution
  bool after_step(const Simulation& sim, long steps_done) override;

  double simulated_s() const { return simulated_s_; }  // over all runs so far

 private:
  GraphRecorder& recorder_;
  MotionGraph& graph_;
  const Motion& motion_;
  int steps_per_sample_;
  double sample_period_;
  long samples_per_run_;
  long warmup_samples_;
  double clock_ = 0;
  double simulated_s_ = 0;
};

}  // namespace sg
