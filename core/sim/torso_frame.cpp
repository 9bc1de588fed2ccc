#include "core/sim/torso_frame.h"

#include <Eigen/Geometry>
#include <cmath>

namespace sg {

Eigen::Matrix3d torso_frame_from_start(const Eigen::Matrix3d& start_rotation) {
  // The world's +y in the root's frame, snapped to the nearest root axis (ties: the first).
  const Eigen::Vector3d left = start_rotation.transpose() * Eigen::Vector3d::UnitY();
  Eigen::Index axis = 0;
  left.cwiseAbs().maxCoeff(&axis);
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  l[axis] = left[axis] < 0 ? -1.0 : 1.0;

  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  if (l == y) return Eigen::Matrix3d::Identity();
  if (l == -y) return Eigen::Vector3d(-1, -1, 1).asDiagonal();  // half a turn about z
  // A quarter turn about k = y x l takes y onto l: Rodrigues with sin = 1, 1 - cos = 1.
  const Eigen::Vector3d k = y.cross(l);
  Eigen::Matrix3d K;
  K << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  return Eigen::Matrix3d::Identity() + K + K * K;
}

}  // namespace sg
