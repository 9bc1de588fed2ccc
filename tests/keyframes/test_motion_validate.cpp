#include "keyframes/motion_validate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"

namespace sg {
namespace {

using test::deg;

// The single problem validate_motion reports, or a failure if there is not exactly one.
std::string only_problem(const Motion& motion) {
  const std::vector<std::string> problems = validate_motion(motion, test::robot_joints());
  EXPECT_EQ(problems.size(), 1u) << ::testing::PrintToString(problems);
  return problems.empty() ? "" : problems.front();
}

TEST(ValidateMotion, AcceptsAValidMotion) {
  Motion motion = test::three_key_motion();
  EXPECT_TRUE(validate_motion(motion, test::robot_joints()).empty());
  motion.loop = true;
  motion.period = 1.5;
  EXPECT_TRUE(validate_motion(motion, test::robot_joints()).empty());
}

TEST(ValidateMotion, RejectsNonFiniteNumbersEverywhere) {
  Motion motion = test::three_key_motion();
  motion.keys[1].angles[4] = std::nan("");
  EXPECT_EQ(only_problem(motion), "key 1: angle of \"l_ankle_pitch\" is not a finite number");
  motion = test::three_key_motion();
  motion.keys[2].time = INFINITY;
  EXPECT_EQ(only_problem(motion), "key 2: time is not a finite number");
  motion = test::three_key_motion();
  motion.loop = true;
  motion.period = NAN;
  EXPECT_EQ(only_problem(motion), "loop period is not a finite number");
  motion = test::three_key_motion();
  motion.start.pitch = -INFINITY;
  EXPECT_EQ(only_problem(motion), "start orientation is not finite");
}

TEST(ValidateMotion, RejectsBadTiming) {
  Motion motion = test::three_key_motion();
  motion.keys[0].time = -0.5;
  EXPECT_EQ(only_problem(motion), "key 0: time -0.5 s is negative");
  motion = test::three_key_motion();
  motion.keys[2].time = 0.5;
  EXPECT_EQ(only_problem(motion), "key 2: time 0.5 s is not after the previous key's time 0.5 s");
  motion = test::three_key_motion();
  motion.loop = true;
  motion.period = 1.25;
  EXPECT_EQ(only_problem(motion),
            "loop period 1.25 s must be greater than the last key's time 1.25 s");
  motion.period = 0;
  EXPECT_EQ(only_problem(motion), "loop period must be positive, is 0 s");
  motion.loop = false;
  motion.period = 3;
  EXPECT_EQ(only_problem(motion), "period is 3 s but the motion does not loop (it must be 0)");
}

TEST(ValidateMotion, RejectsAnglesOutsideLimits) {
  Motion motion = test::three_key_motion();
  motion.keys[1].angles[3] = deg(170);
  EXPECT_EQ(only_problem(motion),
            "key 1: \"l_knee_pitch\" is 170 deg, outside its limits [0, 130] deg");
}

TEST(ValidateMotion, RejectsStructuralProblems) {
  Motion motion = test::three_key_motion();
  motion.keys.clear();
  EXPECT_EQ(only_problem(motion), "the motion has no keys");
  motion = test::three_key_motion();
  motion.name.clear();
  EXPECT_EQ(only_problem(motion), "the motion has no name");
  motion = test::three_key_motion();
  motion.keys[0].angles.pop_back();
  EXPECT_EQ(only_problem(motion), "key 0: has 21 angles for 22 joints");
  motion = test::three_key_motion();
  motion.keys[1].interp = static_cast<Interpolation>(7);
  EXPECT_EQ(only_problem(motion), "key 1: invalid interpolation kind 7");
}

TEST(ValidateMotion, JointsMustBeTheRobots) {
  Motion motion = test::three_key_motion();
  motion.joints[3] = "l_knee_pich";
  const std::vector<std::string> problems = validate_motion(motion, test::robot_joints());
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "unknown joint \"l_knee_pich\" (did you mean \"l_knee_pitch\"?)");
  EXPECT_EQ(problems[1], "robot joint \"l_knee_pitch\" is missing from the motion");
  motion = test::three_key_motion();
  motion.joints[21] = "waist_yaw";
  const std::vector<std::string> twice = validate_motion(motion, test::robot_joints());
  ASSERT_EQ(twice.size(), 2u);
  EXPECT_EQ(twice[0], "joint \"waist_yaw\" is listed more than once");
  EXPECT_EQ(twice[1], "robot joint \"neck_yaw\" is missing from the motion");
}

TEST(ValidateMotion, ReportsEveryProblem) {
  Motion motion = test::three_key_motion();
  motion.keys[0].angles[0] = deg(90);
  motion.keys[2].angles[1] = deg(-90);
  motion.keys[2].time = 0.25;
  EXPECT_EQ(validate_motion(motion, test::robot_joints()).size(), 3u);
}

TEST(AngleLimitProblem, WordingAndInclusiveLimits) {
  const JointLimit knee{"l_knee_pitch", deg(0), deg(130)};
  EXPECT_EQ(angle_limit_problem(knee, deg(130)), std::nullopt);
  EXPECT_EQ(angle_limit_problem(knee, 0.0), std::nullopt);
  EXPECT_EQ(angle_limit_problem(knee, deg(-5)),
            "\"l_knee_pitch\" is -5 deg, outside its limits [0, 130] deg");
  EXPECT_EQ(angle_limit_problem(knee, deg(131), 131.000001),
            "\"l_knee_pitch\" is 131.000001 deg, outside its limits [0, 130] deg");
  EXPECT_EQ(find_joint(test::robot_joints(), "neck_yaw")->name, "neck_yaw");
  EXPECT_EQ(find_joint(test::robot_joints(), "tail"), nullptr);
}

}  // namespace
}  // namespace sg
