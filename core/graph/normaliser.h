// Puts the heterogeneous senses on one scale (Sec. II-A): "joint angles and forces are divided
// by 3 times the standard deviation of the sensor errors and the time instant by 50 ms". In
// the resulting space a threshold Delta means "Delta/3 sensor sigmas" on every sensor and
// "Delta * 50 ms" on time, so one number bounds a whole node hypercube.
//
// The normalised state is one flat vector [angles..., forces..., time]; time is last, which is
// what StateMetric relies on.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "core/graph/sensory_state.h"
#include "core/graph/state_metric.h"

namespace sg {

class Normaliser {
 public:
  static constexpr double kPaperTimeScale = 0.05;  // s, the paper's 50 ms

  // encoder_sigma: per joint, radians; fsr_sigma: per FSR, newtons; all > 0. time_scale in
  // seconds (> 0). period: the motion period in seconds, 0 when the motion does not repeat;
  // for a periodic motion times are wrapped into [0, period) ("the time returns to 0 at every
  // cycle") and time distances are measured around the cycle.
  Normaliser(Eigen::VectorXd encoder_sigma, Eigen::VectorXd fsr_sigma,
             double time_scale = kPaperTimeScale, double period = 0.0);

  std::size_t joint_count() const { return static_cast<std::size_t>(angle_scale_.size()); }
  std::size_t fsr_count() const { return static_cast<std::size_t>(force_scale_.size()); }
  std::size_t dimension() const { return joint_count() + fsr_count() + 1; }
  double time_scale() const { return time_scale_; }
  double period() const { return period_; }

  // Motion time within the cycle: time mod period in [0, period), or time itself when the
  // motion is not periodic.
  double cycle_time(double time) const;

  // [angles / (3 sigma_enc), forces / (3 sigma_fsr), cycle_time / time_scale]. Throws
  // std::invalid_argument when the sizes do not match the sigmas.
  Eigen::VectorXd normalise(const SensoryState& state) const;

  // The metric of the normalised space (periodic on time when the motion is).
  StateMetric metric() const;

 private:
  Eigen::VectorXd angle_scale_;  // 1 / (3 sigma) per joint
  Eigen::VectorXd force_scale_;  // 1 / (3 sigma) per FSR
  double time_scale_;
  double period_;
};

}  // namespace sg
