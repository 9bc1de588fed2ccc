// Picking a link with the mouse (render/link_pick.h), in plain geometry: the ray through a
// pixel is the inverse of projecting a point to it, rays enter each kind of shape where they
// should, a ray through the centre of a link hits that link and a ray past the robot nothing.
#include "render/link_pick.h"

#include <gtest/gtest.h>

#include "core/robot/robot_loader.h"
#include "render/posture_image.h"
#include "render/robot_camera.h"
#include "render/shape_bounds.h"

namespace sg {
namespace {

// The path built with += : GCC 12 warns falsely (-Warray-bounds) on a literal + std::string.
const RobotModel& humanoid() {
  static const RobotModel robot = [] {
    std::string path = SG_SOURCE_DIR;
    path += "/assets/robot/humanoid22.urdf";
    return load_robot(path);
  }();
  return robot;
}

CollisionShape shape(CollisionShape::Kind kind, const Eigen::Vector3d& size) {
  CollisionShape s;
  s.kind = kind;
  s.size = size;
  return s;
}

Ray ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& towards) {
  return Ray{origin, (towards - origin).normalized()};
}

double distance_to_ray(const Ray& r, const Eigen::Vector3d& p) {
  return (p - r.at(r.direction.dot(p - r.origin))).norm();
}

TEST(PixelRay, PassesThroughThePointThatProjectsToThePixel) {
  OrbitCamera camera;
  camera.target = Eigen::Vector3d(0.1, -0.2, 0.15);
  camera.yaw_deg = -63;
  camera.pitch_deg = 31;
  camera.distance = 1.4;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.1, -0.2, 0.15), Eigen::Vector3d(0.3, 0, 0.4),
                                   Eigen::Vector3d(-0.2, -0.5, 0.0)}) {
    const auto pixel = project_to_pixel(camera, 640, 360, p);
    ASSERT_TRUE(pixel);
    const Ray r = pixel_ray(camera, 640, 360, *pixel);
    EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
    EXPECT_LT((r.origin - camera.eye()).norm(), 1e-12);
    EXPECT_LT(distance_to_ray(r, p), 1e-9);
    EXPECT_GT(r.direction.dot(p - r.origin), 0);  // ahead of the eye
  }
}

TEST(RayEntersShape, BoxSphereAndCappedCylinder) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(1, 2, 3);
  pose.linear() = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // A box 0.2 x 0.4 x 0.6, turned a quarter about z: its local y (0.4) now lies along world x.
  const CollisionShape box = shape(CollisionShape::Kind::Box, {0.2, 0.4, 0.6});
  const auto t = ray_enters_shape(ray({0, 2, 3}, {1, 2, 3}), box, pose);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 1 - 0.2, 1e-12);
  EXPECT_FALSE(ray_enters_shape(ray({0, 2.3, 3}, {1, 2.3, 3}), box, pose));  // beside it
  EXPECT_FALSE(ray_enters_shape(ray({0, 2, 3}, {-1, 2, 3}), box, pose));     // behind the ray
  EXPECT_EQ(ray_enters_shape(ray({1, 2, 3}, {5, 2, 3}), box, pose), 0.0);    // starts inside

  const CollisionShape ball = shape(CollisionShape::Kind::Sphere, {0.25, 0, 0});
  const auto ts = ray_enters_shape(ray({1, 2, 0}, {1, 2, 3}), ball, pose);
  ASSERT_TRUE(ts);
  EXPECT_NEAR(*ts, 3 - 0.25, 1e-12);
  EXPECT_FALSE(ray_enters_shape(ray({1.3, 2, 0}, {1.3, 2, 3}), ball, pose));

  // A cylinder of radius 0.1 and length 0.5 along z: through its cap from below, through its
  // side from -x, and past its end.
  const CollisionShape can = shape(CollisionShape::Kind::Cylinder, {0.1, 0, 0.5});
  const auto cap = ray_enters_shape(ray({1.05, 2, 0}, {1.05, 2, 3}), can, pose);
  ASSERT_TRUE(cap);
  EXPECT_NEAR(*cap, 3 - 0.25, 1e-12);
  const auto side = ray_enters_shape(ray({0, 2, 3.2}, {1, 2, 3.2}), can, pose);
  ASSERT_TRUE(side);
  EXPECT_NEAR(*side, 1 - 0.1, 1e-12);
  EXPECT_FALSE(ray_enters_shape(ray({0, 2, 3.3}, {1, 2, 3.3}), can, pose));
  EXPECT_FALSE(ray_enters_shape(ray({1.12, 2, 0}, {1.12, 2, 3}), can, pose));  // outside, along z
}

struct Standing {
  std::vector<Eigen::Isometry3d> poses = grounded_posture(
      humanoid(), Eigen::VectorXd::Zero(static_cast<Eigen::Index>(humanoid().joints.size())),
      Eigen::Vector3d::Zero());
  Eigen::Vector3d centre(const char* link) const {
    const int l = humanoid().link_index(link);
    const RobotLink& rl = humanoid().links[static_cast<std::size_t>(l)];
    return shape_world_pose(rl.shapes.front(), poses[static_cast<std::size_t>(l)]).translation();
  }
};

// From outside the robot, along directions where nothing else is in the way: the head from
// above, the left forearm from the robot's left, the right foot from below, the torso from
// ahead (the arms hang beside it).
TEST(PickLink, ARayThroughTheCentreOfALinkHitsThatLink) {
  const Standing s;
  const struct {
    const char* link;
    Eigen::Vector3d from;  // offset from the centre
  } cases[] = {{"head", {0, 0, 1}},
               {"l_forearm", {0, 1, 0}},
               {"r_foot", {0, 0, -1}},
               {"torso", {1, 0, 0.05}},
               {"l_thigh", {1, 0.02, 0}}};
  for (const auto& c : cases) {
    const Eigen::Vector3d centre = s.centre(c.link);
    const auto hit = pick_link(humanoid(), s.poses, ray(centre + c.from, centre));
    ASSERT_TRUE(hit) << c.link;
    EXPECT_EQ(humanoid().links[static_cast<std::size_t>(hit->link)].name, c.link);
    EXPECT_EQ(hit->shape, 0) << c.link;
    EXPECT_LT(hit->distance, c.from.norm()) << c.link;
    EXPECT_LT(distance_to_ray(ray(centre + c.from, centre), hit->point), 1e-9) << c.link;
  }
}

TEST(PickLink, ThroughTheCameraTheHeadIsHitAndTheCornerIsEmpty) {
  const Standing s;
  const int w = 400, h = 300;
  const OrbitCamera camera = camera_on_robot(CameraPreset::Front, humanoid(), s.poses,
                                             robot_box_center(humanoid(), s.poses), w, h);
  const auto head = project_to_pixel(camera, w, h, s.centre("head"));
  ASSERT_TRUE(head);
  const auto hit = pick_link(humanoid(), s.poses, pixel_ray(camera, w, h, *head));
  ASSERT_TRUE(hit);
  EXPECT_EQ(humanoid().links[static_cast<std::size_t>(hit->link)].name, "head");
  // The picture's corners show the ground and the sky beside the robot.
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(2, 2), Eigen::Vector2d(w - 2, h - 2)})
    EXPECT_FALSE(pick_link(humanoid(), s.poses, pixel_ray(camera, w, h, corner)));
  // A ray that passes beside the robot, well clear of it, hits nothing.
  EXPECT_FALSE(pick_link(humanoid(), s.poses,
                         ray(Eigen::Vector3d(1, 0.5, 0.2), Eigen::Vector3d(-1, 0.5, 0.2))));
}

}  // namespace
}  // namespace sg
