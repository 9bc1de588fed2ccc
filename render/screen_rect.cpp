#include "render/screen_rect.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sg {

std::optional<PixelRect> screen_rect(const std::vector<Eigen::Vector3d>& points,
                                     const Eigen::Matrix4d& view_projection, int width,
                                     int height) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector4d c = view_projection * p.homogeneous();
    if (!(c.w() > 0) || !(std::abs(c.z()) < c.w())) return std::nullopt;
    const double x = (0.5 * c.x() / c.w() + 0.5) * width, y = (0.5 * c.y() / c.w() + 0.5) * height;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  PixelRect r;
  if (points.empty()) return r;
  // A pixel more each way: a fragment belongs to a triangle by its centre, rounding aside.
  const auto clamp_x = [&](double v) { return static_cast<int>(std::clamp(v, 0.0, 1.0 * width)); };
  const auto clamp_y = [&](double v) { return static_cast<int>(std::clamp(v, 0.0, 1.0 * height)); };
  r.x = clamp_x(std::floor(x0) - 1);
  r.y = clamp_y(std::floor(y0) - 1);
  r.width = clamp_x(std::ceil(x1) + 1) - r.x;
  r.height = clamp_y(std::ceil(y1) + 1) - r.y;
  return r;
}

std::vector<PixelRect> rects_around(const PixelRect& inner, int width, int height) {
  std::vector<PixelRect> around;
  const auto add = [&](const PixelRect& r) {
    if (!r.empty()) around.push_back(r);
  };
  if (inner.empty()) {
    add({0, 0, width, height});
    return around;
  }
  const int top = inner.y + inner.height;
  add({0, 0, width, inner.y});
  add({0, top, width, height - top});
  add({0, inner.y, inner.x, inner.height});
  add({inner.x + inner.width, inner.y, width - inner.x - inner.width, inner.height});
  return around;
}

}  // namespace sg
