// eta(v) of Sec. III-C and the seeded Gaussian noise on servo targets.
#include <gtest/gtest.h>

#include <cmath>

#include "core/experiment/servo_noise.h"

namespace sg {
namespace {

TEST(Eta, TakesThePaperValuesAtItsBreakpoints) {
  EXPECT_DOUBLE_EQ(eta(0.0), 0.035);
  EXPECT_DOUBLE_EQ(eta(-2.0), 0.035);  // moving backwards is as bad as standing still
  EXPECT_DOUBLE_EQ(eta(3.8), 0.035);
  EXPECT_NEAR(eta(5.9), 0.014, 1e-15);
  EXPECT_NEAR(eta(6.4), 0.0064, 1e-15);
  EXPECT_DOUBLE_EQ(eta(6.5), 0.0064);
  EXPECT_DOUBLE_EQ(eta(100.0), 0.0064);
}

TEST(Eta, IsLinearBetweenBreakpoints) {
  // Midpoints: (0.035 + 0.014) / 2 at (3.8 + 5.9) / 2, (0.014 + 0.0064) / 2 at (5.9 + 6.4) / 2.
  EXPECT_NEAR(eta(4.85), 0.0245, 1e-15);
  EXPECT_NEAR(eta(6.15), 0.0102, 1e-15);
  // A quarter of the way along the third piece: 0.014 - 0.25 * 0.0076.
  EXPECT_NEAR(eta(6.025), 0.0121, 1e-15);
}

TEST(Eta, IsContinuousAndNonIncreasing) {
  const EtaParams p = EtaParams::paper();
  for (double v : {p.v_alpha, p.v_beta, p.v_gamma}) {
    EXPECT_NEAR(eta(v - 1e-9), eta(v + 1e-9), 1e-9) << "jump at v = " << v;
  }
  double previous = eta(0.0);
  for (double v = 0.0; v < 10.0; v += 0.001) {
    ASSERT_LE(eta(v), previous + 1e-15) << v;
    previous = eta(v);
  }
}

TEST(GaussianNoise, IsReproducibleAndStandardNormal) {
  GaussianNoise a(42), b(42), c(43);
  std::vector<double> xs;
  for (int i = 0; i < 200000; ++i) {
    const double x = a.standard_normal();
    ASSERT_EQ(x, b.standard_normal());
    xs.push_back(x);
  }
  EXPECT_NE(xs[0], c.standard_normal());
  double mean = 0.0, var = 0.0;
  for (double x : xs) mean += x;
  mean /= static_cast<double>(xs.size());
  for (double x : xs) var += (x - mean) * (x - mean);
  var /= static_cast<double>(xs.size());
  // Standard errors at n = 200000: 0.0022 for the mean, 0.0032 for the variance.
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(var, 1.0, 0.015);
}

TEST(GaussianNoise, PerturbsEveryTargetBySigma) {
  GaussianNoise noise(1), reference(1);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(3, 0.5);
  noise.perturb(q, 0.0);
  EXPECT_EQ(q, Eigen::VectorXd::Constant(3, 0.5));
  noise.perturb(q, 0.02);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(q[i], 0.5 + 0.02 * reference.standard_normal());
  EXPECT_THROW(noise.perturb(q, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace sg
