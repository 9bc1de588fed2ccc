#include "keyframes/angle_units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "keyframes/io/number_text.h"

namespace sg {
namespace {

TEST(AngleUnits, RoundNumbersOfDegreesStayRound) {
  for (double degrees : {0.0, 1.0, -1.0, 0.1, 12.5, 30.0, 45.0, -90.0, 130.0, 179.999, -180.0}) {
    const double radians = degrees_to_radians(degrees);
    EXPECT_EQ(degrees_for_file(radians), degrees) << degrees;
  }
}

TEST(AngleUnits, FileDegreesReadBackExactlyWhenPossibleAndAreStable) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  int exact = 0;
  constexpr int kSamples = 20000;
  for (int i = 0; i < kSamples; ++i) {
    const double radians = angle(rng);
    const double degrees = degrees_for_file(radians);
    const double back = degrees_to_radians(degrees);
    if (back == radians) ++exact;
    // Never more than one unit in the last place off.
    EXPECT_LE(std::fabs(back - radians),
              std::nextafter(std::fabs(radians), INFINITY) - std::fabs(radians));
    // What was read back is written the same way again.
    ASSERT_EQ(degrees_for_file(back), degrees) << "radians " << shortest_text(radians);
  }
  // Most radian values have an exact degree preimage (about 91% for doubles in this range).
  EXPECT_GT(exact, kSamples * 8 / 10);
}

TEST(AngleUnits, PlainConversions) {
  EXPECT_DOUBLE_EQ(degrees_to_radians(180), std::numbers::pi);
  EXPECT_DOUBLE_EQ(radians_to_degrees(std::numbers::pi / 2), 90);
}

TEST(NumberText, ShortestAndRounded) {
  EXPECT_EQ(shortest_text(0.1), "0.1");
  EXPECT_EQ(shortest_text(-45.0), "-45");
  EXPECT_EQ(shortest_text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortest_text(std::nan("")), "nan");
  EXPECT_EQ(shortest_text(-INFINITY), "-inf");
  EXPECT_EQ(rounded_text(-129.99999999999997, 4), "-130");
  EXPECT_EQ(rounded_text(12.5, 4), "12.5");
  EXPECT_EQ(rounded_text(-0.00001, 4), "0");
  EXPECT_EQ(rounded_text(3.14159265, 2), "3.14");
}

}  // namespace
}  // namespace sg
