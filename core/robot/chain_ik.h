// Inverse kinematics of one chain of a RobotModel by damped least squares: move a point of a
// link towards a target position by turning only the chain's joints, within their limits, with
// the root held where it is. Plain math on the model (no simulation): the 3D viewport drags a
// hand or a foot with it.
//
// Each iteration takes the step dq = J^T (J J^T + lambda^2 I)^-1 e (Wampler's damped least
// squares; Buss, "Introduction to inverse kinematics with Jacobian transpose, pseudoinverse and
// damped least squares methods", 2004), where e is the point's error and J its 3 x n Jacobian
// over the chain. The damping keeps steps small near singular poses (a straight knee) and for
// targets out of reach, where the plain pseudoinverse would swing the limb about. Limits: a
// joint at a limit that the step would push further is held there and left out of the next
// solve of that iteration (an active set), so the other joints make up for it; every returned
// angle lies within its limits.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/robot/robot_model.h"

namespace sg {

struct ChainIkOptions {
  double damping = 0.01;     // lambda, m
  int max_iterations = 200;  // iterations at most
  double tolerance = 1e-4;   // m: the point is there when this close
  double max_step = 0.2;     // rad: largest change of one joint in one iteration
};

struct ChainIkResult {
  Eigen::VectorXd q;  // every joint: the chain's solved, the others exactly as given
  double error = 0;   // m: the point's distance from the target at q
  int iterations = 0;
  bool reached = false;  // error <= tolerance
};

// The joints of link's limb from its branch point down to link, root-most first: link's parent
// joint, then up the tree while the parent link has a single child link (a branch point ends
// the chain, as render/limb_chains.h splits the tree into limbs). Empty for the root.
std::vector<int> limb_chain_joints(const RobotModel& robot, int link);

// Moves point_in_link (link's frame) towards target (world) by turning the joints of `chain`
// (indices into robot.joints) from q (one angle per joint), the root at root_pose. The best
// posture found: for a target out of reach, the nearest the point got.
ChainIkResult solve_chain_ik(const RobotModel& robot, const Eigen::VectorXd& q,
                             const Eigen::Isometry3d& root_pose, const std::vector<int>& chain,
                             int link, const Eigen::Vector3d& point_in_link,
                             const Eigen::Vector3d& target, const ChainIkOptions& options = {});

}  // namespace sg
