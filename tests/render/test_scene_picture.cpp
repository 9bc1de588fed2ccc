// A ScenePicture tells a scene that would draw the same pixels from one that would not: every
// field the renderer reads counts, and the ground is compared by value, since a new
// simulation's terrain may be built where the old one was.
#include "render/scene_picture.h"

#include <gtest/gtest.h>

namespace sg {
namespace {

Scene two_links_on(const Terrain* ground) {
  Scene s;
  s.link_poses = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  s.link_poses[1].translate(Eigen::Vector3d(0, 0, 0.1));
  s.terrain = ground;
  s.com_trail = {Eigen::Vector3d(0, 0, 0.2)};
  return s;
}

TEST(ScenePicture, AnyChangeTheRendererWouldShowIsANewPicture) {
  Terrain ground;
  ground.tiles.push_back(
      {Eigen::Vector3d(1, 0, -0.07), Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.7, 0.7, 0.14)});
  const Scene scene = two_links_on(&ground);
  const OrbitCamera camera;
  const ScenePicture picture(scene, camera, 640, 480);
  EXPECT_TRUE(picture.shows(scene, camera, 640, 480));

  EXPECT_FALSE(picture.shows(scene, camera, 641, 480));  // the size
  OrbitCamera turned = camera;
  turned.yaw_deg += 1e-9;
  EXPECT_FALSE(picture.shows(scene, turned, 640, 480));

  Scene moved = scene;
  moved.link_poses[1].translate(Eigen::Vector3d(1e-12, 0, 0));
  EXPECT_FALSE(picture.shows(moved, camera, 640, 480));
  Scene coloured = scene;
  coloured.shape_colors = {{1, 0, 0}};
  EXPECT_FALSE(picture.shows(coloured, camera, 640, 480));
  Scene trail = scene;
  trail.com_trail.push_back(Eigen::Vector3d(0.01, 0, 0.2));
  EXPECT_FALSE(picture.shows(trail, camera, 640, 480));
  Scene no_shadow = scene;
  no_shadow.draw_shadow = false;
  EXPECT_FALSE(picture.shows(no_shadow, camera, 640, 480));
  Scene ghosted = scene;
  ghosted.ghosts.push_back({scene.link_poses, {0.2, 0.4, 1.0}, 0.35f});
  EXPECT_FALSE(picture.shows(ghosted, camera, 640, 480));
  const ScenePicture ghost_picture(ghosted, camera, 640, 480);
  EXPECT_TRUE(ghost_picture.shows(ghosted, camera, 640, 480));
  Scene fainter = ghosted;
  fainter.ghosts[0].alpha = 0.3f;
  EXPECT_FALSE(ghost_picture.shows(fainter, camera, 640, 480));
  Scene ghost_moved = ghosted;
  ghost_moved.ghosts[0].link_poses[0].translate(Eigen::Vector3d(0, 1e-12, 0));
  EXPECT_FALSE(ghost_picture.shows(ghost_moved, camera, 640, 480));
  Scene no_ground = scene;
  no_ground.terrain = nullptr;
  EXPECT_FALSE(picture.shows(no_ground, camera, 640, 480));

  // The same terrain object, changed in place: another ground at the same address.
  ground.tiles[0].center.z() -= 0.01;
  EXPECT_FALSE(picture.shows(scene, camera, 640, 480));
  // A copy of the first ground elsewhere is the same picture.
  Terrain copy = ground;
  copy.tiles[0].center.z() += 0.01;
  EXPECT_TRUE(picture.shows(two_links_on(&copy), camera, 640, 480));
}

}  // namespace
}  // namespace sg
