#include "render/shadow_footprint.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace sg {

namespace {

Eigen::Vector3d project(const Eigen::Matrix4d& m, const Eigen::Vector3d& p) {
  const Eigen::Vector4d c = m * p.homogeneous();
  return c.head<3>() / c.w();
}

}  // namespace

ShadowFootprint::ShadowFootprint(const Eigen::Matrix4d& sun,
                                 const std::vector<Eigen::Vector3d>& casters, double margin)
    : sun_(sun), sun_inverse_(sun.inverse()) {
  near_z_ = 1;
  for (const Eigen::Vector3d& p : casters) {
    const Eigen::Vector3d c = project(sun_, p);
    rect_.extend(c.head<2>());
    near_z_ = std::min(near_z_, c.z());
  }
  if (rect_.isEmpty()) return;
  rect_.min().array() -= margin;
  rect_.max().array() += margin;
  // Outside the map the shader treats everything as sunlit.
  rect_ = rect_.intersection(Eigen::AlignedBox2d(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)));
  near_z_ = std::max(-1.0, near_z_ - margin);
}

bool ShadowFootprint::may_shadow(const Eigen::Vector3d* points, size_t count) const {
  if (rect_.isEmpty() || count == 0) return false;
  Eigen::AlignedBox2d box;
  for (size_t i = 0; i < count; ++i) box.extend(project(sun_, points[i]).head<2>());
  return box.intersects(rect_);
}

std::optional<std::array<Eigen::Vector3d, 8>> ShadowFootprint::slab(
    const Eigen::Vector3d& plane_normal, double low, double high) const {
  if (rect_.isEmpty()) return std::nullopt;
  const Eigen::Vector3d n = plane_normal.normalized();
  std::array<Eigen::Vector3d, 8> corners;
  for (int k = 0; k < 4; ++k) {
    const double x = (k & 1) ? rect_.max().x() : rect_.min().x();
    const double y = (k & 2) ? rect_.max().y() : rect_.min().y();
    // The sun's ray through this corner of the rectangle, from the casters' sunward end.
    const Eigen::Vector3d a = project(sun_inverse_, Eigen::Vector3d(x, y, near_z_));
    const Eigen::Vector3d d = project(sun_inverse_, Eigen::Vector3d(x, y, 1)) - a;
    const double along = n.dot(d);
    if (std::abs(along) < 1e-9 * d.norm()) return std::nullopt;
    // Where the ray crosses n.p = h, not before its start.
    const auto crossing = [&](double h) { return a + std::max(0.0, (h - n.dot(a)) / along) * d; };
    corners[static_cast<size_t>(k)] = crossing(high);
    corners[static_cast<size_t>(k + 4)] = crossing(low);
  }
  return corners;
}

}  // namespace sg
