// q(t) as CSV: the values written at known times, and tables read back as few linear keys
// within the tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fixtures.h"
#include "keyframes/io/comma_fields.h"
#include "keyframes/motion_csv.h"
#include "keyframes/motion_validate.h"
#include "keyframes/pose_decimation.h"

namespace sg {
namespace {

using test::robot_joints;

std::vector<std::string_view> row_fields(const std::string& text, std::size_t row) {
  return comma_fields(non_blank_lines(text).at(row + 1).text);
}

std::size_t row_count(const std::string& text) {
  return non_blank_lines(text).size() - 1;
}

ImportedMotion read_csv(const std::string& text, double tolerance_deg = 0.5) {
  return parse_motion_csv(text, "test.csv", robot_joints(), "table", tolerance_deg);
}

TEST(MotionCsv, RowsAreDegreesAtTheRateFromZeroToTheEnd) {
  const Motion m = test::three_key_motion();  // keys at 0, 0.5 (20 deg) and 1.25 s (-10 deg)
  const std::string text = motion_csv_text(m, 10);
  EXPECT_EQ(text.rfind("time_s,l_hip_yaw,l_hip_roll,l_hip_pitch,l_knee_pitch,", 0), 0u);
  EXPECT_EQ(row_count(text), 14u);  // 0, 0.1, ..., 1.2 and 1.25
  EXPECT_EQ(row_fields(text, 5)[0], "0.5");
  EXPECT_EQ(row_fields(text, 5)[1], "20");
  EXPECT_EQ(row_fields(text, 5)[4], "20");
  EXPECT_EQ(row_fields(text, 13)[0], "1.25");
  EXPECT_EQ(row_fields(text, 13)[1], "-10");
  // Along the linear segment from 20 degrees at 0.5 s to -10 degrees at 1.25 s.
  const std::string at_0_9 = std::string(row_fields(text, 9)[1]);
  EXPECT_NEAR(std::stod(at_0_9), 20 - 30 * (0.4 / 0.75), 1e-9);
}

TEST(MotionCsv, ALoopGivesOnePeriodEndingOnItsFirstPose) {
  Motion m = test::three_key_motion();
  m.loop = true;
  m.period = 2;
  const std::string text = motion_csv_text(m, 100);
  EXPECT_EQ(row_count(text), 201u);
  const auto first = row_fields(text, 0), last = row_fields(text, 200);
  EXPECT_EQ(last[0], "2");
  EXPECT_TRUE(std::equal(first.begin() + 1, first.end(), last.begin() + 1));
}

TEST(MotionCsv, ABadRateIsRefused) {
  EXPECT_THROW(motion_csv_text(test::three_key_motion(), 0), std::invalid_argument);
  EXPECT_THROW(motion_csv_text(test::three_key_motion(), NAN), std::invalid_argument);
  EXPECT_THROW(motion_csv_text(test::three_key_motion(), 1e12), std::invalid_argument);
}

TEST(MotionCsv, DecimationKeepsEverySampleWithinTheTolerance) {
  const Motion m = test::three_key_motion();
  const std::string text = motion_csv_text(m, 100);
  const ImportedMotion in = read_csv(text, 0.5);
  EXPECT_EQ(in.samples, 126u);
  EXPECT_LT(in.motion.keys.size(), 20u);
  EXPECT_GT(in.motion.keys.size(), 3u);
  EXPECT_LE(in.max_error_deg, 0.5);
  EXPECT_GT(in.max_error_deg, 0.0);
  EXPECT_TRUE(validate_motion(in.motion, robot_joints()).empty());
  for (int k = 0; k <= 125; ++k) {
    const double t = k / 100.0;
    const double off = (in.motion.sample(t) - m.sample(t)).cwiseAbs().maxCoeff();
    EXPECT_LE(radians_to_degrees(off), 0.5 + 1e-9) << "t = " << t;
  }
}

TEST(MotionCsv, SamplesOnAStraightLineAreRemoved) {
  Motion m = test::three_key_motion();
  for (Key& key : m.keys) key.interp = Interpolation::Linear;
  const ImportedMotion in = read_csv(motion_csv_text(m, 100), 1e-9);
  ASSERT_EQ(in.motion.keys.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(in.motion.keys[k].time, m.keys[k].time);
    EXPECT_EQ(in.motion.keys[k].angles, m.keys[k].angles);
  }
  EXPECT_LE(in.max_error_deg, 1e-9);
}

TEST(MotionCsv, ColumnsMayBeASubsetInAnyOrder) {
  const ImportedMotion in = read_csv(
      "time,r_knee_pitch, l_knee_pitch\n"
      "0.5, 10, 20\n"
      "1.5, 30, 40\r\n");
  ASSERT_EQ(in.motion.keys.size(), 2u);
  EXPECT_EQ(in.motion.keys[0].time, 0.5);
  EXPECT_EQ(in.motion.keys[1].angles[9], test::deg(30));
  EXPECT_EQ(in.motion.keys[1].angles[3], test::deg(40));
  EXPECT_EQ(in.unkeyed_joints.size(), 20u);
  EXPECT_TRUE(in.motion.keys[0].is_full());
  EXPECT_FALSE(in.motion.keys[1].is_full());
  EXPECT_TRUE(validate_motion(in.motion, robot_joints()).empty());
}

TEST(MotionCsv, EveryBadLineIsNamed) {
  const std::string header = "time_s,l_knee_pitch\n";
  const std::vector<test::BadInputCase> cases = {
      {"", 0, "the file is empty"},
      {"t,l_knee_pitch\n", 1, "the first column is \"t\"; expected \"time_s\""},
      {"time_s\n0\n", 1, "names no joints"},
      {"time_s,l_kne_pitch\n", 1, "unknown joint \"l_kne_pitch\" (did you mean \"l_knee_pitch\"?)"},
      {"time_s,l_knee_pitch,l_knee_pitch\n", 1, "listed twice"},
      {header, 1, "no rows after the header"},
      {header + "0,1,2\n", 2, "the row has 3 fields; expected 2"},
      {header + "zero,1\n", 2, "time \"zero\" is not a finite number"},
      {header + "-1,1\n", 2, "time -1 s is negative"},
      {header + "1,1\n1,2\n", 3, "time 1 s is not after the previous row's 1 s"},
      {header + "0,nan\n", 2, "\"l_knee_pitch\": \"nan\" is not a finite number of degrees"},
      {header + "0,1\n1,140\n", 3, "\"l_knee_pitch\" is 140 deg, outside its limits [0, 130] deg"},
  };
  test::expect_each_refused(cases, "test.csv", [](const std::string& text) { read_csv(text); });
}

TEST(PoseDecimation, AStraightLineKeepsItsEnds) {
  const std::vector<double> times = {0, 1, 2, 3, 4};
  const std::vector<std::vector<double>> rows = {{0, 4}, {1, 3}, {2, 2}, {3, 1}, {4, 0}};
  const Decimation d = decimate_samples(times, rows, 0);
  EXPECT_EQ(d.kept, (std::vector<std::size_t>{0, 4}));
  EXPECT_EQ(d.max_error, 0.0);
}

TEST(PoseDecimation, TheWorstValueOfAPoseDecidesAndTheToleranceIsKept) {
  const std::vector<double> times = {0, 1, 2, 3, 4};
  // The second value has a corner at t = 2 (off the end-to-end line by 2), the first a bump
  // of 0.3 at t = 1 off the line of the kept samples.
  const std::vector<std::vector<double>> rows = {{0, 0}, {0.3, 1}, {0, 2}, {0, 1}, {0, 0}};
  const Decimation loose = decimate_samples(times, rows, 0.5);
  EXPECT_EQ(loose.kept, (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_DOUBLE_EQ(loose.max_error, 0.3);
  const Decimation tight = decimate_samples(times, rows, 0.1);
  EXPECT_EQ(tight.kept, (std::vector<std::size_t>{0, 1, 2, 4}));
  EXPECT_EQ(decimate_samples({7}, {{1}}, 0.5).kept, (std::vector<std::size_t>{0}));
}

}  // namespace
}  // namespace sg
