// What one frame of a Scene shows, kept by value: the scene, the camera and the frame's size.
// Two equal ScenePictures draw the same pixels (the renderer reads nothing else, scene.h), so
// a view whose picture has not changed need not be drawn again: the desktop app's viewport
// is still most of the time (an editor pose, a paused or finished simulation), and on
// llvmpipe a frame of the robot is a third of the UI's frame (docs/app.md).
#pragma once

#include <optional>
#include <vector>

#include "render/camera.h"
#include "render/scene.h"

namespace sg {

class ScenePicture {
 public:
  ScenePicture(const Scene& scene, const OrbitCamera& camera, int width, int height);

  // Whether drawing this scene would give this picture: every field equal, compared exactly
  // (a pose that moved by one ulp is a new picture), the ground by value. The robot is
  // compared by address: the caller keeps it alive while it keeps its picture, so that the
  // address cannot be taken by another model. Compares in place, copying nothing.
  bool shows(const Scene& scene, const OrbitCamera& camera, int width, int height) const;

 private:
  Scene scene_;  // with terrain pointing nowhere: terrain_ holds its copy
  std::optional<Terrain>
      terrain_;  // the ground, by value (a new simulation's may reuse an address)
  OrbitCamera camera_;
  int width_, height_;
};

}  // namespace sg
