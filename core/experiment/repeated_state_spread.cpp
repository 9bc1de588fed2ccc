#include "core/experiment/repeated_state_spread.h"

#include <cmath>

#include "core/sim/simulation.h"

namespace sg {

RepeatedStateObserver::RepeatedStateObserver(const RobotModel& robot, long period_steps,
                                             long sample_steps, double Delta, int skip_periods)
    : angle_scale_(1.0 / (3.0 * robot.sensors.encoder_sigma)),
      force_scale_(1.0 / (3.0 * robot.sensors.fsr_sigma)),
      period_steps_(period_steps),
      sample_steps_(sample_steps),
      skip_steps_(skip_periods * period_steps),
      Delta_(Delta),
      phases_(static_cast<std::size_t>((period_steps + sample_steps - 1) / sample_steps)) {}

bool RepeatedStateObserver::after_step(const Simulation& sim, long steps_done) {
  if (steps_done < skip_steps_) return true;
  const long phase_step = (steps_done - skip_steps_) % period_steps_;
  if (phase_step % sample_steps_ != 0) return true;
  const Eigen::Index joints = sim.joint_angles().size();
  Eigen::VectorXd reading(joints + sim.fsr_forces().size()), truth(reading.size());
  reading << angle_scale_ * sim.joint_angles(), force_scale_ * sim.fsr_forces();
  truth << angle_scale_ * sim.true_joint_angles(), force_scale_ * sim.true_fsr_forces();
  Phase& p = phases_[static_cast<std::size_t>(phase_step / sample_steps_)];
  if (p.reading.size() == reading.size()) {
    const Eigen::VectorXd dr = reading - p.reading, dt = truth - p.truth;
    // In stated sigmas: a normalised unit is 3 sigma.
    enc_reading_sq_ += 9 * dr.head(joints).squaredNorm();
    enc_true_sq_ += 9 * dt.head(joints).squaredNorm();
    fsr_reading_sq_ += 9 * dr.tail(dr.size() - joints).squaredNorm();
    fsr_true_sq_ += 9 * dt.tail(dt.size() - joints).squaredNorm();
    enc_n_ += joints;
    fsr_n_ += dr.size() - joints;
    ++pairs_;
    if (dr.cwiseAbs().maxCoeff() > Delta_) ++beyond_reading_;
    if (dt.cwiseAbs().maxCoeff() > Delta_) ++beyond_true_;
  }
  p.reading = std::move(reading);
  p.truth = std::move(truth);
  return true;
}

RepeatedStateSpread RepeatedStateObserver::result() const {
  RepeatedStateSpread r;
  // A difference of two independent readings has twice one reading's variance.
  const auto sd = [](double sq, long n) { return n > 0 ? std::sqrt(sq / (2.0 * n)) : 0.0; };
  r.encoder_reading = sd(enc_reading_sq_, enc_n_);
  r.encoder_true = sd(enc_true_sq_, enc_n_);
  r.fsr_reading = sd(fsr_reading_sq_, fsr_n_);
  r.fsr_true = sd(fsr_true_sq_, fsr_n_);
  r.pairs = pairs_;
  if (pairs_ > 0) {
    r.beyond_delta_reading = static_cast<double>(beyond_reading_) / pairs_;
    r.beyond_delta_true = static_cast<double>(beyond_true_) / pairs_;
  }
  return r;
}

}  // namespace sg
