// The renderer's plain math, without GL: unit meshes wind outward, the camera projects and
// frames correctly, shapes stand on the ground at their lowest point, shadows land on the
// plane, and shape colours follow links and FSR forces.
#include <gtest/gtest.h>

#include <cmath>

#include "core/robot/kinematics.h"
#include "core/robot/robot_loader.h"
#include "render/camera.h"
#include "render/mesh_data.h"
#include "render/scene_colors.h"
#include "render/shape_bounds.h"
#include "render/terrain_geometry.h"

namespace sg {
namespace {

const RobotModel& humanoid() {
  static const RobotModel robot =
      load_robot(std::string(SG_SOURCE_DIR) + "/assets/robot/humanoid22.urdf");
  return robot;
}

Eigen::Vector3d vertex(const MeshData& m, std::uint32_t i) {
  const float* v = &m.vertices[i * MeshData::kFloatsPerVertex];
  return Eigen::Vector3d(v[0], v[1], v[2]);
}
Eigen::Vector3d normal(const MeshData& m, std::uint32_t i) {
  const float* v = &m.vertices[i * MeshData::kFloatsPerVertex + 3];
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// Every triangle of a convex mesh around the origin faces away from it, counter-clockwise
// seen from outside, and agrees with its vertex normals.
void expect_outward_winding(const MeshData& m, const char* name) {
  ASSERT_EQ(m.indices.size() % 3, 0u) << name;
  ASSERT_FALSE(m.indices.empty()) << name;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const auto a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const Eigen::Vector3d face = (vertex(m, b) - vertex(m, a)).cross(vertex(m, c) - vertex(m, a));
    ASSERT_GT(face.norm(), 1e-9) << name << ": degenerate triangle " << t / 3;
    const Eigen::Vector3d centroid = (vertex(m, a) + vertex(m, b) + vertex(m, c)) / 3;
    EXPECT_GT(face.dot(centroid), 0) << name << ": triangle " << t / 3 << " faces inwards";
    for (auto i : {a, b, c})
      EXPECT_GT(face.dot(normal(m, i)), 0) << name << ": normal against triangle " << t / 3;
  }
}

TEST(UnitMeshes, WindOutward) {
  expect_outward_winding(make_unit_box(), "box");
  expect_outward_winding(make_unit_sphere(), "sphere");
  expect_outward_winding(make_unit_cylinder(), "cylinder");
  expect_outward_winding(make_unit_cone(), "cone");
}

// A mesh file's triangle, drawn from both sides whatever its winding: twice, each copy wound
// counter-clockwise around its own normal; a degenerate triangle is dropped.
TEST(UnitMeshes, AMeshFilesTrianglesAreDrawnTwoSided) {
  TriangleMesh tri;
  tri.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  tri.triangles = {{0, 1, 2}, {0, 1, 3}};  // the second is a line
  const MeshData m = make_two_sided_mesh(tri);
  ASSERT_EQ(m.vertex_count(), 6);
  ASSERT_EQ(m.indices.size(), 6u);
  EXPECT_NEAR(normal(m, 0).z(), 1.0, 1e-9);
  EXPECT_NEAR(normal(m, 3).z(), -1.0, 1e-9);
  for (size_t t = 0; t < 6; t += 3) {
    const auto a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const Eigen::Vector3d face = (vertex(m, b) - vertex(m, a)).cross(vertex(m, c) - vertex(m, a));
    EXPECT_GT(face.dot(normal(m, a)), 0) << "triangle " << t / 3;
  }
}

TEST(UnitMeshes, HaveUnitSize) {
  for (const MeshData& m : {make_unit_box(), make_unit_cylinder(), make_unit_cone()}) {
    double max_z = 0;
    for (int i = 0; i < m.vertex_count(); ++i) max_z = std::max(max_z, vertex(m, i).z());
    EXPECT_NEAR(max_z, 0.5, 1e-6);
  }
  const MeshData quad = make_unit_quad();
  const Eigen::Vector3d face = (vertex(quad, quad.indices[1]) - vertex(quad, quad.indices[0]))
                                   .cross(vertex(quad, quad.indices[2]) - vertex(quad, 0));
  EXPECT_GT(face.z(), 0);  // faces up
}

TEST(OrbitCamera, TargetLandsInTheImageCentreAndUpIsUp) {
  OrbitCamera camera = camera_from_preset(CameraPreset::ThreeQuarter);
  camera.target = Eigen::Vector3d(1, 2, 0.3);
  camera.distance = 2;
  const auto centre = project_to_pixel(camera, 640, 480, camera.target);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 320, 1e-6);
  EXPECT_NEAR(centre->y(), 240, 1e-6);
  const auto above = project_to_pixel(camera, 640, 480, camera.target + Eigen::Vector3d(0, 0, 0.1));
  ASSERT_TRUE(above);
  EXPECT_LT(above->y(), 240);
  EXPECT_NEAR((camera.eye() - camera.target).norm(), 2, 1e-9);
}

TEST(OrbitCamera, SideViewShowsTheCrawlDirectionToTheRight) {
  OrbitCamera camera = camera_from_preset(CameraPreset::Side);
  const auto ahead = project_to_pixel(camera, 100, 100, Eigen::Vector3d(0.2, 0, 0));
  ASSERT_TRUE(ahead);
  EXPECT_GT(ahead->x(), 50);
  EXPECT_NEAR(camera.eye().y(), -camera.distance * std::cos(8 * M_PI / 180), 1e-9);
}

TEST(OrbitCamera, PresetsByName) {
  for (const std::string& name : camera_preset_names()) {
    const auto p = camera_preset_from_name(name);
    ASSERT_TRUE(p) << name;
    EXPECT_EQ(camera_preset_name(*p), name);
  }
  EXPECT_FALSE(camera_preset_from_name("fisheye"));
}

TEST(OrbitCamera, FramingKeepsEveryPointInView) {
  const RobotModel& robot = humanoid();
  const auto poses = forward_kinematics(
      robot, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(robot.joints.size())),
      Eigen::Isometry3d::Identity());
  const auto points = shape_corner_points(robot, poses);
  for (CameraPreset preset : {CameraPreset::ThreeQuarter, CameraPreset::Side, CameraPreset::Top}) {
    for (auto [w, h] : {std::pair{320, 240}, std::pair{100, 300}}) {
      OrbitCamera camera = camera_from_preset(preset);
      frame_points(camera, Eigen::Vector3d::Zero(), points, w, h);
      double min_x = w, max_x = 0, min_y = h, max_y = 0;
      for (const auto& p : points) {
        const auto px = project_to_pixel(camera, w, h, p);
        ASSERT_TRUE(px);
        min_x = std::min(min_x, px->x()), max_x = std::max(max_x, px->x());
        min_y = std::min(min_y, px->y()), max_y = std::max(max_y, px->y());
      }
      EXPECT_GE(min_x, 0);
      EXPECT_LE(max_x, w);
      EXPECT_GE(min_y, 0);
      EXPECT_LE(max_y, h);
      // ... and fills much of it along one axis: not framed from far away. (Not all of it:
      // the target is the root link, not the middle of the robot.)
      EXPECT_GT(std::max((max_x - min_x) / w, (max_y - min_y) / h), 0.6);
    }
  }
}

