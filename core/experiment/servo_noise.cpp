#include "core/experiment/servo_noise.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sg {

double eta(double v, const EtaParams& p) {
  if (std::isnan(v)) throw std::invalid_argument("eta: velocity is NaN");
  if (v <= p.v_alpha) return p.alpha;
  if (v <= p.v_beta) return p.alpha + (v - p.v_alpha) / (p.v_beta - p.v_alpha) * (p.beta - p.alpha);
  if (v <= p.v_gamma) return p.beta + (v - p.v_beta) / (p.v_gamma - p.v_beta) * (p.gamma - p.beta);
  return p.gamma;
}

double GaussianNoise::uniform_open_closed() {
  // The top 53 bits as an integer in [0, 2^53), shifted to (0, 2^53]: a double in (0, 1],
  // never 0, so log() below is finite.
  const std::uint64_t bits = engine_() >> 11;
  return static_cast<double>(bits + 1) * 0x1.0p-53;
}

double GaussianNoise::standard_normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Box-Muller: two uniforms give two independent normals; the second is kept for next time.
  const double radius = std::sqrt(-2.0 * std::log(uniform_open_closed()));
  const double angle = 2.0 * std::numbers::pi * uniform_open_closed();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

void GaussianNoise::perturb(Eigen::VectorXd& targets, double sigma) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
    throw std::invalid_argument("GaussianNoise: sigma must be finite and >= 0");
  }
  if (sigma == 0.0) return;
  for (Eigen::Index i = 0; i < targets.size(); ++i) targets[i] += sigma * standard_normal();
}

}  // namespace sg
