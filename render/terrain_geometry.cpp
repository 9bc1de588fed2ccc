#include "render/terrain_geometry.h"

#include <cmath>

namespace sg {

Eigen::Matrix3d plane_rotation(const Eigen::Vector3d& plane_normal) {
  const Eigen::Vector3d z = plane_normal.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z.x() * z;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - z.y() * z;  // a wall facing x
  x.normalize();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

Eigen::Vector3d project_onto_plane(const Eigen::Vector3d& plane_normal, const Eigen::Vector3d& p) {
  const Eigen::Vector3d n = plane_normal.normalized();
  return p - n.dot(p) * n;
}

GridLines make_grid_lines(const Eigen::Vector3d& plane_normal, const Eigen::Vector3d& around,
                          double spacing, double half_extent, int major_every, double lift) {
  GridLines grid;
  if (!(spacing > 0) || !(half_extent > 0)) return grid;
  const Eigen::Matrix3d r = plane_rotation(plane_normal);
  // The centre in plane coordinates, snapped to the grid.
  const Eigen::Vector3d local = r.transpose() * around;
  const long cu = std::lround(local.x() / spacing), cv = std::lround(local.y() / spacing);
  const long n = static_cast<long>(std::ceil(half_extent / spacing));
  auto world = [&](double u, double v) { return Eigen::Vector3d(r * Eigen::Vector3d(u, v, lift)); };
  const double lo_u = (cu - n) * spacing, hi_u = (cu + n) * spacing;
  const double lo_v = (cv - n) * spacing, hi_v = (cv + n) * spacing;
  for (long k = -n; k <= n; ++k) {
    const long iu = cu + k, iv = cv + k;
    auto& along_v = (major_every > 0 && iu % major_every == 0) ? grid.major : grid.minor;
    along_v.push_back(world(iu * spacing, lo_v));
    along_v.push_back(world(iu * spacing, hi_v));
    auto& along_u = (major_every > 0 && iv % major_every == 0) ? grid.major : grid.minor;
    along_u.push_back(world(lo_u, iv * spacing));
    along_u.push_back(world(hi_u, iv * spacing));
  }
  return grid;
}

std::vector<Eigen::Vector3d> ribbon_strip(const std::vector<Eigen::Vector3d>& points,
                                          const Eigen::Vector3d& eye, double width) {
  std::vector<Eigen::Vector3d> strip;
  if (points.size() < 2) return strip;
  Eigen::Vector3d last_side = Eigen::Vector3d::UnitZ();
  for (size_t i = 0; i < points.size(); ++i) {
    // Tangent from the neighbours; side across it, perpendicular to the line of sight.
    const Eigen::Vector3d tangent =
        points[std::min(i + 1, points.size() - 1)] - points[i > 0 ? i - 1 : 0];
    Eigen::Vector3d side = tangent.cross(eye - points[i]);
    if (side.norm() > 1e-12)
      last_side = side.normalized();  // else: standing still or seen end-on, keep the last
    strip.push_back(points[i] - 0.5 * width * last_side);
    strip.push_back(points[i] + 0.5 * width * last_side);
  }
  return strip;
}

}  // namespace sg
