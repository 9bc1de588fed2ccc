// The chain IK of core/robot/chain_ik.h on the built-in robot's limbs: a reachable target is
// reached, the angles stay within their limits, joints outside the chain are untouched, and a
// target out of reach gets the nearest the limb can come.
#include "core/robot/chain_ik.h"

#include <gtest/gtest.h>

#include <random>

#include "core/robot/kinematics.h"
#include "tests/core/robot_fixture.h"

namespace sg {
namespace {

const RobotModel& robot() {
  return test::humanoid();
}

int link(const std::string& name) {
  const int l = robot().link_index(name);
  EXPECT_GE(l, 0) << name;
  return l;
}

std::vector<int> joints(std::initializer_list<const char*> names) {
  std::vector<int> out;
  for (const char* n : names) out.push_back(robot().joint_index(n));
  return out;
}

// A random posture within the limits.
Eigen::VectorXd random_pose(std::mt19937& rng) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(robot().joints.size()));
  for (std::size_t j = 0; j < robot().joints.size(); ++j) {
    const RobotJoint& rj = robot().joints[j];
    q[static_cast<Eigen::Index>(j)] = std::uniform_real_distribution<>(rj.lower, rj.upper)(rng);
  }
  return q;
}

Eigen::Vector3d point_of(const Eigen::VectorXd& q, int l, const Eigen::Vector3d& local) {
  return forward_kinematics(robot(), q,
                            Eigen::Isometry3d::Identity())[static_cast<std::size_t>(l)] *
         local;
}

void expect_within_limits(const Eigen::VectorXd& q) {
  for (std::size_t j = 0; j < robot().joints.size(); ++j) {
    const RobotJoint& rj = robot().joints[j];
    EXPECT_GE(q[static_cast<Eigen::Index>(j)], rj.lower) << rj.name;
    EXPECT_LE(q[static_cast<Eigen::Index>(j)], rj.upper) << rj.name;
  }
}

void expect_outside_untouched(const Eigen::VectorXd& before, const Eigen::VectorXd& after,
                              const std::vector<int>& chain) {
  for (Eigen::Index j = 0; j < before.size(); ++j) {
    if (std::find(chain.begin(), chain.end(), j) == chain.end()) {
      EXPECT_EQ(after[j], before[j]) << robot().joints[static_cast<std::size_t>(j)].name;
    }
  }
}

TEST(LimbChainJoints, RunFromTheBranchPointDownToTheLink) {
  EXPECT_EQ(limb_chain_joints(robot(), link("l_forearm")),
            joints({"l_shoulder_pitch", "l_shoulder_roll", "l_arm_yaw", "l_elbow_pitch"}));
  EXPECT_EQ(limb_chain_joints(robot(), link("r_foot")),
            joints({"r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee_pitch", "r_ankle_pitch",
                    "r_ankle_roll"}));
  EXPECT_EQ(limb_chain_joints(robot(), link("l_shin")),
            joints({"l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee_pitch"}));
  EXPECT_EQ(limb_chain_joints(robot(), link("head")), joints({"neck_yaw"}));
  EXPECT_TRUE(limb_chain_joints(robot(), 0).empty());  // the root
}

// Targets made by forward kinematics of postures are reachable by construction: the start
// posture with its chain's joints turned by up to 0.6 rad each (clamped into the limits), a
// move the size of a drag in the viewport.
TEST(ChainIk, ReachesReachableTargetsWithinLimitsTouchingOnlyTheChain) {
  std::mt19937 rng(7);
  const struct {
    const char* link;
    Eigen::Vector3d point;
  } ends[] = {{"l_forearm", {0, 0, -0.08}},
              {"r_forearm", {0, 0, -0.08}},
              {"l_foot", {0.03, 0, -0.01}},
              {"r_foot", {-0.02, 0.01, -0.01}}};
  for (const auto& end : ends) {
    const int l = link(end.link);
    const std::vector<int> chain = limb_chain_joints(robot(), l);
    for (int i = 0; i < 25; ++i) {
      const Eigen::VectorXd start = random_pose(rng);
      Eigen::VectorXd goal = start;
      for (const int j : chain) {
        const RobotJoint& rj = robot().joints[static_cast<std::size_t>(j)];
        goal[j] = std::clamp(goal[j] + std::uniform_real_distribution<>(-0.6, 0.6)(rng), rj.lower,
                             rj.upper);
      }
      const Eigen::Vector3d target = point_of(goal, l, end.point);
      const ChainIkResult r = solve_chain_ik(robot(), start, Eigen::Isometry3d::Identity(), chain,
                                             l, end.point, target);
      EXPECT_TRUE(r.reached) << end.link << " #" << i << ": " << r.error << " m after "
                             << r.iterations << " iterations";
      EXPECT_NEAR((point_of(r.q, l, end.point) - target).norm(), r.error, 1e-12);
      expect_within_limits(r.q);
      expect_outside_untouched(start, r.q, chain);
    }
  }
}

