// The reflex baseline (core/experiment/torso_reflex_source.h) on hand-made IMU readings and on a
// tilted robot: the commands' sign and size are the gains', the slow mean forgets a steady
// pitch, zero gains are open-loop to the bit, and what it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/experiment/open_loop_run.h"
#include "core/experiment/torso_reflex_source.h"
#include "robot_fixture.h"

namespace sg {
namespace {

constexpr double kDt = 0.001;

TorsoReflexSource source_with(ReflexGains g) {
  return TorsoReflexSource(test::crawl_motion(), test::humanoid(), kDt, g);
}

TEST(TorsoReflex, TheRollCommandOpposesTheTiltByTheGains) {
  ReflexGains g;
  g.roll_kp = 0.5;
  TorsoReflexSource s = source_with(g);
  s.reset(0.0, 0.3);
  // A steady 0.1 rad roll (no rate after the first step): -0.5 * 0.1 on the roll joints.
  s.commands(0.1, 0.3);
  const auto c = s.commands(0.1, 0.3);
  EXPECT_DOUBLE_EQ(c.roll, -0.05);
  EXPECT_DOUBLE_EQ(c.pitch, 0.0);
  // With damping: 1 mrad in one 1 ms step is 1 rad/s, -(0.5 * 0.001 + 0.01 * 1).
  g.roll_kd = 0.01;
  TorsoReflexSource d = source_with(g);
  d.reset(0.0, 0.3);
  EXPECT_DOUBLE_EQ(d.commands(0.001, 0.3).roll, -0.0105);
  // The other way, the other sign.
  d.reset(0.0, 0.3);
  EXPECT_DOUBLE_EQ(d.commands(-0.001, 0.3).roll, 0.0105);
}

TEST(TorsoReflex, ThePitchErrorIsFromTheSlowMeanWhichForgetsASteadyPitch) {
  ReflexGains g;
  g.pitch_kp = 2.0;
  g.pitch_time_constant = 2.0;
  TorsoReflexSource s = source_with(g);
  s.reset(0.0, 0.3);
  // 0.05 rad above the mean the run started from: -2 * 0.05.
  EXPECT_NEAR(s.commands(0.0, 0.35).pitch, -0.1, 1e-12);
  // Held there for 10 s, five time constants: the error is down to 0.05 e^-5.
  TorsoReflexSource::Commands c;
  for (int i = 0; i < 10000; ++i) c = s.commands(0.0, 0.35);
  EXPECT_NEAR(c.pitch, -2.0 * 0.05 * std::exp(-5.0), 2e-5);
  EXPECT_DOUBLE_EQ(c.roll, 0.0);
}

// The crawl's first posture with its torso rolled by `roll` beyond the motion's start.
Eigen::Vector3d tilted_start(double roll) {
  Eigen::Vector3d rpy = start_rpy(test::crawl_motion());
  rpy[0] += roll;
  return rpy;
}

TEST(TorsoReflex, ATiltedTorsoMovesTheRollAndPitchJointsAsTheGainsSay) {
  const RobotModel& robot = test::humanoid();
  const Motion& motion = test::crawl_motion();
  Simulation sim(robot, Condition{}, SimConfig{}, start_posture(motion), tilted_start(0.5));
  ASSERT_GT(std::abs(sim.torso_roll()), 0.1);  // the IMU sees the tilt
  ReflexGains g;
  g.roll_kp = 0.5;
  g.pitch_kp = 1.5;
  TorsoReflexSource s(motion, robot, sim.config().dt, g);
  // The run starts from the readings now, the pitch 0.1 rad above its slow mean.
  s.reset(sim.torso_roll(), sim.torso_elevation() - 0.1);
  const Eigen::VectorXd q = s.targets(sim, 0);
  const Eigen::VectorXd open = motion.sample(0.0);
  const double roll = -0.5 * sim.torso_roll(), pitch = -1.5 * 0.1;
  EXPECT_NEAR(s.roll_command(), roll, 1e-12);
  EXPECT_NEAR(s.pitch_command(), pitch, 1e-12);
  for (const char* j : {"l_hip_roll", "r_hip_roll", "l_shoulder_roll", "r_shoulder_roll"})
    EXPECT_NEAR(q[robot.joint_index(j)] - open[robot.joint_index(j)], roll, 1e-12) << j;
  for (const char* j : {"l_hip_pitch", "r_hip_pitch", "l_shoulder_pitch", "r_shoulder_pitch"})
    EXPECT_NEAR(q[robot.joint_index(j)] - open[robot.joint_index(j)], pitch, 1e-12) << j;
  for (const char* j : {"l_knee_pitch", "r_knee_pitch"})
    EXPECT_NEAR(q[robot.joint_index(j)] - open[robot.joint_index(j)], -pitch, 1e-12) << j;
  // Every other joint is the key-frames'.
  for (const char* j : {"neck_yaw", "waist_yaw", "l_elbow_pitch", "r_ankle_pitch", "l_hip_yaw"})
    EXPECT_EQ(q[robot.joint_index(j)], open[robot.joint_index(j)]) << j;
}

RunOptions short_run() {
  RunOptions o;
  o.duration = 3;
  return o;
}

TEST(TorsoReflex, WithZeroGainsItIsOpenLoopBitForBit) {
  const RunResult open =
      run_open_loop(test::humanoid(), test::crawl_motion(), Condition{}, SimConfig{}, short_run());
  RunOptions o = short_run();
  o.reflex = ReflexGains{};
  const RunResult zero =
      run_open_loop(test::humanoid(), test::crawl_motion(), Condition{}, SimConfig{}, o);
  ASSERT_TRUE(open.ok && zero.ok);
  EXPECT_EQ(zero.mode, "reflex");
  EXPECT_EQ(open.mode, "open-loop");
  EXPECT_EQ(zero.com_end, open.com_end);
  EXPECT_EQ(zero.final_posture, open.final_posture);
  EXPECT_EQ(zero.roll_variance_rad2, open.roll_variance_rad2);
  // And a gain changes the run (the reflex is in the loop).
  o.reflex->roll_kp = 1.0;
  const RunResult with =
      run_open_loop(test::humanoid(), test::crawl_motion(), Condition{}, SimConfig{}, o);
  ASSERT_TRUE(with.ok) << with.error;
  EXPECT_NE(with.com_end, open.com_end);
}

TEST(TorsoReflex, RefusesServoNoiseAndBadGains) {
  RunOptions o = short_run();
  o.reflex = ReflexGains{};
  EXPECT_THROW(run_open_loop(test::humanoid(), test::crawl_motion(),
                             Condition::parse("rough,noise"), SimConfig{}, o),
               std::invalid_argument);
  ReflexGains bad;
  bad.roll_kp = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(source_with(bad), std::invalid_argument);
  ReflexGains slow;
  slow.pitch_time_constant = 0;
  EXPECT_THROW(source_with(slow), std::invalid_argument);
}

}  // namespace
}  // namespace sg
