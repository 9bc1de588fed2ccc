#include "core/experiment/graph_player_source.h"

#include <cmath>
#include <stdexcept>

namespace sg {

int steps_per_sample(double sample_period, double dt) {
  const long n = std::lround(sample_period / dt);
  if (n < 1 || std::abs(static_cast<double>(n) * dt - sample_period) > 1e-9)
    throw std::invalid_argument("sample period must be a whole number of simulation steps");
  return static_cast<int>(n);
}

GraphPlayerSource::GraphPlayerSource(const MotionGraph& graph, const PlayerParams& params,
                                     int steps_per_sample)
    : player_(graph, params),
      steps_per_sample_(steps_per_sample),
      sample_period_(player_.sample_period()) {}

void GraphPlayerSource::begin(const Simulation& sim) {
  clock_ = 0;
  player_.begin(sim.joint_angles(), sim.fsr_forces(), clock_);
}

const Eigen::VectorXd& GraphPlayerSource::targets(const Simulation& sim, long step) {
  sampled_ = step % steps_per_sample_ == 0;
  if (sampled_) {
    targets_ = &player_.step(sim.joint_angles(), sim.fsr_forces(), clock_);
    clock_ += sample_period_;
  }
  if (!targets_) throw std::logic_error("GraphPlayerSource: the first step must be a sample");
  return *targets_;
}

}  // namespace sg
