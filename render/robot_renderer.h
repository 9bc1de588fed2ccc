// Draws a Scene (scene.h) — robot, terrain, grid, the robot's shadow, centre-of-mass trail — with
// OpenGL 3.3 core into the framebuffer that is bound when draw() is called, at the given size. It
// knows nothing of the platform: the offscreen context (snapshot, figures, tests) and the desktop
// app's window use it alike. It draws into its own multisampled target first and then copies
// the frame over the bound framebuffer's (0, 0, width, height); without multisampling, into
// the bound framebuffer directly when that has a depth buffer of 24 bits or more (the copy is a
// sixth of a frame on llvmpipe).
#pragma once

#include <memory>

#include "render/camera.h"
#include "render/scene.h"

namespace sg {

struct RendererOptions {
  // Multisampling, clamped to what the driver offers; 0 = none. Off by default: on llvmpipe
  // 4x costs two to four times the frame (docs/rendering.md). Still images (snapshot,
  // thumbnails) ask for kStillImageSamples; on a GPU it is nearly free.
  int msaa_samples = 0;
  int shadow_map_size = 1024;  // texels a side, over a sphere around the robot
  // Shadow-map lookups per shaded fragment, each a 2x2 percentage-closer filter: 1, or 4 spread
  // 0.75 texel apart for a softer edge. One by default: on llvmpipe the four lookups were a
  // sixth of the interactive frame (docs/rendering.md); still images ask for four.
  int shadow_taps = 1;
};

inline constexpr int kStillImageSamples = 4;
inline constexpr int kStillImageShadowTaps = 4;

// What snapshot, the posture thumbnails and the figures draw with: time does not matter there,
// the picture does.
inline RendererOptions still_image_options() {
  RendererOptions options;
  options.msaa_samples = kStillImageSamples;
  options.shadow_taps = kStillImageShadowTaps;
  return options;
}

class RobotRenderer {
 public:
  // Compiles the shaders and uploads the unit meshes: a context must be current with GL
  // loaded (GlContext::make_current) now and whenever the renderer is used or destroyed.
  explicit RobotRenderer(const RendererOptions& options = {});
  ~RobotRenderer();
  RobotRenderer(const RobotRenderer&) = delete;
  RobotRenderer& operator=(const RobotRenderer&) = delete;

  void draw(const Scene& scene, const OrbitCamera& camera, int width, int height);
  int msaa_samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The direction towards the renderer's sun (world, unit): the shadow falls the other way.
Eigen::Vector3d sun_direction();

}  // namespace sg
