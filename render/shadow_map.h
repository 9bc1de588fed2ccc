// Shadows of the robot from the sun: its depth seen along the sun's direction, rendered into a
// depth texture that the lit shader compares against (sampler2DShadow, filtered). Covers a
// sphere around the robot only — nothing else casts shadows — so the texels stay small (about
// half a millimetre at 1024 texels) whatever the terrain. Needs a current context with GL loaded
// for its life.
#pragma once

#include <Eigen/Geometry>

namespace sg {

// World to the sun's clip space for a sphere (centre, radius) of casters: an orthographic view
// along -to_sun that holds the sphere, with depth reaching far enough past it for receivers
// (the ground below). Receivers deeper than the far plane are treated as lit.
Eigen::Matrix4d sun_view_projection(const Eigen::Vector3d& to_sun, const Eigen::Vector3d& center,
                                    double radius);

class ShadowMap {
 public:
  explicit ShadowMap(int size = 1024);
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  // Binds the depth target, clears it and sets the viewport; draw the casters after this.
  void begin_casters() const;
  // Binds the depth texture to texture unit `unit` for the lit pass.
  void bind_texture(int unit) const;
  int size() const { return size_; }

 private:
  unsigned framebuffer_ = 0, depth_texture_ = 0;
  int size_ = 0;
};

}  // namespace sg
