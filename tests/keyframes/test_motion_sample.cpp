// q(t): Motion::sample and the interpolation pieces behind it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "keyframes/interpolation.h"
#include "keyframes/motion.h"

namespace sg {
namespace {

// A motion of one joint "j" with keys (time, angle), all of one interpolation kind.
Motion one_joint(std::vector<std::pair<double, double>> keys, Interpolation interp,
                 bool loop = false, double period = 0) {
  Motion motion;
  motion.name = "m";
  motion.joints = {"j"};
  for (const auto& [time, angle] : keys) motion.keys.push_back(Key{time, {angle}, interp, {}});
  motion.loop = loop;
  motion.period = period;
  return motion;
}

double q(const Motion& motion, double t) {
  return motion.sample(t)[0];
}

// One-sided difference quotients at t, to compare slopes from the left and the right.
double left_slope(const Motion& motion, double t, double h = 1e-6) {
  return (q(motion, t) - q(motion, t - h)) / h;
}
double right_slope(const Motion& motion, double t, double h = 1e-6) {
  return (q(motion, t + h) - q(motion, t)) / h;
}

TEST(Interpolation, NamesRoundTrip) {
  for (Interpolation interp : {Interpolation::Step, Interpolation::Linear, Interpolation::Cubic}) {
    EXPECT_EQ(interpolation_from_name(interpolation_name(interp)), interp);
  }
  EXPECT_EQ(interpolation_name(Interpolation::Cubic), "cubic");
  EXPECT_FALSE(interpolation_from_name("Cubic").has_value());
  EXPECT_FALSE(interpolation_from_name("spline").has_value());
}

TEST(Interpolation, MonotoneTangent) {
  // Equal intervals and slopes: the common slope.
  EXPECT_DOUBLE_EQ(monotone_tangent(1, 2, 1, 2), 2);
  // A turning point or a flat neighbour: zero, so the curve cannot overshoot the key.
  EXPECT_EQ(monotone_tangent(1, 2, 1, -1), 0);
  EXPECT_EQ(monotone_tangent(1, 0, 1, 3), 0);
  EXPECT_EQ(monotone_tangent(1, -3, 1, 0), 0);
  // Same sign: between the two slopes, never more than three times the smaller.
  const double m = monotone_tangent(0.1, 10, 2, 0.5);
  EXPECT_GT(m, 0.5);
  EXPECT_LT(m, 10);
  EXPECT_LE(m, 3 * 0.5);
  EXPECT_LT(monotone_tangent(1, -1, 1, -4), 0);
  // Uneven spacing: the slope of the shorter interval weighs more.
  EXPECT_GT(monotone_tangent(0.1, 4, 1, 1), monotone_tangent(1, 4, 0.1, 1));
}

TEST(Interpolation, HermiteEndsAndRange) {
  EXPECT_EQ(monotone_hermite(0.3, 0.9, 1, 2, 0.5, 0), 0.3);
  EXPECT_DOUBLE_EQ(monotone_hermite(0.3, 0.9, 1, 2, 0.5, 1), 0.9);
  // Tangents far too steep for the interval would overshoot; the result stays in range.
  for (double s = 0; s <= 1; s += 0.01) {
    const double y = monotone_hermite(0, 1, 50, 50, 1, s);
    EXPECT_GE(y, 0);
    EXPECT_LE(y, 1);
  }
  EXPECT_DOUBLE_EQ(lerp(2, 4, 0.25), 2.5);
}

TEST(MotionSample, ExactAtKeysForEveryKind) {
  const std::vector<std::pair<double, double>> keys = {
      {0.0, 0.1234567}, {0.37, -0.7766}, {1.1, 1.0e-3}, {2.0, 0.5}};
  for (Interpolation interp : {Interpolation::Step, Interpolation::Linear, Interpolation::Cubic}) {
    for (bool loop : {false, true}) {
      const Motion motion = one_joint(keys, interp, loop, loop ? 2.5 : 0);
      for (const auto& [time, angle] : keys) {
        EXPECT_EQ(q(motion, time), angle)
            << interpolation_name(interp) << " loop=" << loop << " t=" << time;
      }
    }
  }
}

TEST(MotionSample, LinearIsAStraightLine) {
  const Motion motion = one_joint({{1.0, 0.2}, {3.0, 1.0}}, Interpolation::Linear);
  EXPECT_DOUBLE_EQ(q(motion, 2.0), 0.6);
  EXPECT_DOUBLE_EQ(q(motion, 1.5), 0.4);
  EXPECT_DOUBLE_EQ(q(motion, 2.9), 0.96);
}

TEST(MotionSample, StepHoldsUntilTheNextKey) {
  const Motion motion = one_joint({{0.0, 0.2}, {1.0, -0.4}, {2.0, 0.9}}, Interpolation::Step);
  EXPECT_EQ(q(motion, 0.5), 0.2);
  EXPECT_EQ(q(motion, std::nextafter(1.0, 0.0)), 0.2);
  EXPECT_EQ(q(motion, 1.0), -0.4);
  EXPECT_EQ(q(motion, 1.999), -0.4);
  EXPECT_EQ(q(motion, 2.0), 0.9);
}

TEST(MotionSample, EachSegmentUsesTheKindOfItsStartKey) {
  Motion motion = one_joint({{0.0, 0.0}, {1.0, 1.0}, {2.0, 0.0}}, Interpolation::Linear);
  motion.keys[0].interp = Interpolation::Step;
  EXPECT_EQ(q(motion, 0.5), 0.0);         // step segment
  EXPECT_DOUBLE_EQ(q(motion, 1.5), 0.5);  // linear segment
}

TEST(MotionSample, CubicIsMonotoneOnAMonotoneSequence) {
  // Uneven spacing and uneven steps, which overshoot with plain Catmull-Rom tangents.
  const Motion motion =
      one_joint({{0.0, 0.0}, {0.1, 0.9}, {1.0, 1.0}, {1.2, 1.8}, {3.0, 2.0}}, Interpolation::Cubic);
  double previous = q(motion, 0);
  for (double t = 0; t <= 3.0; t += 0.001) {
    const double y = q(motion, t);
    EXPECT_GE(y, previous) << "t=" << t;
    previous = y;
  }
  // Within each segment, between its two keys.
  for (std::size_t i = 0; i + 1 < motion.keys.size(); ++i) {
    const Key& a = motion.keys[i];
    const Key& b = motion.keys[i + 1];
    for (double s = 0; s <= 1; s += 0.01) {
      const double y = q(motion, a.time + s * (b.time - a.time));
      EXPECT_GE(y, a.angles[0]);
      EXPECT_LE(y, b.angles[0]);
    }
  }
}

TEST(MotionSample, CubicDoesNotOvershootAPeak) {
  const Motion motion = one_joint({{0.0, 0.0}, {0.3, 1.0}, {2.0, 0.0}}, Interpolation::Cubic);
  for (double t = 0; t <= 2.0; t += 0.001) {
    EXPECT_LE(q(motion, t), 1.0) << "t=" << t;
    EXPECT_GE(q(motion, t), 0.0) << "t=" << t;
  }
  EXPECT_EQ(q(motion, 0.3), 1.0);
  EXPECT_NEAR(left_slope(motion, 0.3), 0.0, 1e-4);  // it turns exactly at the key
  EXPECT_NEAR(right_slope(motion, 0.3), 0.0, 1e-4);
}

TEST(MotionSample, CubicIsC1AtKeysWithUnevenSpacing) {
  const Motion motion =
      one_joint({{0.0, 0.0}, {0.3, 0.5}, {1.5, 0.6}, {2.0, 1.5}, {2.2, 1.6}}, Interpolation::Cubic);
  for (double t : {0.3, 1.5, 2.0}) {
    const double left = left_slope(motion, t);
    const double right = right_slope(motion, t);
    EXPECT_GT(std::fabs(left), 0.01) << "t=" << t;  // a real slope, not a flat spot
    EXPECT_NEAR(left, right, 1e-4) << "t=" << t;
  }
  // A motion that does not loop starts and ends at rest.
  EXPECT_NEAR(right_slope(motion, 0.0), 0.0, 1e-4);
  EXPECT_NEAR(left_slope(motion, 2.2), 0.0, 1e-4);
}

TEST(MotionSample, CubicNeverLeavesTheRangeOfItsKeys) {
  // Random motions with keys at the joint limits: no sample may pass a limit, not even by
  // rounding.
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> gap(0.01, 1.0);
  std::uniform_int_distribution<int> kind(0, 2);
  const double lower = -1.3;
  const double upper = 0.7;
  const auto angle = [&] {
    switch (kind(rng)) {
      case 0:
        return lower;
      case 1:
        return upper;
      default:
        return lower + (upper - lower) * gap(rng);
    }
  };
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<std::pair<double, double>> keys;
    double t = 0;
    for (int i = 0; i < 6; ++i) {
      keys.emplace_back(t, angle());
      t += gap(rng);
    }
    const Motion motion = one_joint(keys, Interpolation::Cubic, trial % 2 == 1, t);
    for (double s = -0.5; s < t + 0.5; s += 0.0037) {
      const double y = q(motion, s);
      ASSERT_LE(y, upper) << "trial " << trial << " t=" << s;
      ASSERT_GE(y, lower) << "trial " << trial << " t=" << s;
    }
  }
}

TEST(MotionSample, NonLoopHoldsTheEndPoses) {
  for (Interpolation interp : {Interpolation::Step, Interpolation::Linear, Interpolation::Cubic}) {
    const Motion motion = one_joint({{0.5, 0.25}, {1.5, -0.75}}, interp);
    EXPECT_EQ(q(motion, 0.0), 0.25);
    EXPECT_EQ(q(motion, -10.0), 0.25);
    EXPECT_EQ(q(motion, 1.6), -0.75);
    EXPECT_EQ(q(motion, 1e9), -0.75);
    EXPECT_EQ(q(motion, std::numeric_limits<double>::infinity()), -0.75);
  }
}

TEST(MotionSample, LoopWrapsAround) {
  for (Interpolation interp : {Interpolation::Linear, Interpolation::Cubic}) {
    const double period = 2.4;
    const Motion motion = one_joint({{0.0, 0.0}, {0.6, 0.8}, {1.5, -0.3}}, interp, true, period);
    for (double x : {0.0, 0.1, 0.6, 1.0, 1.9, 2.3}) {
      EXPECT_NEAR(q(motion, period + x), q(motion, x), 1e-12) << "x=" << x;
      EXPECT_NEAR(q(motion, x - period), q(motion, x), 1e-12) << "x=" << x;
      EXPECT_NEAR(q(motion, x - 7 * period), q(motion, x), 1e-12) << "x=" << x;
      EXPECT_NEAR(q(motion, x + 1000 * period), q(motion, x), 1e-9) << "x=" << x;
    }
    // The seam segment runs from the last key back to the first.
    EXPECT_NEAR(q(motion, period - 1e-9), 0.0, 1e-6);
    EXPECT_NE(q(motion, 2.0), -0.3);
  }
}

TEST(MotionSample, LoopSeamSegmentWhenTheFirstKeyIsNotAtZero) {
  // Keys at 0.2 and 1.0 with period 2: t in [1.0, 2.2) runs from the second key to the first,
  // so t = 0.1 (= 2.1 wrapped) is 1.1 s into that 1.2 s segment.
  const Motion motion = one_joint({{0.2, 1.0}, {1.0, -1.0}}, Interpolation::Linear, true, 2.0);
  EXPECT_NEAR(q(motion, 0.1), -1.0 + 2.0 * (1.1 / 1.2), 1e-12);
  EXPECT_NEAR(q(motion, 1.6), 0.0, 1e-12);
  EXPECT_NEAR(q(motion, -0.4), 0.0, 1e-12);
}

TEST(MotionSample, CubicLoopIsC1AtTheSeam) {
  const double period = 2.0;
  const Motion motion = one_joint({{0.0, 0.2}, {0.7, 1.0}, {1.2, 0.9}, {1.6, 0.1}},
                                  Interpolation::Cubic, true, period);
  // The first key lies between its wrapped neighbours (0.1 before, 1.0 after), so the curve
  // passes it with a real slope that must match on both sides of the seam.
  const double before_seam = (q(motion, period) - q(motion, period - 1e-6)) / 1e-6;
  const double after_seam = right_slope(motion, 0.0);
  EXPECT_GT(after_seam, 0.1);
  EXPECT_NEAR(before_seam, after_seam, 1e-4);
  EXPECT_NEAR(left_slope(motion, 0.0), after_seam, 1e-4);
  EXPECT_NEAR(left_slope(motion, 1.6), right_slope(motion, 1.6), 1e-4);
}

TEST(MotionSample, TwoKeyCubicLoopIsSmooth) {
  const Motion motion = one_joint({{0.0, -0.5}, {1.0, 0.5}}, Interpolation::Cubic, true, 2.0);
  // Both keys are extrema of the loop, so it turns at each with zero slope.
  EXPECT_NEAR(right_slope(motion, 0.0), 0.0, 1e-4);
  EXPECT_NEAR(left_slope(motion, 1.0), 0.0, 1e-4);
  EXPECT_NEAR(q(motion, 0.5), 0.0, 1e-12);
  EXPECT_NEAR(q(motion, 1.5), 0.0, 1e-12);
}

TEST(MotionSample, SingleKeyIsAConstantPose) {
  for (bool loop : {false, true}) {
    const Motion motion = one_joint({{0.4, 0.33}}, Interpolation::Cubic, loop, loop ? 1.0 : 0.0);
    for (double t : {-5.0, 0.0, 0.4, 0.9, 17.3}) EXPECT_EQ(q(motion, t), 0.33);
  }
}

TEST(MotionSample, SamplesEveryJoint) {
  Motion motion;
  motion.joints = {"a", "b", "c"};
  motion.keys = {Key{0.0, {0.0, 1.0, -1.0}, Interpolation::Linear, {}},
                 Key{1.0, {1.0, 1.0, 1.0}, Interpolation::Linear, {}}};
  const Eigen::VectorXd mid = motion.sample(0.5);
  ASSERT_EQ(mid.size(), 3);
  EXPECT_DOUBLE_EQ(mid[0], 0.5);
  EXPECT_DOUBLE_EQ(mid[1], 1.0);
  EXPECT_DOUBLE_EQ(mid[2], 0.0);
}

TEST(MotionSample, NoKeysIsAZeroPose) {
  Motion motion;
  motion.joints = {"a", "b"};
  EXPECT_EQ(motion.sample(1.0), Eigen::VectorXd::Zero(2));
}

TEST(MotionSample, RejectsTimesItCannotMap) {
  const Motion motion = one_joint({{0.0, 0.0}, {1.0, 1.0}}, Interpolation::Linear, true, 2.0);
  EXPECT_THROW(motion.sample(std::nan("")), std::invalid_argument);
  EXPECT_THROW(motion.sample(std::numeric_limits<double>::infinity()), std::invalid_argument);
  Motion broken = motion;
  broken.keys[1].angles.clear();
  EXPECT_THROW(broken.sample(0.5), std::invalid_argument);
}

TEST(Motion, DurationAndJointIndex) {
  Motion motion = one_joint({{0.0, 0.0}, {1.5, 1.0}}, Interpolation::Linear);
  EXPECT_EQ(motion.duration(), 1.5);
  motion.loop = true;
  motion.period = 2.0;
  EXPECT_EQ(motion.duration(), 2.0);
  EXPECT_EQ(Motion{}.duration(), 0.0);
  motion.joints = {"l_hip_yaw", "neck_yaw"};
  EXPECT_EQ(motion.joint_index("neck_yaw"), 1);
  EXPECT_EQ(motion.joint_index("l_hip_yaw"), 0);
  EXPECT_EQ(motion.joint_index("waist_yaw"), -1);
}

}  // namespace
}  // namespace sg
