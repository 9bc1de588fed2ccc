// Rectangles of pixels for the scissor test: where a set of world points can appear on screen,
// and the rest of the viewport around such a rectangle. The renderer shades the shadow's region
// (shadow_footprint.h) with the shadow lookups and the rest without; scissor rectangles split
// a draw exactly, and llvmpipe applies them when it bins triangles, before any fragment is
// shaded (a stencil mask, tried first, cost more than it saved: llvmpipe ran the expensive
// shader for the masked fragments too). Plain math, no GL.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace sg {

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;  // GL's convention: y from the bottom row
  bool empty() const { return width <= 0 || height <= 0; }
  bool operator==(const PixelRect&) const = default;
};

// The pixels the convex hull of `points` can cover in a width x height viewport, rounded out
// and clipped to the viewport. None when a point is behind the eye or outside the depth range
// (its projection does not bound the hull's).
std::optional<PixelRect> screen_rect(const std::vector<Eigen::Vector3d>& points,
                                     const Eigen::Matrix4d& view_projection, int width, int height);

// The viewport minus `inner` (inside it) as up to four non-empty rectangles: full-width bands
// below and above, and the left and right pieces between them.
std::vector<PixelRect> rects_around(const PixelRect& inner, int width, int height);

}  // namespace sg