TEST(ShapeBounds, LowestPointOfTurnedShapes) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0, 0, 1);
  pose.linear() = rotation_from_rpy(M_PI / 2, 0, 0);  // local y becomes world z, z becomes -y
  auto shape = [](CollisionShape::Kind kind, Eigen::Vector3d size) {
    CollisionShape s;
    s.kind = kind;
    s.size = size;
    return s;
  };
  const CollisionShape box = shape(CollisionShape::Kind::Box, Eigen::Vector3d(0.1, 0.2, 0.4));
  EXPECT_NEAR(lowest_point_z(box, pose), 1 - 0.1, 1e-12);  // half of local y (0.2)
  const CollisionShape sphere = shape(CollisionShape::Kind::Sphere, Eigen::Vector3d(0.3, 0, 0));
  EXPECT_NEAR(lowest_point_z(sphere, pose), 0.7, 1e-12);
  const CollisionShape cylinder =
      shape(CollisionShape::Kind::Cylinder, Eigen::Vector3d(0.05, 0, 0.4));
  EXPECT_NEAR(lowest_point_z(cylinder, pose), 1 - 0.05, 1e-12);  // lying: radius below
  EXPECT_NEAR(lowest_point_z(cylinder, Eigen::Isometry3d::Identity()), -0.2, 1e-12);  // upright
}

