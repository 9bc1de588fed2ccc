#include "render/scene_picture.h"

#include <algorithm>

namespace sg {

namespace {

bool same(const Rgb& a, const Rgb& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

bool same(const TerrainBox& a, const TerrainBox& b) {
  return a.center == b.center && a.rotation == b.rotation && a.size == b.size;
}

bool same(const Terrain& a, const Terrain& b) {
  return a.plane_normal == b.plane_normal && a.slope_rad == b.slope_rad && a.seed == b.seed &&
         std::equal(a.tiles.begin(), a.tiles.end(), b.tiles.begin(), b.tiles.end(),
                    [](const TerrainBox& x, const TerrainBox& y) { return same(x, y); }) &&
         std::equal(a.obstacles.begin(), a.obstacles.end(), b.obstacles.begin(), b.obstacles.end(),
                    [](const TerrainBox& x, const TerrainBox& y) { return same(x, y); });
}

bool same(const OrbitCamera& a, const OrbitCamera& b) {
  return a.target == b.target && a.yaw_deg == b.yaw_deg && a.pitch_deg == b.pitch_deg &&
         a.distance == b.distance && a.fov_y_deg == b.fov_y_deg;
}

}  // namespace

ScenePicture::ScenePicture(const Scene& scene, const OrbitCamera& camera, int width, int height)
    : scene_(scene), camera_(camera), width_(width), height_(height) {
  if (scene.terrain) terrain_ = *scene.terrain;
  scene_.terrain = nullptr;
}

bool ScenePicture::shows(const Scene& b, const OrbitCamera& camera, int width, int height) const {
  const Scene& a = scene_;
  if (width_ != width || height_ != height || !same(camera_, camera)) return false;
  if (a.robot != b.robot || a.draw_ground_plane != b.draw_ground_plane ||
      a.draw_grid != b.draw_grid || a.grid_spacing != b.grid_spacing ||
      a.draw_shadow != b.draw_shadow || !same(a.trail_color, b.trail_color) ||
      a.background != b.background)
    return false;
  if (terrain_.has_value() != (b.terrain != nullptr) || (terrain_ && !same(*terrain_, *b.terrain)))
    return false;
  const auto same_pose = [](const Eigen::Isometry3d& x, const Eigen::Isometry3d& y) {
    return x.matrix() == y.matrix();
  };
  const auto same_colour = [](const Rgb& x, const Rgb& y) { return same(x, y); };
  const auto same_ghost = [&](const GhostPosture& x, const GhostPosture& y) {
    return same(x.color, y.color) && x.alpha == y.alpha &&
           std::equal(x.link_poses.begin(), x.link_poses.end(), y.link_poses.begin(),
                      y.link_poses.end(), same_pose);
  };
  return std::equal(a.link_poses.begin(), a.link_poses.end(), b.link_poses.begin(),
                    b.link_poses.end(), same_pose) &&
         std::equal(a.shape_colors.begin(), a.shape_colors.end(), b.shape_colors.begin(),
                    b.shape_colors.end(), same_colour) &&
         std::equal(a.ghosts.begin(), a.ghosts.end(), b.ghosts.begin(), b.ghosts.end(),
                    same_ghost) &&
         a.com_trail == b.com_trail;
}

}  // namespace sg
