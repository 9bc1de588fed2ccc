// The centre-of-mass trail drawn behind the robot (the app's viewport, `sensegraph snapshot`):
// an observer of the run loop that keeps one COM point every kTrailPeriod of motion time.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/experiment/run_loop.h"

namespace sg {

constexpr double kTrailPeriod = 0.02;  // s of motion time between trail points

class ComTrail : public RunObserver {
 public:
  // Keeps at most max_points (the oldest are kept: a trail is drawn from the start).
  explicit ComTrail(double dt, std::size_t max_points = 1 << 20);

  void begin(const Simulation& sim) override;  // the first point, where the motion starts
  bool after_step(const Simulation& sim, long steps_done) override;

  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  std::vector<Eigen::Vector3d> take() { return std::move(points_); }

 private:
  int every_;
  std::size_t max_points_;
  std::vector<Eigen::Vector3d> points_;
};

}  // namespace sg
