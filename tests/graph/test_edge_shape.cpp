// EdgeShape: the recorded bend of an edge's command away from the straight line between its
// ends' targets, worked out by hand on one- and two-joint target streams.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/graph/edge_shape.h"

namespace sg {
namespace {

constexpr int K = EdgeShape::kSegments;

TEST(EdgeShape, AStraightTraversalHasNoBendAndAParabolaItsOwn) {
  // 17 samples (16 intervals, two per segment) of one joint going 0 -> 1 in a straight line,
  // and of a second joint on the parabola 4 f (1 - f), 0 at both ends.
  std::vector<double> held;
  for (int i = 0; i <= 16; ++i) {
    const double f = i / 16.0;
    held.push_back(f);
    held.push_back(4 * f * (1 - f));
  }
  EdgeShape shape;
  EXPECT_TRUE(shape.empty());
  shape.add_traversal(held.data(), 17, 2);
  ASSERT_EQ(shape.count(), 1);
  ASSERT_EQ(shape.offsets().rows(), 2);
  ASSERT_EQ(shape.offsets().cols(), K - 1);
  for (int k = 1; k < K; ++k) {
    const double f = static_cast<double>(k) / K;
    EXPECT_NEAR(shape.offsets()(0, k - 1), 0.0, 1e-15) << k;
    // Knots fall on samples (f = k/8 is sample 2k): the parabola exactly.
    EXPECT_NEAR(shape.offsets()(1, k - 1), 4 * f * (1 - f), 1e-15) << k;
  }
  // Between the knots, linear; at both ends, 0.
  EXPECT_NEAR(shape.offset_at(0.0, 2)[1], 0.0, 1e-15);
  EXPECT_NEAR(shape.offset_at(1.0, 2)[1], 0.0, 1e-15);
  EXPECT_NEAR(shape.offset_at(1.5, 2)[1], 0.0, 1e-15);                     // clamped
  const double mid = (shape.offsets()(1, 2) + shape.offsets()(1, 3)) / 2;  // between 3/8, 4/8
  EXPECT_NEAR(shape.offset_at(3.5 / K, 2)[1], mid, 1e-15);
  EXPECT_NEAR(shape.offset_at(0.5 / K, 2)[1], shape.offsets()(1, 0) / 2, 1e-15);
}

TEST(EdgeShape, KnotsBetweenSamplesInterpolateAndTraversalsAreAveraged) {
  // 3 samples of one joint: 0, 1, 0 (a peak in the middle). Knot k/8 sits at sample 2k/8:
  // between the samples, linear: the held targets at f are 1 - |2f - 1|, and the straight line
  // between the ends is 0.
  const double peak[] = {0.0, 1.0, 0.0};
  EdgeShape shape;
  shape.add_traversal(peak, 3, 1);
  for (int k = 1; k < K; ++k) {
    const double f = static_cast<double>(k) / K;
    EXPECT_NEAR(shape.offsets()(0, k - 1), 1 - std::abs(2 * f - 1), 1e-15) << k;
  }
  // A second traversal from 2 to 4 in a straight line (no bend) halves the mean bend.
  const double straight[] = {2.0, 3.0, 4.0};
  shape.add_traversal(straight, 3, 1);
  EXPECT_EQ(shape.count(), 2);
  EXPECT_NEAR(shape.offsets()(0, K / 2 - 1), 0.5, 1e-15);
  // Fewer than two samples carry no shape; another joint count is an error.
  shape.add_traversal(straight, 1, 1);
  EXPECT_EQ(shape.count(), 2);
  const double two_samples_of_three_joints[6] = {};
  EXPECT_THROW(shape.add_traversal(two_samples_of_three_joints, 2, 3), std::invalid_argument);
}

TEST(EdgeShape, AnEmptyShapeIsNoOffsetAndSetChecksWhatAFileGives) {
  const EdgeShape none;
  EXPECT_EQ(none.offset_at(0.5, 3), Eigen::VectorXd::Zero(3));
  EdgeShape s;
  EXPECT_THROW(s.set(Eigen::MatrixXd::Zero(2, K), 1), std::invalid_argument);
  EXPECT_THROW(s.set(Eigen::MatrixXd::Zero(2, K - 1), 0), std::invalid_argument);
  s.set(Eigen::MatrixXd::Constant(2, K - 1, 0.25), 4);
  EXPECT_EQ(s.count(), 4);
  EXPECT_DOUBLE_EQ(s.offset_at(0.5, 2)[0], 0.25);
}

}  // namespace
}  // namespace sg
