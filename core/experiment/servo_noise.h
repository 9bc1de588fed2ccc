// Servo noise to get a stuck robot moving again (Sec. III-C): Gaussian noise on the motor
// target angles whose standard deviation eta(v) falls as the robot's velocity rises -- "more
// deterministic the better the conditions are".
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace sg {

struct EtaParams {
  double alpha, beta, gamma;        // standard deviations, radians
  double v_alpha, v_beta, v_gamma;  // velocities, cm/s, increasing

  // The genetic algorithm's values: alpha 0.035, beta 0.014, gamma 0.0064 rad; v_alpha 3.8,
  // v_beta 5.9, v_gamma 6.4 cm/s.
  static constexpr EtaParams paper() { return {0.035, 0.014, 0.0064, 3.8, 5.9, 6.4}; }
};

// The paper's piecewise-linear eta(v), v in cm/s, result in radians. Its third piece is read
// as beta + (v - v_beta) / (v_gamma - v_beta) * (gamma - beta): with the printed denominator
// (v_beta - v_gamma) eta would rise from beta to 2 beta - gamma (0.0216 rad) on
// (v_beta, v_gamma] and then drop to gamma at v_gamma, contradicting "a decreasing function of
// velocity". With this reading eta is continuous and non-increasing.
double eta(double v_cm_s, const EtaParams& p = EtaParams::paper());

// Seeded standard normal samples, reproducible across platforms: std::mt19937_64 is fully
// specified by the standard and the Box-Muller transform is written out here, whereas
// std::normal_distribution's algorithm is left to each standard library, so the same seed
// would give other noise under another toolchain. (std::log/cos/sin may still differ in the
// last bit between C libraries.)
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : engine_(seed) {}

  // One N(0, 1) sample.
  double standard_normal();
  // Adds independent N(0, sigma^2) noise to every target angle; sigma = 0 leaves them alone
  // (and draws nothing, so the stream does not depend on how often the noise was off).
  void perturb(Eigen::VectorXd& targets, double sigma);

 private:
  double uniform_open_closed();  // in (0, 1]

  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace sg
