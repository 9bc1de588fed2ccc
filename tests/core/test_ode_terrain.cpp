// The terrain's broad phase (OdeTerrain) finds the same surface as ODE's own space holding the
// same geoms: on a grid of points over the whole tile field, a ray cast down hits at the same
// heights with the same normals, and a small tilted box pressed into the surface there gets
// the same contacts.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <algorithm>
#include <string>
#include <tuple>
#include <vector>

#include "core/sim/condition.h"
#include "core/sim/ode_runtime.h"
#include "core/sim/ode_terrain.h"
#include "core/sim/terrain.h"

namespace sg {
namespace {

// Position, normal and depth: a contact as the solver gets it.
using Contact = std::tuple<double, double, double, double, double, double, double>;
using Contacts = std::vector<Contact>;

Contact to_tuple(const dContactGeom& c) {
  return {c.pos[0], c.pos[1], c.pos[2], c.normal[0], c.normal[1], c.normal[2], c.depth};
}

void set_rotation(dGeomID g, const Eigen::Matrix3d& m) {
  dMatrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0;
  }
  dGeomSetRotation(g, r);
}

// The reference: ODE's hash space holding the terrain's geoms, as the simulation held them
// before OdeTerrain.
struct SpaceTerrain {
  dSpaceID space = dHashSpaceCreate(nullptr);
  explicit SpaceTerrain(const Terrain& t) {
    dHashSpaceSetLevels(space, -3, 2);
    const Eigen::Vector3d& n = t.plane_normal;
    dCreatePlane(space, n.x(), n.y(), n.z(), 0);
    for (const TerrainBox& b : t.tiles) {
      dGeomID g = dCreateBox(space, b.size.x(), b.size.y(), b.size.z());
      dGeomSetPosition(g, b.center.x(), b.center.y(), b.center.z());
      set_rotation(g, b.rotation);
    }
  }
  ~SpaceTerrain() { dSpaceDestroy(space); }  // and its geoms
  SpaceTerrain(const SpaceTerrain&) = delete;
  SpaceTerrain& operator=(const SpaceTerrain&) = delete;
};

constexpr int kMaxPerPair = 4;  // as the simulation asks

void add_contacts(dGeomID a, dGeomID b, Contacts& out) {
  dContactGeom c[kMaxPerPair];
  const int n = dCollide(a, b, kMaxPerPair, c, sizeof(dContactGeom));
  for (int i = 0; i < n; ++i) out.push_back(to_tuple(c[i]));
}

Contacts space_contacts(SpaceTerrain& ref, dGeomID probe) {
  Contacts out;
  dSpaceCollide2(
      probe, reinterpret_cast<dGeomID>(ref.space), &out,
      [](void* data, dGeomID a, dGeomID b) { add_contacts(a, b, *static_cast<Contacts*>(data)); });
  std::sort(out.begin(), out.end());
  return out;
}

Contacts grid_contacts(OdeTerrain& ground, dGeomID probe) {
  Contacts out;
  dReal aabb[6];
  dGeomGetAABB(probe, aabb);
  ground.for_each_near(aabb, [&](dGeomID e) { add_contacts(probe, e, out); });
  std::sort(out.begin(), out.end());
  return out;
}

struct SurfaceComparison {
  int points = 0;
  int points_on_tiles = 0;  // the highest hit is above the floor plane
  int box_contacts = 0;
};

// Rays and boxes on a 10 cm grid over the field and a margin around it.
SurfaceComparison compare_surfaces(const std::string& condition) {
  ensure_ode_ready_for_this_thread();
  const Terrain terrain = make_terrain(Condition::parse(condition), 1);
  SpaceTerrain reference(terrain);
  OdeTerrain ground;
  ground.build(terrain);
  EXPECT_EQ(ground.tile_count(), terrain.tiles.size());

  SurfaceComparison result;
  const Eigen::Vector3d up = terrain.plane_normal;
  dGeomID ray = dCreateRay(nullptr, 4.0);
  dGeomID box = dCreateBox(nullptr, 0.04, 0.03, 0.02);
  // Tilted like a hand or a knee meeting the ground.
  set_rotation(box, (Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix());
  for (double x = -2.0; x <= 30.8; x += 0.1) {
    for (double y = -3.6; y <= 3.6; y += 0.1) {
      // Down along the plane's normal from 2 m above the plane (it passes through the origin).
      const Eigen::Vector3d on_plane =
          Eigen::Vector3d(x, y, 0) - up.dot(Eigen::Vector3d(x, y, 0)) * up;
      const Eigen::Vector3d from = on_plane + 2.0 * up;
      dGeomRaySet(ray, from.x(), from.y(), from.z(), -up.x(), -up.y(), -up.z());
      const Contacts expected = space_contacts(reference, ray);
      const Contacts got = grid_contacts(ground, ray);
      EXPECT_EQ(got, expected) << condition << ": ray at x=" << x << " y=" << y;
      ++result.points;
      double top = 1e9;  // the shortest distance along the ray: the surface's height here
      for (const Contact& c : got) top = std::min(top, std::get<6>(c));
      if (top < 2.0 - 1e-6) ++result.points_on_tiles;

      // A box pressed 5 mm into the surface the ray found.
      const Eigen::Vector3d at = from - (top - 0.005) * up;
      dGeomSetPosition(box, at.x(), at.y(), at.z());
      const Contacts box_expected = space_contacts(reference, box);
      EXPECT_EQ(grid_contacts(ground, box), box_expected)
          << condition << ": box at x=" << x << " y=" << y;
      result.box_contacts += static_cast<int>(box_expected.size());
    }
  }
  dGeomDestroy(box);
  dGeomDestroy(ray);
  return result;
}

TEST(OdeTerrain, RoughTerrainIsTheSameSurfaceAsInAnOdeSpace) {
  const SurfaceComparison c = compare_surfaces("rough:3");
  // Not vacuous: most of the field is tiles, and the boxes touch it.
  EXPECT_GT(c.points, 20000);
  EXPECT_GT(c.points_on_tiles, c.points / 2);
  EXPECT_GT(c.box_contacts, c.points);
}

TEST(OdeTerrain, RoughTerrainOnASlopeIsTheSameSurfaceAsInAnOdeSpace) {
  const SurfaceComparison c = compare_surfaces("rough:5,slope=10");
  EXPECT_GT(c.points_on_tiles, c.points / 2);
}

TEST(OdeTerrain, FlatGroundIsThePlaneAlone) {
  const SurfaceComparison c = compare_surfaces("flat");
  EXPECT_EQ(c.points_on_tiles, 0);
  EXPECT_GT(c.box_contacts, 0);
}

TEST(OdeTerrain, AGeomFarFromTheFieldMeetsOnlyThePlane) {
  ensure_ode_ready_for_this_thread();
  OdeTerrain ground;
  ground.build(make_terrain(Condition::parse("rough:3"), 1));
  const dReal far[6] = {100, 100.1, 0, 0.1, 0, 0.1};
  std::vector<dGeomID> seen;
  ground.for_each_near(far, [&](dGeomID g) { seen.push_back(g); });
  EXPECT_EQ(seen, std::vector<dGeomID>{ground.plane()});
  // One spanning the whole field meets every tile once, in the terrain's order.
  const dReal all[6] = {-10, 40, -10, 10, -1, 1};
  seen.clear();
  ground.for_each_near(all, [&](dGeomID g) { seen.push_back(g); });
  ASSERT_EQ(seen.size(), ground.tile_count() + 1);
  for (size_t i = 0; i < ground.tile_count(); ++i) EXPECT_EQ(seen[i + 1], ground.tile(i));
}

}  // namespace
}  // namespace sg
