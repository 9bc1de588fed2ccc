// Graph replay (Sec. II-B) as the run's source of servo targets: the GraphPlayer decides at
// every sensor sample (every steps_per_sample steps) from the encoders and FSRs, and its
// targets are held in between.
#pragma once

#include "core/experiment/run_loop.h"
#include "core/graph/graph_player.h"

namespace sg {

class GraphPlayerSource : public TargetSource {
 public:
  // graph must outlive the source; params.sample_period must be steps_per_sample * dt.
  GraphPlayerSource(const MotionGraph& graph, const PlayerParams& params, int steps_per_sample);

  void begin(const Simulation& sim) override;
  const Eigen::VectorXd& targets(const Simulation& sim, long step) override;

  GraphPlayer& player() { return player_; }
  const GraphPlayer& player() const { return player_; }
  // Whether the last targets() call made a decision (a sensor sample).
  bool sampled() const { return sampled_; }

 private:
  GraphPlayer player_;
  int steps_per_sample_;
  double sample_period_;
  double clock_ = 0;  // the player's clock: dwell and command times
  const Eigen::VectorXd* targets_ = nullptr;
  bool sampled_ = false;
};

// The simulation steps in one sensor sample period; throws std::invalid_argument unless the
// period is a whole number of steps.
int steps_per_sample(double sample_period, double dt);

}  // namespace sg
