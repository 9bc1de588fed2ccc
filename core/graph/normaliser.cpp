#include "core/graph/normaliser.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sg {

namespace {

Eigen::VectorXd inverse_three_sigma(const Eigen::VectorXd& sigma, const char* what) {
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    if (!(sigma[i] > 0.0) || !std::isfinite(sigma[i])) {
      throw std::invalid_argument(std::string("Normaliser: ") + what + " sigma " +
                                  std::to_string(i) + " must be finite and > 0");
    }
  }
  return (3.0 * sigma).cwiseInverse();
}

}  // namespace

Normaliser::Normaliser(Eigen::VectorXd encoder_sigma, Eigen::VectorXd fsr_sigma, double time_scale,
                       double period)
    : angle_scale_(inverse_three_sigma(encoder_sigma, "encoder")),
      force_scale_(inverse_three_sigma(fsr_sigma, "FSR")),
      time_scale_(time_scale),
      period_(period) {
  if (!(time_scale_ > 0.0) || !std::isfinite(time_scale_)) {
    throw std::invalid_argument("Normaliser: time scale must be finite and > 0");
  }
  if (!(period_ >= 0.0) || !std::isfinite(period_)) {
    throw std::invalid_argument("Normaliser: period must be finite and >= 0");
  }
}

double Normaliser::cycle_time(double time) const {
  if (period_ <= 0.0) return time;
  double t = std::fmod(time, period_);
  if (t < 0.0) t += period_;
  // fmod of a tiny negative number plus the period can round up to the period itself.
  return t >= period_ ? 0.0 : t;
}

Eigen::VectorXd Normaliser::normalise(const SensoryState& state) const {
  if (state.angles.size() != angle_scale_.size() || state.forces.size() != force_scale_.size()) {
    throw std::invalid_argument("Normaliser: state has " + std::to_string(state.angles.size()) +
                                " angles and " + std::to_string(state.forces.size()) +
                                " forces, expected " + std::to_string(angle_scale_.size()) +
                                " and " + std::to_string(force_scale_.size()));
  }
  Eigen::VectorXd out(static_cast<Eigen::Index>(dimension()));
  out << state.angles.cwiseProduct(angle_scale_), state.forces.cwiseProduct(force_scale_),
      cycle_time(state.time) / time_scale_;
  return out;
}

StateMetric Normaliser::metric() const {
  // The wrapped time coordinate is cycle_time / time_scale. Division rounds monotonically, so
  // it never exceeds period / time_scale; at worst it equals it, which the metric treats as 0.
  return StateMetric(dimension(), period_ / time_scale_);
}

}  // namespace sg
