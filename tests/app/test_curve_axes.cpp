// The curve editor's axes: pixels to (time, degrees) and back, and the angle range it shows.
#include "app/gui/curve_axes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "app/gui/editor.h"
#include "keyframes/angle_units.h"
#include "tests/core/robot_fixture.h"

namespace sg {
namespace {

TEST(CurveAxes, MapsTimeAcrossAndAnglesUpAndBack) {
  const CurveAxes axes{100, 500, 20, 220, 2.0, 90, -90};
  EXPECT_FLOAT_EQ(axes.x(0), 100);
  EXPECT_FLOAT_EQ(axes.x(1.0), 300);
  EXPECT_FLOAT_EQ(axes.y(90), 20);    // the highest angle at the top
  EXPECT_FLOAT_EQ(axes.y(-90), 220);  // the lowest at the bottom
  EXPECT_FLOAT_EQ(axes.y(0), 120);
  EXPECT_NEAR(axes.t(axes.x(1.37)), 1.37, 1e-6);
  EXPECT_NEAR(axes.degrees(axes.y(-33.3)), -33.3, 1e-4);
}

TEST(CurveAxes, TheRangeHoldsTheLimitsAndTheCurveWithAMargin) {
  const auto limits = test::humanoid().joint_limits();
  const Motion crawl = test::crawl_motion();
  const int knee = crawl.joint_index("l_knee_pitch");
  ASSERT_GE(knee, 0);
  const auto j = static_cast<std::size_t>(knee);
  const auto [low, high] = curve_value_range(crawl, limits, {j});
  const double lower = radians_to_degrees(limits[j].lower),
               upper = radians_to_degrees(limits[j].upper);
  const double margin = 0.05 * (upper - lower);
  EXPECT_NEAR(low, lower - margin, 1e-9);  // the crawl's knee stays within its limits
  EXPECT_NEAR(high, upper + margin, 1e-9);
  // Without limits, the curve's own range; a constant joint gets +-10 degrees.
  Motion flat = crawl;
  for (Key& key : flat.keys) key.angles[j] = degrees_to_radians(12);
  const auto [flat_low, flat_high] = curve_value_range(flat, {}, {j});
  EXPECT_NEAR(flat_low, 2, 1e-9);
  EXPECT_NEAR(flat_high, 22, 1e-9);
}

}  // namespace
}  // namespace sg
