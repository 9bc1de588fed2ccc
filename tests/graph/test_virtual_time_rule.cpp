// The virtual-time rule (Sec. II-B) on the cycle and on a line.
#include <gtest/gtest.h>

#include "core/graph/virtual_time_rule.h"

namespace sg {
namespace {

GraphMetadata metadata(double period) {
  GraphMetadata m;
  m.period = period;
  m.Delta = 2.0;
  m.time_scale = 0.05;
  return m;
}

TEST(VirtualTimeRule, OnACycleLaterMeansAheadByLessThanTheHorizon) {
  const VirtualTimeRule rule(metadata(2.0));  // Theta 1.8 s, P - Theta 0.2 s = 2 Delta * 50 ms
  EXPECT_DOUBLE_EQ(rule.Theta(), 1.8);
  EXPECT_NEAR(rule.horizon(), 0.2, 1e-12);
  EXPECT_TRUE(rule.is_later(0.6, 0.5));
  EXPECT_FALSE(rule.is_later(0.5, 0.5));   // not the same time
  EXPECT_FALSE(rule.is_later(0.45, 0.5));  // behind
  EXPECT_FALSE(rule.is_later(0.9, 0.5));   // literal n^t > t*, but beyond the horizon
  // The paper's restart case, n^t - t* < -Theta: 1.95 -> 0.05 is 0.1 s ahead on the cycle.
  EXPECT_TRUE(rule.is_later(0.05, 1.95));
  // The loop the literal rule allows: from t* = 0, 1.9 s is 0.1 s behind.
  EXPECT_FALSE(rule.is_later(1.9, 0.0));
  EXPECT_NEAR(rule.time_ahead(1.9, 0.0), 1.9, 1e-12);
  EXPECT_NEAR(rule.time_ahead(0.05, 1.95), 0.1, 1e-12);
}

TEST(VirtualTimeRule, TheHorizonIsNeverShorterThanAHypercube) {
  // P - Theta = 0.1 s, but a node spans 2 Delta * 50 ms = 0.2 s of motion time.
  const VirtualTimeRule rule(metadata(1.0));
  EXPECT_NEAR(rule.horizon(), 0.2, 1e-12);
  EXPECT_TRUE(rule.is_later(0.15, 0.0));
  // A longer horizon from an explicit Theta.
  const VirtualTimeRule wide(metadata(1.0), 0.5);
  EXPECT_NEAR(wide.horizon(), 0.5, 1e-12);
  EXPECT_TRUE(wide.is_later(0.45, 0.0));
}

TEST(VirtualTimeRule, AMotionThatDoesNotRepeatUsesThePlainOrder) {
  const VirtualTimeRule rule(metadata(0.0));
  EXPECT_FALSE(rule.periodic());
  EXPECT_TRUE(rule.is_later(5.0, 0.1));
  EXPECT_FALSE(rule.is_later(0.05, 0.1));
}

}  // namespace
}  // namespace sg
