#include "core/experiment/noisy_transition_source.h"

#include <cmath>
#include <stdexcept>

namespace sg {

NoisyTransitionSource::NoisyTransitionSource(const Motion& motion, double dt,
                                             double transition_time, std::uint64_t noise_seed,
                                             const RunMeter& meter, double tempo,
                                             const EtaParams& eta)
    : motion_(motion),
      dt_(dt),
      t_T_(transition_time),
      tempo_(tempo),
      eta_(eta),
      noise_(noise_seed),
      meter_(meter) {
  if (!(transition_time > 0))
    throw std::invalid_argument("open-loop noise baseline needs a positive transition time");
  if (!(tempo > 0.0) || !std::isfinite(tempo))
    throw std::invalid_argument("the tempo must be finite and > 0");
  from_ = to_ = motion.sample(0.0);
}

const Eigen::VectorXd& NoisyTransitionSource::targets(const Simulation& /*sim*/, long step) {
  const double t = static_cast<double>(step) * dt_;
  while (t >= next_start_) {
    from_ = to_;
    start_ = next_start_;
    next_start_ += t_T_;
    to_ = motion_.sample(tempo_ == 1.0 ? next_start_ : tempo_ * next_start_);
    const double v = meter_.velocity_cm_s();
    if (!std::isnan(v)) noise_.perturb(to_, eta(v, eta_));
  }
  const double a = (t - start_) / t_T_;
  q_ = from_ + a * (to_ - from_);
  return q_;
}

}  // namespace sg
