// The dwell-time histogram of an edge and its mode.
#include <gtest/gtest.h>

#include "core/graph/dwell_histogram.h"

namespace sg {
namespace {

TEST(DwellHistogram, BinsWholeSamplesWhateverTheRounding) {
  DwellHistogram h(0.002);
  h.record(0.002);          // bin 1
  h.record(0.002 + 0.002);  // bin 2
  h.record(0.0040000001);   // bin 2
  h.record(0.006 - 1e-12);  // bin 3
  const std::map<std::int64_t, std::int64_t> expected{{1, 1}, {2, 2}, {3, 1}};
  EXPECT_EQ(h.bins(), expected);
  EXPECT_EQ(h.total(), 4);
  EXPECT_EQ(h.mode_bin(), 2);
  EXPECT_DOUBLE_EQ(h.mode(), 0.004);
}

TEST(DwellHistogram, ModeTieGoesToTheShorterDwell) {
  DwellHistogram h(0.01);
  h.add(3, 2);
  h.add(1, 2);
  h.add(7, 1);
  EXPECT_EQ(h.mode_bin(), 1);
  EXPECT_DOUBLE_EQ(h.mode(), 0.01);
}

TEST(DwellHistogram, RejectsWhatCannotBeADwell) {
  DwellHistogram h(0.01);
  EXPECT_THROW(h.mode(), std::logic_error);
  EXPECT_THROW(h.add(-1, 1), std::invalid_argument);
  EXPECT_THROW(h.add(1, 0), std::invalid_argument);
  EXPECT_THROW(DwellHistogram(0.0), std::invalid_argument);
  h.record(-0.5);  // a clock that stepped back: clamped to zero
  EXPECT_EQ(h.bins().at(0), 1);
}

}  // namespace
}  // namespace sg
