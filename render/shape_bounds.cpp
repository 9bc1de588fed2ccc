#include "render/shape_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sg {

namespace {

// Half extents of a shape's bounding box in its own frame.
Eigen::Vector3d half_extents(const CollisionShape& shape) {
  switch (shape.kind) {
    case CollisionShape::Kind::Box:
    case CollisionShape::Kind::Mesh:
      return 0.5 * shape.size;
    case CollisionShape::Kind::Sphere:
      return Eigen::Vector3d::Constant(shape.size.x());
    case CollisionShape::Kind::Cylinder:
      return Eigen::Vector3d(shape.size.x(), shape.size.x(), 0.5 * shape.size.z());
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace

Eigen::Isometry3d shape_world_pose(const CollisionShape& shape,
                                   const Eigen::Isometry3d& link_pose) {
  // A mesh is placed (and bounded, picked, drawn as a stand-in) as its bounding box, centred.
  if (shape.kind == CollisionShape::Kind::Mesh && shape.mesh)
    return link_pose * shape.origin *
           Eigen::Translation3d(0.5 * (shape.mesh->lower + shape.mesh->upper));
  return link_pose * shape.origin;
}

double lowest_point_z(const CollisionShape& shape, const Eigen::Isometry3d& link_pose) {
  const Eigen::Isometry3d pose = shape_world_pose(shape, link_pose);
  const double centre_z = pose.translation().z();
  // Row 2 of the rotation: how much each local axis contributes to world z.
  const Eigen::Vector3d z_row = pose.linear().row(2).transpose();
  switch (shape.kind) {
    case CollisionShape::Kind::Box:
    case CollisionShape::Kind::Mesh:
      return centre_z - 0.5 * (z_row.cwiseAbs().dot(shape.size));
    case CollisionShape::Kind::Sphere:
      return centre_z - shape.size.x();
    case CollisionShape::Kind::Cylinder: {
      // The lowest cap point: down the axis by half the length, then down the cap's rim.
      const double axis_z = std::abs(z_row.z());
      const double rim = std::sqrt(std::max(0.0, 1 - axis_z * axis_z));
      return centre_z - 0.5 * shape.size.z() * axis_z - shape.size.x() * rim;
    }
  }
  return centre_z;
}

double lowest_point_z(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& link_poses) {
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < robot.links.size() && i < link_poses.size(); ++i)
    for (const CollisionShape& s : robot.links[i].shapes)
      lowest = std::min(lowest, lowest_point_z(s, link_poses[i]));
  return lowest;
}

std::vector<Eigen::Vector3d> shape_corner_points(const RobotModel& robot,
                                                 const std::vector<Eigen::Isometry3d>& link_poses) {
  std::vector<Eigen::Vector3d> points;
  for (size_t i = 0; i < robot.links.size() && i < link_poses.size(); ++i) {
    for (const CollisionShape& s : robot.links[i].shapes) {
      const Eigen::Isometry3d pose = shape_world_pose(s, link_poses[i]);
      const Eigen::Vector3d h = half_extents(s);
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d local((corner & 1) ? h.x() : -h.x(), (corner & 2) ? h.y() : -h.y(),
                                    (corner & 4) ? h.z() : -h.z());
        points.push_back(pose * local);
      }
    }
  }
  return points;
}

double exit_distance(const RobotLink& link, const Eigen::Isometry3d& link_pose,
                     const Eigen::Vector3d& from, const Eigen::Vector3d& direction) {
  double out = 0;
  for (const CollisionShape& shape : link.shapes) {
    const Eigen::Isometry3d pose = shape_world_pose(shape, link_pose);
    const Eigen::Vector3d p = pose.inverse() * from, d = pose.linear().transpose() * direction;
    const Eigen::Vector3d h = half_extents(shape);
    if ((p.cwiseAbs() - h).maxCoeff() > 0) continue;  // starts outside this box
    // Inside a box the ray leaves through the first face it reaches (slab method).
    double t = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k)
      if (d[k] != 0) t = std::min(t, ((d[k] > 0 ? h[k] : -h[k]) - p[k]) / d[k]);
    if (std::isfinite(t)) out = std::max(out, t);
  }
  return out;
}

}  // namespace sg
