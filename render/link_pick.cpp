#include "render/link_pick.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/shape_bounds.h"

namespace sg {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The interval [enter, leave] of t where o + t d lies within the slab |x| <= half, narrowed into
// [lo, hi]; false when it becomes empty.
bool clip_slab(double o, double d, double half, double& lo, double& hi) {
  if (std::abs(d) < 1e-15) return std::abs(o) <= half;
  double t0 = (-half - o) / d, t1 = (half - o) / d;
  if (t0 > t1) std::swap(t0, t1);
  lo = std::max(lo, t0);
  hi = std::min(hi, t1);
  return lo <= hi;
}

// Where the ray (in the shape's frame) enters the box of these half extents.
std::optional<double> enter_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                const Eigen::Vector3d& half) {
  double lo = 0, hi = kInf;
  for (int a = 0; a < 3; ++a)
    if (!clip_slab(o[a], d[a], half[a], lo, hi)) return std::nullopt;
  return lo;
}

// Where the ray (d of unit length) enters the ball of radius r at the origin.
std::optional<double> enter_sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r) {
  const double b = o.dot(d), c = o.squaredNorm() - r * r;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double root = std::sqrt(disc);
  if (-b + root < 0) return std::nullopt;  // behind the origin
  return std::max(0.0, -b - root);
}

// The capped cylinder of radius r along z, from -half_length to half_length.
std::optional<double> enter_cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r,
                                     double half_length) {
  double lo = 0, hi = kInf;
  if (!clip_slab(o.z(), d.z(), half_length, lo, hi)) return std::nullopt;
  // The infinite cylinder x^2 + y^2 <= r^2: a quadratic in t over the ray's xy part.
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = o.x() * d.x() + o.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a < 1e-15) {
    if (c > 0) return std::nullopt;  // parallel to the axis, outside
  } else {
    const double disc = b * b - a * c;
    if (disc < 0) return std::nullopt;
    const double root = std::sqrt(disc);
    lo = std::max(lo, (-b - root) / a);
    hi = std::min(hi, (-b + root) / a);
  }
  if (lo > hi) return std::nullopt;
  return lo;
}

}  // namespace

std::optional<double> ray_enters_shape(const Ray& ray, const CollisionShape& shape,
                                       const Eigen::Isometry3d& shape_pose) {
  // In the shape's frame, where it is centred and axis-aligned (rigid: distances are kept).
  const Eigen::Isometry3d to_shape = shape_pose.inverse();
  const Eigen::Vector3d o = to_shape * ray.origin;
  const Eigen::Vector3d d = to_shape.linear() * ray.direction;
  switch (shape.kind) {
    case CollisionShape::Kind::Box:
    case CollisionShape::Kind::Mesh:  // its bounding box (shape_world_pose centres it)
      return enter_box(o, d, 0.5 * shape.size);
    case CollisionShape::Kind::Sphere:
      return enter_sphere(o, d, shape.size.x());
    case CollisionShape::Kind::Cylinder:
      return enter_cylinder(o, d, shape.size.x(), 0.5 * shape.size.z());
  }
  return std::nullopt;
}

std::optional<LinkHit> pick_link(const RobotModel& robot,
                                 const std::vector<Eigen::Isometry3d>& link_poses, const Ray& ray) {
  std::optional<LinkHit> best;
  for (std::size_t i = 0; i < robot.links.size() && i < link_poses.size(); ++i) {
    const std::vector<CollisionShape>& shapes = robot.links[i].shapes;
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      const auto t = ray_enters_shape(ray, shapes[s], shape_world_pose(shapes[s], link_poses[i]));
      if (t && (!best || *t < best->distance))
        best = LinkHit{static_cast<int>(i), static_cast<int>(s), *t, ray.at(*t)};
    }
  }
  return best;
}

}  // namespace sg
