// Where the renderer spends the shadow lookups (shadow_footprint.h, screen_rect.h) and the tiles
// it uploads once (tile_mesh.h): plain math, no GL. A receiver outside the footprint must really
// be unreachable by the shadow, the slab must hold every shadowed point between the receivers'
// heights, and the scissor rectangles must split the viewport into pieces that cover it exactly
// once.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/camera.h"
#include "render/robot_renderer.h"
#include "render/screen_rect.h"
#include "render/shadow_footprint.h"
#include "render/shadow_map.h"
#include "render/tile_mesh.h"

namespace sg {
namespace {

// A 10 cm cube of casters 30 cm above the origin, lit by the renderer's sun.
struct Casters {
  std::vector<Eigen::Vector3d> points;
  Eigen::Matrix4d sun;
  Casters() {
    for (int k = 0; k < 8; ++k)
      points.emplace_back((k & 1) ? 0.05 : -0.05, (k & 2) ? 0.05 : -0.05, (k & 4) ? 0.35 : 0.25);
    sun = sun_view_projection(sun_direction(), Eigen::Vector3d(0, 0, 0.3), 0.2);
  }
};

TEST(ShadowFootprint, ReachesTheGroundBelowTheCastersAlongTheSunOnly) {
  const Casters c;
  const ShadowFootprint footprint(c.sun, c.points, 0.01);
  // Where the sun's ray through the cube's centre meets the ground, and well beside it.
  const Eigen::Vector3d d = sun_direction();
  const Eigen::Vector3d shadow = Eigen::Vector3d(0, 0, 0.3) - (0.3 / d.z()) * d;
  EXPECT_TRUE(footprint.may_shadow(&shadow, 1));
  const Eigen::Vector3d beside = shadow + Eigen::Vector3d(0.5, 0.5, 0);
  EXPECT_FALSE(footprint.may_shadow(&beside, 1));
  // A box reaching from beside into the shadow may be shadowed.
  const Eigen::Vector3d box[2] = {beside, shadow};
  EXPECT_TRUE(footprint.may_shadow(box, 2));
}

TEST(ShadowFootprint, SlabHoldsTheShadowBetweenTheReceiversHeights) {
  const Casters c;
  const ShadowFootprint footprint(c.sun, c.points, 0.01);
  const auto slab = footprint.slab(Eigen::Vector3d::UnitZ(), -0.05, 0.02);
  ASSERT_TRUE(slab.has_value());
  for (int k = 0; k < 4; ++k) EXPECT_NEAR((*slab)[static_cast<size_t>(k)].z(), 0.02, 1e-9);
  for (int k = 4; k < 8; ++k) EXPECT_NEAR((*slab)[static_cast<size_t>(k)].z(), -0.05, 1e-9);
  // The low end is the high end moved along the sun's rays, away from the sun.
  const Eigen::Vector3d along = ((*slab)[4] - (*slab)[0]).normalized();
  EXPECT_NEAR(along.dot(-sun_direction()), 1.0, 1e-9);
  // The shadow of the cube's centre on the ground (z = 0) is inside the slab's section there,
  // and a point on the ground beside the shadow is not.
  const Eigen::Vector3d d = sun_direction();
  const Eigen::Vector3d shadow = Eigen::Vector3d(0, 0, 0.3) - (0.3 / d.z()) * d;
  Eigen::AlignedBox3d hull;
  for (const Eigen::Vector3d& p : *slab) hull.extend(p);
  EXPECT_TRUE(hull.contains(shadow));
  EXPECT_FALSE(hull.contains(shadow + Eigen::Vector3d(0.5, 0, 0)));
  // A plane sunwards of the casters: the casters' sunward end stands in for it.
  const auto high = footprint.slab(Eigen::Vector3d::UnitZ(), 0, 5);
  ASSERT_TRUE(high.has_value());
  for (int k = 0; k < 4; ++k) EXPECT_LT((*high)[static_cast<size_t>(k)].z(), 1.0);
  // Parallel to the sun, the rays never reach the planes.
  const Eigen::Vector3d side = sun_direction().cross(Eigen::Vector3d::UnitX()).normalized();
  EXPECT_FALSE(footprint.slab(side, -1, 0).has_value());
}

TEST(ScreenRect, BoundsTheProjectedPointsAndTheRestCoversTheViewportOnce) {
  OrbitCamera camera;
  camera.distance = 2;
  const Eigen::Matrix4d vp = camera.view_projection(640, 480);
  const std::vector<Eigen::Vector3d> points = {{-0.1, -0.1, 0}, {0.1, 0.1, 0.1}};
  const auto rect = screen_rect(points, vp, 640, 480);
  ASSERT_TRUE(rect.has_value());
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector4d c = vp * p.homogeneous();
    const double x = (0.5 * c.x() / c.w() + 0.5) * 640, y = (0.5 * c.y() / c.w() + 0.5) * 480;
    EXPECT_GE(x, rect->x);
    EXPECT_LE(x, rect->x + rect->width);
    EXPECT_GE(y, rect->y);
    EXPECT_LE(y, rect->y + rect->height);
  }
  std::vector<int> covered(640 * 480, 0);
  std::vector<PixelRect> all = rects_around(*rect, 640, 480);
  all.push_back(*rect);
  for (const PixelRect& r : all)
    for (int y = r.y; y < r.y + r.height; ++y)
      for (int x = r.x; x < r.x + r.width; ++x) ++covered[static_cast<size_t>(y * 640 + x)];
  EXPECT_EQ(std::count(covered.begin(), covered.end(), 1), 640 * 480);
  // Behind the eye: no bound.
  EXPECT_FALSE(screen_rect({camera.eye() + (camera.eye() - camera.target)}, vp, 640, 480));
}

TEST(TileMesh, OneShadedBoxPerTileInWorldCoordinates) {
  TerrainBox a, b;
  a.center = Eigen::Vector3d(1, 2, 0.05);
  a.size = Eigen::Vector3d(0.7, 0.7, 0.1);
  b = a;
  b.center.x() += 0.5;
  b.rotation = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const TileMesh mesh = make_tile_mesh({a, b});
  ASSERT_EQ(mesh.vertices.size(), 2u * TileMesh::kVerticesPerTile * TileMesh::kFloatsPerVertex);
  ASSERT_EQ(mesh.corners.size(), 2u);
  for (int v = 0; v < TileMesh::kVerticesPerTile; ++v) {
    const float* p = &mesh.vertices[static_cast<size_t>(v) * TileMesh::kFloatsPerVertex];
    EXPECT_NEAR(std::abs(p[0] - 1), 0.35, 1e-6);  // the first tile's faces at +-size/2
    EXPECT_NEAR(Eigen::Vector3f(p[3], p[4], p[5]).norm(), 1, 1e-6);
    EXPECT_FLOAT_EQ(p[6], static_cast<float>(tile_color(0).r));
  }
  EXPECT_NE(tile_color(0).r, tile_color(1).r);
  EXPECT_NEAR((mesh.corners[1][7] - b.center).norm(), 0.5 * b.size.norm(), 1e-12);
}

}  // namespace
}  // namespace sg