TEST(ChainIk, ReachesATargetNearTheHandWithinAMillimetre) {
  const int l = link("l_forearm");
  const std::vector<int> chain = limb_chain_joints(robot(), l);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(robot().joints.size()));
  q[robot().joint_index("l_elbow_pitch")] = -0.8;
  q[robot().joint_index("l_shoulder_roll")] = 0.3;
  const Eigen::Vector3d hand(0, 0, -0.08);
  const Eigen::Vector3d target = point_of(q, l, hand) + Eigen::Vector3d(0.03, -0.02, 0.04);
  const ChainIkResult r =
      solve_chain_ik(robot(), q, Eigen::Isometry3d::Identity(), chain, l, hand, target);
  EXPECT_TRUE(r.reached) << r.error;
  EXPECT_LT((point_of(r.q, l, hand) - target).norm(), 1e-3);
  expect_within_limits(r.q);
  expect_outside_untouched(q, r.q, chain);
}

TEST(ChainIk, StartsFromAnglesOutsideTheLimitsClampedIn) {
  const int l = link("l_shin");
  const std::vector<int> chain = limb_chain_joints(robot(), l);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(robot().joints.size()));
  q[robot().joint_index("l_knee_pitch")] = -1.0;  // below its lower limit, 0
  const Eigen::Vector3d point(0, 0, -0.04);
  const ChainIkResult r = solve_chain_ik(robot(), q, Eigen::Isometry3d::Identity(), chain, l, point,
                                         point_of(q, l, point));
  expect_within_limits(r.q);
}

// A target 2 m off: the arm points at it, stretched as far as its limits let it, and the result
// is the nearest of the postures it went through (no nearer than the shoulder's distance minus
// the arm's length).
TEST(ChainIk, GivesTheBestEffortForAnUnreachableTarget) {
  const int l = link("l_forearm");
  const std::vector<int> chain = limb_chain_joints(robot(), l);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(robot().joints.size()));
  q[robot().joint_index("l_elbow_pitch")] = -1.2;
  const Eigen::Vector3d hand(0, 0, -0.08);
  const Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  const std::vector<Eigen::Isometry3d> poses = forward_kinematics(robot(), q, root);
  const Eigen::Vector3d shoulder =
      poses[static_cast<std::size_t>(link("l_shoulder_link"))].translation();
  const Eigen::Vector3d target = shoulder + Eigen::Vector3d(0.6, 1.2, -1.5);
  const double before = (point_of(q, l, hand) - target).norm();
  const ChainIkResult r = solve_chain_ik(robot(), q, root, chain, l, hand, target);
  EXPECT_FALSE(r.reached);
  expect_within_limits(r.q);
  expect_outside_untouched(q, r.q, chain);
  // The arm's reach from the shoulder joint: the hand point's largest distance from it over
  // many postures (the straight arm's, about).
  std::mt19937 rng(3);
  double reach = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::VectorXd p = random_pose(rng);
    const Eigen::Vector3d s =
        forward_kinematics(robot(), p, root)[static_cast<std::size_t>(link("l_shoulder_link"))]
            .translation();
    reach = std::max(reach, (point_of(p, l, hand) - s).norm());
  }
  const double distance = (target - shoulder).norm();
  EXPECT_LT(r.error, before - 0.05);
  EXPECT_GE(r.error, distance - reach - 0.005);
  EXPECT_LT(r.error, distance - reach + 0.01) << "the arm should reach straight towards it";
}

}  // namespace
}  // namespace sg
