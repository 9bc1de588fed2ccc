#include "core/robot/chain_ik.h"

#include <algorithm>
#include <cmath>

#include "core/robot/kinematics.h"

namespace sg {

namespace {

// The chain's part of the IK problem: its joints' limits and which of them move the link.
struct ChainJoint {
  int joint;
  double lower, upper;
  bool moves_link;  // an ancestor of the link: else it cannot move the point
};

double clamp_to(const ChainJoint& c, double angle) {
  return std::clamp(angle, c.lower, c.upper);
}

// Joints whose child link is the link or one of its ancestors.
std::vector<bool> ancestor_joints(const RobotModel& robot, int link) {
  std::vector<bool> moves(robot.joints.size(), false);
  for (int l = link; l >= 0;) {
    const int j = robot.links[static_cast<std::size_t>(l)].parent_joint;
    if (j < 0) break;
    moves[static_cast<std::size_t>(j)] = true;
    l = robot.joints[static_cast<std::size_t>(j)].parent_link;
  }
  return moves;
}

Eigen::Vector3d point_at(const RobotModel& robot, const Eigen::VectorXd& q,
                         const Eigen::Isometry3d& root, int link, const Eigen::Vector3d& local) {
  return forward_kinematics(robot, q, root)[static_cast<std::size_t>(link)] * local;
}

}  // namespace

std::vector<int> limb_chain_joints(const RobotModel& robot, int link) {
  std::vector<int> children(robot.links.size(), 0);
  for (const RobotJoint& j : robot.joints)
    if (j.parent_link >= 0) ++children[static_cast<std::size_t>(j.parent_link)];
  std::vector<int> chain;
  for (int l = link; l >= 0;) {
    const int j = robot.links[static_cast<std::size_t>(l)].parent_joint;
    if (j < 0) break;
    chain.push_back(j);
    l = robot.joints[static_cast<std::size_t>(j)].parent_link;
    if (l < 0 || children[static_cast<std::size_t>(l)] != 1) break;
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

ChainIkResult solve_chain_ik(const RobotModel& robot, const Eigen::VectorXd& q0,
                             const Eigen::Isometry3d& root_pose, const std::vector<int>& chain,
                             int link, const Eigen::Vector3d& point_in_link,
                             const Eigen::Vector3d& target, const ChainIkOptions& options) {
  const std::vector<bool> ancestors = ancestor_joints(robot, link);
  std::vector<ChainJoint> joints;
  for (const int j : chain) {
    const RobotJoint& rj = robot.joints[static_cast<std::size_t>(j)];
    const bool limited = rj.limited && rj.lower <= rj.upper;
    joints.push_back({j, limited ? rj.lower : -INFINITY, limited ? rj.upper : INFINITY,
                      ancestors[static_cast<std::size_t>(j)]});
  }
  const auto n = static_cast<Eigen::Index>(joints.size());

  ChainIkResult r;
  r.q = q0;
  for (const ChainJoint& c : joints) r.q[c.joint] = clamp_to(c, r.q[c.joint]);
  r.error = (target - point_at(robot, r.q, root_pose, link, point_in_link)).norm();
  const double lambda2 = options.damping * options.damping;
  int stalled = 0;
  while (r.error > options.tolerance && r.iterations < options.max_iterations && stalled < 8) {
    ++r.iterations;
    const std::vector<Eigen::Isometry3d> poses = forward_kinematics(robot, r.q, root_pose);
    const Eigen::Vector3d p = poses[static_cast<std::size_t>(link)] * point_in_link;
    const Eigen::Vector3d e = target - p;
    // Column i: how the point moves per radian of joint i, about its axis through its origin
    // (a joint turns its child frame about the axis at the child frame's origin).
    Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(3, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!joints[static_cast<std::size_t>(i)].moves_link) continue;
      const RobotJoint& rj = robot.joints[static_cast<std::size_t>(joints[i].joint)];
      const Eigen::Isometry3d& child = poses[static_cast<std::size_t>(rj.child_link)];
      const Eigen::Vector3d axis = child.linear() * rj.axis;
      jacobian.col(i) = axis.cross(p - child.translation());
    }
    // The damped step over the joints that may move; a joint at a limit that the step pushes
    // further is held and the step solved again without it.
    std::vector<bool> held(joints.size(), false);
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(n);
    for (Eigen::Index pass = 0; pass <= n; ++pass) {
      Eigen::MatrixXd free = jacobian;
      for (Eigen::Index i = 0; i < n; ++i)
        if (held[static_cast<std::size_t>(i)]) free.col(i).setZero();
      const Eigen::Matrix3d a = free * free.transpose() + lambda2 * Eigen::Matrix3d::Identity();
      dq = free.transpose() * a.ldlt().solve(e);
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > options.max_step) dq *= options.max_step / largest;
      bool newly_held = false;
      for (Eigen::Index i = 0; i < n; ++i) {
        const ChainJoint& c = joints[static_cast<std::size_t>(i)];
        const double angle = r.q[c.joint];
        const bool pushes_out = (angle <= c.lower && dq[i] < 0) || (angle >= c.upper && dq[i] > 0);
        if (pushes_out && !held[static_cast<std::size_t>(i)]) {
          held[static_cast<std::size_t>(i)] = true;
          newly_held = true;
        }
      }
      if (!newly_held) break;
    }
    // Take the step, halving it while it makes things worse (a damped step overshoots where
    // the limb's curvature is large); keep the best posture.
    bool improved = false;
    for (int halving = 0; halving < 6 && !improved; ++halving, dq *= 0.5) {
      Eigen::VectorXd q = r.q;
      for (Eigen::Index i = 0; i < n; ++i) {
        const ChainJoint& c = joints[static_cast<std::size_t>(i)];
        q[c.joint] = clamp_to(c, q[c.joint] + dq[i]);
      }
      const double error = (target - point_at(robot, q, root_pose, link, point_in_link)).norm();
      if (error < r.error) {
        // Tiny gains mean the point is as near as the limb lets it get (an unreachable target).
        stalled = r.error - error < 1e-3 * options.tolerance ? stalled + 1 : 0;
        r.q = std::move(q);
        r.error = error;
        improved = true;
      }
    }
    if (!improved) break;
  }
  r.reached = r.error <= options.tolerance;
  return r;
}

}  // namespace sg
