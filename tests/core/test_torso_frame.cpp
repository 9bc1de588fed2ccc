// The torso measures in the torso frame (core/sim/torso_frame.h): the built-in robot's root
// frame unchanged, and a robot whose root frame is turned (as the Poppy Humanoid's pelvis:
// x to its left, front at -y) measured as it lies, not as its root frame's axes point.
#include <gtest/gtest.h>

#include <cmath>

#include "core/experiment/run_meter.h"
#include "core/robot/kinematics.h"
#include "core/robot/robot_loader.h"
#include "core/sim/simulation.h"
#include "core/sim/torso_frame.h"

namespace sg {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d frame_at(double roll_deg, double pitch_deg, double yaw_deg) {
  return torso_frame_from_start(
      rotation_from_rpy(roll_deg * kDeg, pitch_deg * kDeg, yaw_deg * kDeg));
}

TEST(TorsoFrame, IsTheRootFrameWhenItsYAxisLiesAcrossTheCrawl) {
  // Standing, kneeling (the built-in crawl's 71 deg), prone, supine, a little rolled or turned.
  for (const Eigen::Vector3d& rpy :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 71.103, 0), Eigen::Vector3d(0, 90, 0),
        Eigen::Vector3d(0, -90, 0), Eigen::Vector3d(28.6, 71, 0), Eigen::Vector3d(0, 80, 30)})
    EXPECT_EQ(frame_at(rpy.x(), rpy.y(), rpy.z()), Eigen::Matrix3d::Identity()) << rpy.transpose();
}

TEST(TorsoFrame, APoppyLikeRootFrameIsTurnedAQuarterAboutItsZ) {
  // poppy_crawl.json starts the pelvis at roll 90, yaw 90: its x axis lies along the world's
  // +y (the robot's left), its y axis points up, its z axis forward.
  Eigen::Matrix3d expected;
  expected.col(0) = -Eigen::Vector3d::UnitY();  // the front: the pelvis's -y
  expected.col(1) = Eigen::Vector3d::UnitX();   // the left
  expected.col(2) = Eigen::Vector3d::UnitZ();   // the head
  EXPECT_EQ(frame_at(90, 0, 90), expected);
}

TEST(TorsoFrame, IsAlwaysAnAxisRotationWhoseLeftLiesNearestTheWorldsLeft) {
  for (int r = -180; r < 180; r += 30)
    for (int p = -90; p <= 90; p += 30)
      for (int y = -180; y < 180; y += 30) {
        const Eigen::Matrix3d start = rotation_from_rpy(r * kDeg, p * kDeg, y * kDeg);
        const Eigen::Matrix3d a = torso_frame_from_start(start);
        EXPECT_NEAR(a.determinant(), 1.0, 1e-12);
        EXPECT_EQ(a.cwiseAbs().sum(), 3.0);  // one +-1 per column
        // No other root axis lies nearer the world's +y at the start.
        const double left_y = (start * a.col(1)).y();
        EXPECT_GE(left_y + 1e-12, start.row(1).cwiseAbs().maxCoeff()) << r << " " << p << " " << y;
      }
}

// A 1 kg slab of 20 x 4 x 30 cm whose root frame is REP 103 turned a quarter about z, as
// Poppy's pelvis: x across (the left), y through its thin side (front at -y), z along it
// (the head). A hinge to a 1 g marker: the loader needs an actuated joint.
const RobotModel& turned_slab() {
  static const RobotModel robot = parse_robot_urdf(R"(<?xml version="1.0"?>
<robot name="slab">
  <link name="slab">
    <inertial><mass value="1.0"/>
      <inertia ixx="0.0076" iyy="0.0108" izz="0.0035" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.04 0.3"/></geometry></collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="slab"/><child link="tip"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="tip">
    <inertial><mass value="0.001"/>
      <inertia ixx="1e-7" iyy="1e-7" izz="1e-7" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>
)",
                                                   "slab.urdf");
  return robot;
}

Simulation slab_at(double roll_deg, double pitch_deg, double yaw_deg) {
  return Simulation(turned_slab(), Condition{}, SimConfig{}, Eigen::VectorXd::Zero(1),
                    Eigen::Vector3d(roll_deg, pitch_deg, yaw_deg) * kDeg);
}

TEST(TorsoFrame, ATurnedRootLyingAsItStartedReadsLevelProneAndNotFallen) {
  Simulation sim = slab_at(90, 0, 90);  // lying prone on its front, head along +x
  RunResult result;
  RunMeter meter(1, sim.config().dt, result, false);
  meter.begin(sim);
  for (long k = 1; k <= 1000; ++k) {
    sim.step();
    meter.after_step(sim, k);
  }
  meter.finish(sim);
  // Read as a root frame it would be rolled 90 degrees: its y axis points up.
  ASSERT_GT(sim.link_poses()[0].linear()(2, 1), 0.99);
  EXPECT_NEAR(sim.torso_roll(), 0.0, 0.5 * kDeg);
  EXPECT_NEAR(sim.torso_elevation(), 0.0, 0.5 * kDeg);
  EXPECT_NEAR(sim.torso_front_z(), -1.0, 1e-3);  // prone, not on its back
  EXPECT_NEAR(sim.torso_heading(), 0.0, 0.5 * kDeg);
  EXPECT_LT(result.fall_time_s, 0.0);
  EXPECT_LT(result.roll_variance_rad2, 1e-6);
}

TEST(TorsoFrame, ATurnedRootsRollPitchAndHeadingAreItsBodysAxes) {
  // Tipped 0.3 rad towards its right (the left axis down), as placed.
  EXPECT_NEAR(slab_at(90, 0.3 / kDeg, 90).torso_roll(), -0.3, 1e-9);
  // Its head 0.3 rad below the horizontal: a turn about its left (x) axis.
  EXPECT_NEAR(slab_at(90 + 0.3 / kDeg, 0, 90).torso_elevation(), -0.3, 1e-9);
  // Facing 30 degrees to the left of +x: the frame is still the one of the straight start.
  const Simulation turned = slab_at(90, 0, 120);
  EXPECT_NEAR(turned.torso_heading(), 30 * kDeg, 1e-9);
  EXPECT_NEAR(turned.torso_roll(), 0.0, 1e-9);
  EXPECT_EQ(turned.torso_frame(), slab_at(90, 0, 90).torso_frame());
}

}  // namespace
}  // namespace sg
