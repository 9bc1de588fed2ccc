#include "core/experiment/com_trail.h"

#include <algorithm>
#include <cmath>

namespace sg {

ComTrail::ComTrail(double dt, std::size_t max_points)
    : every_(std::max(1, static_cast<int>(std::lround(kTrailPeriod / dt)))),
      max_points_(max_points) {}

void ComTrail::begin(const Simulation& sim) {
  points_.assign(1, sim.center_of_mass());
}

bool ComTrail::after_step(const Simulation& sim, long steps_done) {
  if (steps_done % every_ == 0 && points_.size() < max_points_)
    points_.push_back(sim.center_of_mass());
  return true;
}

}  // namespace sg