// Where a push arrow's tip goes: the ray from the torso's centre of mass leaves its box.
TEST(ShapeBounds, ARayLeavesTheBoxItStartsInThroughTheNearestFace) {
  RobotLink link{"torso", 1, {}, {}, {}, {}, -1};
  CollisionShape box;
  box.kind = CollisionShape::Kind::Box;
  box.size = Eigen::Vector3d(0.2, 0.1, 0.4);
  link.shapes.push_back(box);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(1, 2, 3);
  pose.linear() = rotation_from_rpy(0, 0, M_PI / 2);  // local x is world y
  const Eigen::Vector3d centre = pose.translation();
  EXPECT_NEAR(exit_distance(link, pose, centre, Eigen::Vector3d::UnitY()), 0.1, 1e-12);
  EXPECT_NEAR(exit_distance(link, pose, centre, -Eigen::Vector3d::UnitX()), 0.05, 1e-12);
  EXPECT_NEAR(exit_distance(link, pose, centre, Eigen::Vector3d::UnitZ()), 0.2, 1e-12);
  const Eigen::Vector3d diagonal = Eigen::Vector3d(1, 1, 0).normalized();  // the y face first
  EXPECT_NEAR(exit_distance(link, pose, centre, diagonal), 0.05 * std::sqrt(2.0), 1e-12);
  // Starting outside every shape: no standoff.
  EXPECT_EQ(exit_distance(link, pose, centre + Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::UnitZ()),
            0.0);
}

TEST(TerrainGeometry, GridLiesOnThePlane) {
  const Eigen::Vector3d n(-std::sin(0.3), 0, std::cos(0.3));  // a slope
  const GridLines grid = make_grid_lines(n, Eigen::Vector3d(1, 0.5, 2), 0.1, 1.0);
  ASSERT_FALSE(grid.minor.empty());
  ASSERT_FALSE(grid.major.empty());
  for (const auto& q : grid.minor) EXPECT_NEAR(n.dot(q), 0.001, 1e-12);
  EXPECT_NEAR(plane_rotation(n).col(0).z(), std::sin(0.3), 1e-12);  // x climbs the slope
}

TEST(TerrainGeometry, RibbonHasTwoPointsPerTrailPoint) {
  const std::vector<Eigen::Vector3d> trail = {{0, 0, 0.1}, {0.1, 0, 0.1}, {0.2, 0.05, 0.1}};
  const auto strip = ribbon_strip(trail, Eigen::Vector3d(0, -2, 1), 0.01);
  ASSERT_EQ(strip.size(), 6u);
  EXPECT_NEAR((strip[0] - strip[1]).norm(), 0.01, 1e-12);
  EXPECT_TRUE(ribbon_strip({trail[0]}, Eigen::Vector3d::Zero(), 0.01).empty());
}

TEST(SceneColors, OneColourPerShapeAndLimbsDiffer) {
  const RobotModel& robot = humanoid();
  const auto colors = link_colors(robot);
  ASSERT_EQ(static_cast<int>(colors.size()), robot.fsr_count());
  // The two forearms are different limbs, so different colours.
  const auto names = robot.fsr_names();
  int left = -1, right = -1;
  for (int i = 0; i < static_cast<int>(names.size()); ++i) {
    if (names[i].find("l_forearm") == 0 && left < 0) left = i;
    if (names[i].find("r_forearm") == 0 && right < 0) right = i;
  }
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  const Rgb a = colors[left], b = colors[right];
  EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 0.1);
}

TEST(SceneColors, LoadedShapesAreRedder) {
  const Rgb unloaded = fsr_force_color(0, 10), half = fsr_force_color(5, 10),
            full = fsr_force_color(50, 10);
  auto redness = [](const Rgb& c) { return c.r - 0.5 * (c.g + c.b); };
  EXPECT_NEAR(redness(unloaded), 0, 0.05);  // grey
  EXPECT_GT(redness(half), redness(unloaded) + 0.2);
  EXPECT_GT(redness(full), redness(half) + 0.2);
  EXPECT_EQ(redness(full), redness(fsr_force_color(10, 10)));  // saturates at max_force
  const RobotModel& robot = humanoid();
  EXPECT_THROW(fsr_force_colors(robot, Eigen::VectorXd::Zero(2), 10), std::invalid_argument);
}

}  // namespace
}  // namespace sg
