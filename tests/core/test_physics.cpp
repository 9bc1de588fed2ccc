// Physical expectations of the simulation: a kneeling robot stays put and the FSRs carry its
// weight; the conditions change what they should (mass, friction, slope); the servos reach
// their targets; a run that blows up ends with an error.
#include <gtest/gtest.h>

#include <cmath>

#include "core/experiment/kneeling_checks.h"
#include "core/experiment/open_loop_run.h"
#include "core/robot/kinematics.h"
#include "core/sim/simulation.h"
#include "robot_fixture.h"

namespace sg {
namespace {

using test::humanoid;
using test::kneeling_pose;
using test::kneeling_rpy;

namespace limit = kneeling_limit;

Simulation kneeling(const std::string& condition, std::uint64_t seed = 1) {
  SimConfig config;
  config.seed = seed;
  return kneeling_simulation(humanoid(), condition, config);
}

void run_for(Simulation& sim, double seconds) {
  step_for(sim, seconds);
}

// Mean of the FSR forces' sum over a window (single steps jitter with the contact solver).
double mean_fsr_sum(Simulation& sim, double seconds) {
  return step_for(sim, seconds);
}

TEST(Physics, PlacementPutsTheJointsAtTheStartPostureAndClearOfTheGround) {
  Simulation sim = kneeling("flat");
  const Eigen::VectorXd q = kneeling_pose(humanoid());
  EXPECT_LT((sim.true_joint_angles() - q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(sim.contacts().empty());
  // No link starts below the ground.
  for (const Eigen::Isometry3d& p : sim.link_poses()) EXPECT_GT(p.translation().z(), 0.0);
}

// Turning over is measured by where the chest faces: roll is level both prone and supine.
TEST(Physics, TorsoFrontZTellsProneFromSupine) {
  const Eigen::VectorXd q =
      Eigen::VectorXd::Zero(static_cast<Eigen::Index>(humanoid().joints.size()));
  const Simulation prone(humanoid(), Condition{}, SimConfig{}, q, Eigen::Vector3d(0, M_PI / 2, 0));
  const Simulation supine(humanoid(), Condition{}, SimConfig{}, q,
                          Eigen::Vector3d(0, -M_PI / 2, 0));
  const Simulation upright(humanoid(), Condition{}, SimConfig{}, q);
  EXPECT_NEAR(prone.torso_front_z(), -1.0, 1e-9);
  EXPECT_NEAR(supine.torso_front_z(), 1.0, 1e-9);
  EXPECT_NEAR(upright.torso_front_z(), 0.0, 1e-9);
  EXPECT_NEAR(prone.torso_roll(), supine.torso_roll(), 1e-9);
}

TEST(Physics, KneelingRobotStaysPutOnFlatGround) {
  Simulation sim = kneeling("flat");
  run_for(sim, 1.0);  // settle onto hands and knees
  const Eigen::Vector3d start = sim.center_of_mass();
  run_for(sim, 5.0);
  // 2 mm in 5 s: QuickStep's 20 iterations leave a creep of about 0.3 mm/s with the
  // back-EMF servo model (exact dWorldStep: none), 0.3 % of the crawl's speed
  // (docs/simulation.md).
  EXPECT_LT((sim.center_of_mass() - start).norm(), limit::kCreep);
  // Servos hold the posture: every joint within 1 degree of its target.
  EXPECT_LT((sim.true_joint_angles() - kneeling_pose(humanoid())).cwiseAbs().maxCoeff(),
            limit::kHoldError);
}

TEST(Physics, TouchSensorsCarryTheWholeWeight) {
  Simulation sim = kneeling("flat");
  run_for(sim, 1.5);
  const double weight = humanoid().total_mass() * 9.81;
  EXPECT_NEAR(mean_fsr_sum(sim, 0.5), weight, limit::kWeightTolerance * weight);
  // Kneeling means hands and knees (shins) carry it, not the torso.
  const std::vector<std::string> names = humanoid().fsr_names();
  double hands = 0, shins = 0, trunk = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    const double f = sim.fsr_forces()[i];
    if (names[i].find("forearm") != std::string::npos) hands += f;
    if (names[i].find("shin") != std::string::npos) shins += f;
    if (names[i].rfind("torso", 0) == 0 || names[i].rfind("pelvis", 0) == 0 ||
        names[i].rfind("head", 0) == 0)
      trunk += f;
  }
  EXPECT_GT(hands, limit::kLimbShare * weight);
  EXPECT_GT(shins, limit::kLimbShare * weight);
  EXPECT_EQ(trunk, 0.0);
}

TEST(Physics, HalfMassHalvesTheForceOnTheSensors) {
  Simulation full = kneeling("flat");
  Simulation half = kneeling("mass=0.5");
  run_for(full, 1.5);
  run_for(half, 1.5);
  EXPECT_NEAR(half.total_mass(), 0.5 * humanoid().total_mass(), 1e-9);
  const double ratio = mean_fsr_sum(half, 0.5) / mean_fsr_sum(full, 0.5);
  EXPECT_NEAR(ratio, 0.5, limit::kHalfMassTolerance);
}

double slide_after_push(const std::string& condition) {
  return sg::slide_after_push(humanoid(), condition, SimConfig{});
}

TEST(Physics, LowFrictionLetsAPushedRobotSlideFurther) {
  const double reference = slide_after_push("flat");
  const double slippery = slide_after_push("friction=0.1");
  EXPECT_LT(std::abs(reference), limit::kReferenceSlide);
  EXPECT_GT(slippery, limit::kSlipperySlide);
  EXPECT_GT(slippery, limit::kSlipperyOverReference * std::abs(reference));
}

TEST(Physics, SlopeTiltsTheContactNormals) {
  Simulation sim = kneeling("slope=20");
  run_for(sim, 1.0);
  ASSERT_FALSE(sim.contacts().empty());
  for (const ContactPoint& c : sim.contacts()) {
    const double tilt = std::acos(c.normal.z()) / test::kDeg;
    EXPECT_NEAR(tilt, 20.0, 1e-6);
    EXPECT_LT(c.normal.x(), 0);  // ascending along +x: the ground pushes back and up
  }
}

TEST(Physics, RoughTerrainStartsOnTheTiles) {
  Simulation sim = kneeling("rough:3");
  run_for(sim, 1.0);
  EXPECT_FALSE(sim.terrain().tiles.empty());
  EXPECT_GT(sim.center_of_mass().z(), 0.07 + 0.08);  // tiles stand 7 cm above the floor
}

TEST(Physics, ServosReachTheirTargetsWithinTheirSpeedLimit) {
  Simulation sim = kneeling("flat");
  run_for(sim, 1.0);
  Eigen::VectorXd q = kneeling_pose(humanoid());
  const int neck = humanoid().joint_index("neck_yaw");
  q[neck] = 0.6;
  sim.set_servo_targets(q);
  run_for(sim, 0.05);
  // The head cannot turn faster than the servo's no-load speed.
  EXPECT_LT(sim.true_joint_angles()[neck],
            0.05 * humanoid().joints[neck].servo.max_speed + limit::kNeckSpeedMargin);
  run_for(sim, 1.0);
  EXPECT_NEAR(sim.true_joint_angles()[neck], 0.6, limit::kNeckReach);
}

TEST(Physics, AnIntegralTermRemovesTheServosStandingErrorUnderLoad) {
  // Kneeling, the hips and knees carry the body: a P servo holds them about half a degree
  // below their targets (the error that makes the holding torque). The PID servo's integral
  // supplies that torque instead, so their standing error shrinks. (The yaw and roll joints,
  // in the closed loop of four limbs on the ground, have no load to hold and no standing
  // error worth the name either way.)
  RobotModel pid = humanoid();
  for (RobotJoint& j : pid.joints) j.servo.ki = 150;
  const auto standing_error = [](const RobotModel& robot) {
    Simulation sim = kneeling_simulation(robot, "flat", SimConfig{});
    step_for(sim, 4.0);
    const Eigen::VectorXd e = (sim.true_joint_angles() - kneeling_pose(robot)).cwiseAbs();
    double worst = 0;
    for (const char* j : {"l_hip_pitch", "r_hip_pitch", "l_knee_pitch", "r_knee_pitch"})
      worst = std::max(worst, e[robot.joint_index(j)]);
    return worst;
  };
  const double p_error = standing_error(humanoid());
  const double pid_error = standing_error(pid);
  EXPECT_GT(p_error, 0.005);  // about 0.5 degree
  EXPECT_LT(pid_error, 0.25 * p_error) << "P " << p_error << " rad, PID " << pid_error << " rad";
}

TEST(Physics, TargetsAreClampedToTheJointLimits) {
  Simulation sim = kneeling("flat");
  Eigen::VectorXd q = kneeling_pose(humanoid());
  q[humanoid().joint_index("l_knee_pitch")] = 10.0;
  sim.set_servo_targets(q);
  EXPECT_DOUBLE_EQ(sim.servo_targets()[humanoid().joint_index("l_knee_pitch")],
                   humanoid().joints[humanoid().joint_index("l_knee_pitch")].upper);
}

// A target vector of another size (another robot's, a motion of other joints) was read past
// its end in Release; it is refused, naming both sizes, and the targets stay as they were.
TEST(Physics, ServoTargetsOfTheWrongSizeAreRefused) {
  Simulation sim = kneeling("flat");
  const Eigen::VectorXd before = sim.servo_targets();
  for (const Eigen::Index n :
       {Eigen::Index{0}, Eigen::Index{3}, Eigen::Index{21}, Eigen::Index{23}}) {
    try {
      sim.set_servo_targets(Eigen::VectorXd::Zero(n));
      FAIL() << n << " targets were accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "servo targets: " + std::to_string(n) + " angles given, the robot has 22 joints");
    }
  }
  EXPECT_EQ(sim.servo_targets(), before);
}

TEST(Physics, ABlowUpEndsTheRunWithAnErrorNotACrash) {
  RobotModel wild = humanoid();
  for (RobotJoint& j : wild.joints) {
    j.servo.kp = 1e6;  // far beyond what an explicit servo can take at this step
    j.servo.max_torque = 1e4;
    j.servo.max_speed = 1e4;
  }
  Motion m;
  m.name = "wave";
  m.joints.clear();
  for (const RobotJoint& j : wild.joints) m.joints.push_back(j.name);
  Key a{0.0, std::vector<double>(22, 0.0), Interpolation::Linear, {}};
  Key b{0.5, std::vector<double>(22, 0.5), Interpolation::Linear, {}};
  m.keys = {a, b};
  SimConfig config;
  RunOptions options;
  options.duration = 5;
  const RunResult r = run_open_loop(wild, m, Condition::parse("flat"), config, options);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("blew up"), std::string::npos) << r.error;
  EXPECT_LT(r.duration_s, 5.0);
}

TEST(Physics, WrongPostureSizeIsRejected) {
  EXPECT_THROW(Simulation(humanoid(), Condition{}, SimConfig{}, Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
}

}  // namespace
}  // namespace sg
