// Webots .motion files: reading poses into keys, and writing a motion so that Webots' linear
// playback (which is what a motion of linear keys with "*" as unset joints plays) gives q(t).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "fixtures.h"
#include "keyframes/io/comma_fields.h"
#include "keyframes/motion_validate.h"
#include "keyframes/webots_motion.h"

namespace sg {
namespace {

using test::deg;
using test::robot_joints;

Motion read_webots(const std::string& text,
                   const std::vector<JointLimit>& joints = robot_joints()) {
  return parse_webots_motion(text, "test.motion", joints, "test").motion;
}

// The largest |q(t) - played(t)| over joints, on a 1 ms grid from 0 to the motion's duration.
double max_deviation(const Motion& motion, const Motion& played) {
  double worst = 0;
  const long long end = std::llround(motion.duration() * 1000);
  for (long long ms = 0; ms <= end; ++ms) {
    const double t = static_cast<double>(ms) / 1000.0;
    worst = std::max(worst, (motion.sample(t) - played.sample(t)).cwiseAbs().maxCoeff());
  }
  return worst;
}

std::vector<std::string_view> pose_fields(const std::string& text, std::size_t pose) {
  const std::vector<TextLine> lines = non_blank_lines(text);
  return comma_fields(lines.at(pose + 1).text);
}

Motion linear_motion() {
  Motion m = test::three_key_motion();
  for (Key& key : m.keys) key.interp = Interpolation::Linear;
  return m;
}

TEST(WebotsMotion, PosesBecomeLinearKeysAndStarsUnsetJoints) {
  const ImportedMotion in = parse_webots_motion(
      "#WEBOTS_MOTION,V1.0,l_knee_pitch,r_knee_pitch\n"
      "00:00:000,Pose1,0.5,*\n"
      "\n"
      "00:01:250,Pose2,1.0,0.25\r\n"
      "01:02:003,Pose3,*,0.75\n",
      "test.motion", robot_joints(), "walk");
  const Motion& m = in.motion;
  EXPECT_EQ(m.name, "walk");
  EXPECT_FALSE(m.loop);
  ASSERT_EQ(m.keys.size(), 3u);
  EXPECT_EQ(m.keys[1].time, 1.25);
  EXPECT_EQ(m.keys[2].time, 62.003);
  const int lk = m.joint_index("l_knee_pitch"), rk = m.joint_index("r_knee_pitch");
  for (const Key& key : m.keys) EXPECT_EQ(key.interp, Interpolation::Linear);
  EXPECT_TRUE(m.keys[0].sets(lk));
  EXPECT_FALSE(m.keys[0].sets(rk));
  EXPECT_EQ(m.keys[1].angles[lk], 1.0);
  EXPECT_EQ(m.keys[1].angles[rk], 0.25);
  EXPECT_FALSE(m.keys[2].sets(lk));
  EXPECT_EQ(m.keys[2].angles[rk], 0.75);
  // The 20 joints the header does not list are set once, in the first key, to 0.
  EXPECT_EQ(in.unkeyed_joints.size(), 20u);
  EXPECT_EQ(m.keys[0].set_count(22), 21u);
  EXPECT_EQ(m.keys[0].angles[m.joint_index("l_hip_yaw")], 0.0);
  EXPECT_TRUE(validate_motion(m, robot_joints()).empty());
}

TEST(WebotsMotion, AnUnkeyedJointGetsZeroClampedIntoItsLimits) {
  const std::vector<JointLimit> joints = {{"a", -1, 1}, {"b", 0.5, 2}, {"c", -2, -0.25}};
  const ImportedMotion in =
      parse_webots_motion("#WEBOTS_MOTION,V1.0,a\n00:00:100,P,0.5\n", "t.motion", joints, "m");
  EXPECT_EQ(in.unkeyed_joints, (std::vector<std::string>{"b", "c"}));
  EXPECT_TRUE(in.motion.keys[0].is_full());
  EXPECT_EQ(in.motion.keys[0].angles, (std::vector<double>{0.5, 0.5, -0.25}));
}

TEST(WebotsMotion, EveryBadLineIsNamed) {
  const std::string header = "#WEBOTS_MOTION,V1.0,l_knee_pitch,r_knee_pitch\n";
  const std::vector<test::BadInputCase> cases = {
      {"", 0, "the file is empty"},
      {"time,a\n", 1, "not a Webots motion"},
      {"#WEBOTS_MOTION,V2.0,l_knee_pitch\n00:00:000,P,0\n", 1, "unsupported Webots motion version"},
      {"#WEBOTS_MOTION,V1.0\n00:00:000,P\n", 1, "names no joints"},
      {"#WEBOTS_MOTION,V1.0,l_knee_pich\n", 1,
       "unknown joint \"l_knee_pich\" (did you mean \"l_knee_pitch\"?)"},
      {"#WEBOTS_MOTION,V1.0,l_knee_pitch,l_knee_pitch\n", 1, "listed twice"},
      {header, 1, "no poses after the header"},
      {header + "00:00:000,P,0\n", 2, "the pose has 3 fields; expected 4"},
      {header + "0:0:0,P,0,0\n", 2, "time \"0:0:0\" is not MM:SS:mmm"},
      {header + "00:60:000,P,0,0\n", 2, "is not MM:SS:mmm"},
      {header + "00:01:000,P,0,0\n\n00:01:000,Q,0,0\n", 4,
       "is not after the previous pose's 00:01:000"},
      {header + "00:00:000,P,zero,0\n", 2, "\"l_knee_pitch\": \"zero\" is not a finite number"},
      {header + "00:00:000,P,0,inf\n", 2, "\"r_knee_pitch\": \"inf\" is not a finite number"},
      {header + "00:00:000,P,3,0\n", 2, "outside its limits [0, 130] deg (3 rad)"},
      {header + "00:00:000,P,*,*\n", 2, "the pose sets no joint"},
  };
  test::expect_each_refused(cases, "test.motion",
                            [](const std::string& text) { read_webots(text); });
}

TEST(WebotsMotion, ALinearMotionComesBackExactlyAtItsKeys) {
  const Motion m = linear_motion();
  const std::string text = webots_motion_text(m);
  EXPECT_EQ(text.rfind("#WEBOTS_MOTION,V1.0,l_hip_yaw,l_hip_roll,", 0), 0u);
  const Motion back = read_webots(text);
  ASSERT_EQ(back.keys.size(), 3u);  // the keys and nothing else
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(back.keys[k].time, m.keys[k].time);
    EXPECT_EQ(back.keys[k].angles, m.keys[k].angles);
    EXPECT_TRUE(back.keys[k].is_full());
  }
  EXPECT_EQ(pose_fields(text, 2)[0], "00:01:250");
  EXPECT_EQ(max_deviation(m, back), 0.0);
}

TEST(WebotsMotion, PartialKeysSurviveAsStars) {
  Motion m = linear_motion();
  m.keys[1].set.assign(22, false);
  m.keys[1].set[3] = true;  // l_knee_pitch only
  normalise_key(m.keys[1]);
  const std::string text = webots_motion_text(m);
  const auto fields = pose_fields(text, 1);
  ASSERT_EQ(fields.size(), 24u);
  EXPECT_EQ(std::count(fields.begin(), fields.end(), "*"), 21);
  EXPECT_NE(fields[2 + 3], "*");
  const Motion back = read_webots(text);
  EXPECT_EQ(back.keys[1].set, m.keys[1].set);
  EXPECT_EQ(back.keys[1].angles, m.keys[1].angles);
  EXPECT_LE(max_deviation(m, back), 1e-15);
}

TEST(WebotsMotion, AStepHoldsItsPoseUntilOneMillisecondBeforeTheNextKey) {
  Motion m = linear_motion();
  m.keys[1].interp = Interpolation::Step;  // 0.5 s to 1.25 s
  const std::string text = webots_motion_text(m);
  const auto hold = pose_fields(text, 2);
  EXPECT_EQ(hold[0], "00:01:249");
  const Motion back = read_webots(text);
  ASSERT_EQ(back.keys.size(), 4u);
  EXPECT_EQ(back.keys[2].angles, m.keys[1].angles);
  // Off only in the last millisecond, where Webots ramps to the next key.
  EXPECT_EQ((m.sample(1.2489) - back.sample(1.2489)).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(max_deviation(m, back), 0.0);  // on the 1 ms grid the ramp is not seen
}

TEST(WebotsMotion, CubicSegmentsAreSampledEvery20Milliseconds) {
  const Motion m = test::three_key_motion();  // cubic from 0 to 0.5 s
  const std::string text = webots_motion_text(m);
  EXPECT_EQ(pose_fields(text, 1)[0], "00:00:020");
  EXPECT_EQ(pose_fields(text, 24)[0], "00:00:480");
  EXPECT_EQ(pose_fields(text, 25)[0], "00:00:500");
  const Motion back = read_webots(text);
  EXPECT_EQ(back.keys.size(), 27u);  // every 20 ms to 500 ms, then the last key
  const double deviation = max_deviation(m, back);
  EXPECT_GT(deviation, 0.0);
  EXPECT_LT(deviation, deg(0.1));  // 20 degrees over 0.5 s, sampled every 20 ms
}

TEST(WebotsMotion, ALoopEndsWithItsFirstPoseAtThePeriod) {
  Motion m = linear_motion();
  m.loop = true;
  m.period = 2;
  const std::string text = webots_motion_text(m);
  const Motion back = read_webots(text);
  ASSERT_EQ(back.keys.size(), 4u);
  EXPECT_EQ(back.keys.back().time, 2.0);
  EXPECT_EQ(back.keys.back().angles, m.keys.front().angles);
  EXPECT_EQ(max_deviation(m, back), 0.0);
}

TEST(WebotsMotion, ALoopWhoseFirstKeyIsLateStartsAtZero) {
  Motion m = linear_motion();
  m.keys[0].time = 0.25;
  m.loop = true;
  m.period = 2;
  const Motion back = read_webots(webots_motion_text(m));
  EXPECT_EQ(back.keys.front().time, 0.0);
  EXPECT_LE(max_deviation(m, back), 1e-15);
}

TEST(WebotsMotion, PosesOnOneMillisecondAreRefused) {
  Motion m = linear_motion();
  m.keys[1].time = 1.2496;  // rounds to 1250 ms, where the last key is
  EXPECT_THROW(webots_motion_text(m), std::invalid_argument);
  m = linear_motion();
  m.keys[1].time = 0.0003;  // on 0 ms, with the first key
  EXPECT_THROW(webots_motion_text(m), std::invalid_argument);
}

// The built-in crawl (cubic, looping) as Webots plays it: the deviation docs/formats.md states.
TEST(WebotsMotion, TheCrawlPlaysBackWithinATenthOfADegree) {
  std::vector<JointLimit> unlimited;
  for (const JointLimit& joint : robot_joints()) {
    unlimited.push_back({joint.name, -INFINITY, INFINITY});
  }
  const Motion crawl = load_motion(SG_SOURCE_DIR "/assets/motions/crawl.json", unlimited);
  const Motion back = read_webots(webots_motion_text(crawl), unlimited);
  const double deviation = max_deviation(crawl, back);
  RecordProperty("max_deviation_deg", std::to_string(radians_to_degrees(deviation)));
  std::printf("crawl as a Webots motion: max deviation %.4f deg, %zu poses\n",
              radians_to_degrees(deviation), back.keys.size());
  EXPECT_LT(deviation, deg(0.1));
}

}  // namespace
}  // namespace sg
