// Normalisation (Sec. II-A) and the metric of the normalised space.
#include <gtest/gtest.h>

#include <random>

#include "core/graph/normaliser.h"
#include "core/graph/state_metric.h"

namespace sg {
namespace {

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

TEST(Normaliser, DividesByThreeSigmaAndTimeScale) {
  // 3 sigma = 0.03 rad, 0.06 rad and 1.5 N; time scale 50 ms.
  const Normaliser n(vec({0.01, 0.02}), vec({0.5}));
  const Eigen::VectorXd s = n.normalise({vec({0.03, -0.06}), vec({3.0}), 0.1});
  ASSERT_EQ(s.size(), 4);
  EXPECT_DOUBLE_EQ(s[0], 1.0);   // 0.03 / 0.03
  EXPECT_DOUBLE_EQ(s[1], -1.0);  // -0.06 / 0.06
  EXPECT_DOUBLE_EQ(s[2], 2.0);   // 3 / 1.5
  EXPECT_DOUBLE_EQ(s[3], 2.0);   // 0.1 s / 0.05 s
  EXPECT_EQ(n.dimension(), 4u);
}

TEST(Normaliser, WrapsTimeIntoTheCycleOfAPeriodicMotion) {
  const Normaliser n(vec({0.01}), vec({}), 0.05, 4.0);
  EXPECT_DOUBLE_EQ(n.cycle_time(4.1), 4.1 - 4.0);
  EXPECT_DOUBLE_EQ(n.cycle_time(-0.1), 3.9);
  EXPECT_DOUBLE_EQ(n.cycle_time(8.0), 0.0);
  EXPECT_NEAR(n.normalise({vec({0.0}), vec({}), 4.1})[1], 2.0, 1e-12);  // 0.1 s / 50 ms
  EXPECT_DOUBLE_EQ(n.metric().time_period(), 80.0);                     // 4 s / 50 ms
  // A motion that does not repeat keeps its time as it is.
  const Normaliser once(vec({0.01}), vec({}), 0.05, 0.0);
  EXPECT_DOUBLE_EQ(once.cycle_time(4.1), 4.1);
  EXPECT_FALSE(once.metric().periodic());
}

TEST(Normaliser, RejectsWrongSizesAndBadSigmas) {
  const Normaliser n(vec({0.01, 0.01}), vec({0.5}));
  EXPECT_THROW(n.normalise({vec({0.0}), vec({0.0}), 0.0}), std::invalid_argument);
  EXPECT_THROW(n.normalise({vec({0.0, 0.0}), vec({}), 0.0}), std::invalid_argument);
  EXPECT_THROW(Normaliser(vec({0.0}), vec({})), std::invalid_argument);
  EXPECT_THROW(Normaliser(vec({0.01}), vec({-1.0})), std::invalid_argument);
  EXPECT_THROW(Normaliser(vec({0.01}), vec({}), 0.0), std::invalid_argument);
  EXPECT_THROW(Normaliser(vec({0.01}), vec({}), 0.05, -1.0), std::invalid_argument);
}

TEST(StateMetric, IsTheInfinityNorm) {
  const StateMetric m(3, 0.0);
  const double a[] = {0.0, 1.0, 5.0};
  const double b[] = {0.5, -1.0, 4.0};
  EXPECT_DOUBLE_EQ(m.distance(a, b), 2.0);  // max(0.5, 2, 1)
  // Early exit returns a partial maximum that is still above the bound.
  EXPECT_GT(m.distance(a, b, 0.1), 0.1);
}

TEST(StateMetric, MeasuresTimeAroundTheCycle) {
  const StateMetric periodic(2, 80.0);
  const double end_of_cycle[] = {0.0, 79.0};
  const double start_of_cycle[] = {0.0, 1.0};
  EXPECT_DOUBLE_EQ(periodic.distance(end_of_cycle, start_of_cycle), 2.0);  // 1 + 1 around
  const StateMetric linear(2, 0.0);
  EXPECT_DOUBLE_EQ(linear.distance(end_of_cycle, start_of_cycle), 78.0);
  // Only the last coordinate is time.
  const double x[] = {79.0, 0.0};
  const double y[] = {1.0, 0.0};
  EXPECT_DOUBLE_EQ(periodic.distance(x, y), 78.0);
}

TEST(StateMetric, AxisGapIsTheSmallestDistanceToAnInterval) {
  const StateMetric m(2, 80.0);
  EXPECT_DOUBLE_EQ(m.axis_gap(1, 79.0, 0.0, 2.0), 1.0);   // around: 79 -> 80 = 0
  EXPECT_DOUBLE_EQ(m.axis_gap(1, 40.0, 0.0, 2.0), 38.0);  // straight to 2
  EXPECT_DOUBLE_EQ(m.axis_gap(1, 1.0, 0.0, 2.0), 0.0);    // inside
  EXPECT_DOUBLE_EQ(m.axis_gap(0, 79.0, 0.0, 2.0), 77.0);  // not the time axis
  // Against brute force: the gap never exceeds, and closely matches, the distance of the
  // nearest of many points inside the interval.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 80.0);
  for (int trial = 0; trial < 2000; ++trial) {
    double lo = u(rng), hi = u(rng);
    if (lo > hi) std::swap(lo, hi);
    const double q = u(rng);
    const double gap = m.axis_gap(1, q, lo, hi);
    double best = 1e300;
    for (int k = 0; k <= 1000; ++k) {
      const double p = k == 1000 ? hi : lo + (hi - lo) * k / 1000.0;
      const double d = m.axis_distance(1, q, p);
      ASSERT_LE(gap, d);
      best = std::min(best, d);
    }
    ASSERT_NEAR(gap, best, (hi - lo) / 1000.0 + 1e-12);
  }
}

}  // namespace
}  // namespace sg
