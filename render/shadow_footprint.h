// Where the robot's shadow can fall, so that only what is seen there pays for the shadow-map
// lookups. On llvmpipe those lookups were most of a frame: a branch in the shader does not skip
// them (every lane of a fragment block runs both sides), so the renderer shades with a variant
// without lookups wherever this says nothing is shadowed — and there both variants give the
// same colours, since a lookup far from every caster returns "sunlit".
//
// The footprint is a rectangle in the sun's clip space (x, y; shadow_map.h): the casters'
// extent plus a margin for the lookup's offset along the normal and its filter taps. The sun's
// projection is orthographic, so a receiver is outside the footprint exactly when its points
// project outside the rectangle, whatever their depth; and every shadowed point lies in the
// prism of sun rays through the rectangle, from the casters on away from the sun. The ground's
// shadow is where that prism crosses the slab of heights the ground's receivers span: on flat
// ground a thin slice, much less of the screen than the whole prism down to the ground.
// Plain math, no GL.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <vector>

namespace sg {

class ShadowFootprint {
 public:
  // sun: world to the sun's clip space (sun_view_projection); casters: points whose convex hull
  // holds every shadow caster (non-empty); margin: in clip units (2 / map size per texel).
  ShadowFootprint(const Eigen::Matrix4d& sun, const std::vector<Eigen::Vector3d>& casters,
                  double margin);

  // False when no point of the convex hull of these points can be in the shadow.
  bool may_shadow(const Eigen::Vector3d* points, size_t count) const;

  // The part of the prism where the shadow can fall that lies between the planes n.p = low
  // and n.p = high (n = plane_normal, unit; low <= high), as 8 world corners (bit 0: x, bit 1:
  // y of the rectangle, bit 2: the low end): every shadowed point of a receiver between those
  // planes is in their convex hull. Where a plane lies sunwards of the casters, the casters'
  // sunward end stands in for it. None when the rays run (nearly) parallel to the planes.
  std::optional<std::array<Eigen::Vector3d, 8>> slab(const Eigen::Vector3d& plane_normal,
                                                     double low, double high) const;

  // The rectangle in the sun's clip space, clipped to the shadow map ([-1, 1]^2).
  const Eigen::AlignedBox2d& rect() const { return rect_; }

 private:
  Eigen::Matrix4d sun_, sun_inverse_;
  Eigen::AlignedBox2d rect_;
  double near_z_ = -1;  // the casters' sunward end, sun clip z
};

}  // namespace sg
