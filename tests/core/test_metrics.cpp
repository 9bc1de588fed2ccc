// The paper's velocity v(t) (Sec. III) and the roll variance.
#include <gtest/gtest.h>

#include <cmath>

#include "core/experiment/metrics.h"

namespace sg {
namespace {

TEST(VelocityMeter, ConstantSpeedGivesThatSpeed) {
  VelocityMeter v(0.01);  // T = 4 s
  const Eigen::Vector3d velocity(0.05, 0.02, 0.0);
  for (int i = 0; i < 1200; ++i) v.add(velocity * (i * 0.01));
  EXPECT_NEAR(v.current(), velocity.norm(), 1e-9);
  EXPECT_NEAR(v.mean(), velocity.norm(), 1e-9);
  EXPECT_EQ(v.history().size(), 1200u - 800u + 1u);
}

TEST(VelocityMeter, UndefinedBeforeTwoWindows) {
  VelocityMeter v(0.01);
  for (int i = 0; i < 799; ++i) v.add(Eigen::Vector3d(i * 0.001, 0, 0));
  EXPECT_TRUE(std::isnan(v.current()));
  EXPECT_TRUE(std::isnan(v.mean()));
  v.add(Eigen::Vector3d(0.799, 0, 0));
  EXPECT_FALSE(std::isnan(v.current()));
}

TEST(VelocityMeter, LateralSwingsAverageOut) {
  // A COM swinging sideways with a 1 s period while moving forward at 5 cm/s: the window
  // averages remove the swing, as the paper intends.
  VelocityMeter v(0.01);
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.01;
    v.add(Eigen::Vector3d(0.05 * t, 0.03 * std::sin(2 * M_PI * t), 0));
  }
  EXPECT_NEAR(v.mean(), 0.05, 1e-6);
}

TEST(VelocityMeter, WithoutTheHistoryTheMeanIsTheSameAndNothingIsKept) {
  // Hours-long runs drop the v(t) series; the metrics must not change with it.
  VelocityMeter with(0.01), without(0.01, kVelocityWindow, false);
  for (int i = 0; i < 3000; ++i) {
    const double t = i * 0.01;
    const Eigen::Vector3d com(0.05 * t + 0.01 * std::sin(3 * t), 0.02 * std::cos(t), 0);
    with.add(com);
    without.add(com);
  }
  EXPECT_TRUE(without.history().empty());
  EXPECT_EQ(with.history().size(), 3000u - 800u + 1u);
  EXPECT_DOUBLE_EQ(without.mean(), with.mean());
  EXPECT_DOUBLE_EQ(without.current(), with.current());
}

TEST(VelocityMeter, StandingStillIsZero) {
  VelocityMeter v(0.01);
  for (int i = 0; i < 900; ++i) v.add(Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(v.mean(), 0.0, 1e-12);
}

TEST(RunningVariance, MatchesTheDefinition) {
  RunningVariance r;
  for (double x : {0.1, -0.1, 0.2, -0.2}) r.add(x);
  EXPECT_NEAR(r.mean(), 0.0, 1e-15);
  EXPECT_NEAR(r.variance(), (0.01 + 0.01 + 0.04 + 0.04) / 4, 1e-15);
  EXPECT_EQ(r.count(), 4);
  EXPECT_TRUE(std::isnan(RunningVariance().variance()));
}

}  // namespace
}  // namespace sg
