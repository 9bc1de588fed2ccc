// Condition specs and the paper's rough-terrain recipe.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/sim/condition.h"
#include "core/sim/terrain.h"
#include "keyframes/io/input_error.h"

namespace sg {
namespace {

TEST(Condition, ParsesEachKeyAndCombinations) {
  EXPECT_EQ(Condition::parse("flat"), Condition{});
  const Condition c = Condition::parse("friction=0.3, slope=10,mass=0.5,rough:42,noise");
  EXPECT_DOUBLE_EQ(c.friction_scale, 0.3);
  EXPECT_DOUBLE_EQ(c.slope_deg, 10);
  EXPECT_DOUBLE_EQ(c.mass_scale, 0.5);
  EXPECT_TRUE(c.rough);
  EXPECT_EQ(c.rough_seed, 42u);
  EXPECT_TRUE(c.servo_noise);
  EXPECT_EQ(c.to_string(), "friction=0.3,mass=0.5,slope=10,rough:42,noise");
  EXPECT_EQ(Condition::parse(c.to_string()), c);
  EXPECT_FALSE(Condition::parse("rough").rough_seed.has_value());
}

void expect_bad(const std::string& spec, const std::string& reason) {
  try {
    Condition::parse(spec);
    FAIL() << spec;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--condition");
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
}

TEST(Condition, RejectsBadSpecs) {
  expect_bad("frction=0.1", "unknown condition 'frction'");
  expect_bad("friction", "needs a value");
  expect_bad("friction=abc", "needs a number");
  expect_bad("friction=0", "must be in (0, 10]");
  expect_bad("mass=-1", "must be in (0, 10]");
  expect_bad("slope=80", "within [-45, 45]");
  expect_bad("rough:x", "seed must be a non-negative integer");
  expect_bad("flat=1", "takes no value");
  expect_bad("", "empty");
  expect_bad("flat,,slope=3", "empty item");
  expect_bad("friction=nan", "needs a number");
}

// sensor_noise=S (issue 16, item 3): S times the stated sigmas, quantised encoders; combinable
// with the others; its canonical text parses back to the same number.
TEST(Condition, ParsesSensorNoise) {
  EXPECT_FALSE(Condition::parse("flat").sensor_noise.has_value());
  const Condition c = Condition::parse("slope=20, sensor_noise=0.25");
  ASSERT_TRUE(c.sensor_noise.has_value());
  EXPECT_EQ(*c.sensor_noise, 0.25);
  EXPECT_DOUBLE_EQ(c.slope_deg, 20);
  EXPECT_EQ(c.to_string(), "slope=20,sensor_noise=0.25");
  EXPECT_EQ(Condition::parse("sensor_noise=0").to_string(), "sensor_noise=0");
  EXPECT_EQ(Condition::parse("sensor_noise=-0").to_string(), "sensor_noise=0");
  EXPECT_EQ(Condition::parse("rough:3,noise,sensor_noise=4").to_string(),
            "rough:3,noise,sensor_noise=4");
  // A value the default stream precision would round (6 digits) still round-trips exactly.
  const Condition odd = Condition::parse("sensor_noise=0.123456789");
  EXPECT_EQ(Condition::parse(odd.to_string()), odd);
  expect_bad("sensor_noise", "'sensor_noise' needs a value");
  expect_bad("sensor_noise=", "'sensor_noise' needs a value");
  expect_bad("sensor_noise=x", "'sensor_noise' needs a number, got 'x'");
  expect_bad("sensor_noise=-0.5", "sensor_noise must be in [0, 10]");
  expect_bad("sensor_noise=11", "sensor_noise must be in [0, 10]");
  expect_bad("sensor_noise=inf", "needs a number");
  expect_bad("sensor_noise=1,sensor_noise=2", "'sensor_noise' is given twice");
}

// Unknown keys, keys given twice, values of the wrong kind and numbers that are not finite or
// overflow a double: each one line naming the item.
TEST(Condition, RejectsUnknownRepeatedAndNonFiniteItems) {
  expect_bad("foo=1",
             "unknown condition 'foo' (known: flat, friction=F, mass=M, slope=DEG, "
             "rough[:SEED], roughness=S, noise, sensor_noise=S, "
             "push=F@T[:back|left|right], obstacle=H@X)");
  expect_bad("friction=0.1,friction=0.5", "'friction' is given twice");
  expect_bad("rough,rough:3", "'rough' is given twice");
  expect_bad("noise=1", "takes no value");
  expect_bad("mass=", "needs a value");
  expect_bad("slope=ten", "'slope' needs a number, got 'ten'");
  expect_bad("friction=inf", "needs a number");
  expect_bad("mass=-nan", "needs a number");
  expect_bad("slope=1e400", "needs a number");
  expect_bad("rough:-1", "seed must be a non-negative integer");
  expect_bad("rough:99999999999999999999", "seed must be a non-negative integer");
}

// Disturbances (issue 16, item 2): a push on the torso and a bar across the path, combinable
// with the rest, round-tripping through to_string.
TEST(Condition, ParsesPushesAndObstacles) {
  const Condition p = Condition::parse("rough,push=5@20");
  ASSERT_TRUE(p.push.has_value());
  EXPECT_TRUE(p.rough);
  EXPECT_DOUBLE_EQ(p.push->force_n, 5);
  EXPECT_DOUBLE_EQ(p.push->start_s, 20);
  EXPECT_EQ(p.push->direction, Condition::PushDirection::Back);
  EXPECT_EQ(p.to_string(), "rough,push=5@20");
  EXPECT_EQ(Condition::parse("push=10@2.5:left").push->direction, Condition::PushDirection::Left);
  EXPECT_EQ(Condition::parse("push=10@2.5:right").push->direction, Condition::PushDirection::Right);
  EXPECT_EQ(Condition::parse("push=10@2.5:back").to_string(), "push=10@2.5");
  EXPECT_DOUBLE_EQ(Condition::parse("push=0@0").push->force_n, 0);  // the study's baseline
  const Condition o = Condition::parse("slope=10,obstacle=0.02@0.3");
  ASSERT_TRUE(o.obstacle.has_value());
  EXPECT_DOUBLE_EQ(o.obstacle->height_m, 0.02);
  EXPECT_DOUBLE_EQ(o.obstacle->distance_m, 0.3);
  EXPECT_FALSE(o.push.has_value());
  for (const char* spec :
       {"push=5@20", "push=40@20:left", "noise,push=7.5@0.25:right", "obstacle=0.005@0.3",
        "friction=0.5,slope=-5,obstacle=0.04@1", "rough:3,push=20@20,obstacle=0.01@0.3"}) {
    const Condition c = Condition::parse(spec);
    EXPECT_EQ(Condition::parse(c.to_string()), c) << spec;
    EXPECT_EQ(c.to_string(), spec);
  }
  EXPECT_FALSE(Condition::parse("flat").push.has_value());
}

TEST(Condition, RejectsBadPushesAndObstacles) {
  expect_bad("push", "'push' needs a value");
  expect_bad("push=5", "'push' needs the form push=F@T");
  expect_bad("push=5@", "'push' needs the form push=F@T");
  expect_bad("push=@20", "'push' needs the form push=F@T");
  expect_bad("push=5@20@3", "'push' needs the form push=F@T");
  expect_bad("push=five@20", "'push' needs a number, got 'five'");
  expect_bad("push=5@later", "'push' needs a number, got 'later'");
  expect_bad("push=-5@20", "push force must be in [0, 500] N, got -5");
  expect_bad("push=1000@20", "push force must be in [0, 500] N");
  expect_bad("push=5@-1", "push time must be in [0, 1e6] s");
  expect_bad("push=5@20:up", "push direction must be back, left or right, got 'up'");
  expect_bad("push=5@20:", "push direction must be back, left or right, got ''");
  expect_bad("push=nan@20", "needs a number");
  expect_bad("push=5@20,push=6@30", "'push' is given twice");
  expect_bad("obstacle", "'obstacle' needs a value");
  expect_bad("obstacle=0.02", "'obstacle' needs the form obstacle=H@X");
  expect_bad("obstacle=0@0.3", "obstacle height must be in (0, 0.5] m, got 0");
  expect_bad("obstacle=1@0.3", "obstacle height must be in (0, 0.5] m");
  expect_bad("obstacle=0.02@-0.3", "obstacle distance must be in [0, 25] m");
  expect_bad("obstacle=0.02@inf", "needs a number");
}

// The bar stands on the plane, its near face X ahead of the start COM, tilted with a slope.
TEST(Obstacle, StandsOnThePlaneAheadOfTheStartCom) {
  const Condition flat = Condition::parse("obstacle=0.03@0.3");
  const Terrain t = make_terrain(flat, 1);
  EXPECT_TRUE(t.obstacles.empty());  // placed by the Simulation, which knows the COM
  const TerrainBox b = obstacle_bar(*flat.obstacle, t, Eigen::Vector3d(0.1, 0.2, 0.15));
  EXPECT_NEAR(b.center.x() - 0.5 * b.size.x(), 0.4, 1e-12);
  EXPECT_NEAR(b.center.y(), 0.2, 1e-12);
  EXPECT_NEAR(b.center.z(), 0.015, 1e-12);
  EXPECT_NEAR(b.size.z(), 0.03, 1e-12);
  EXPECT_GE(b.size.y(), 2.0);
  const Condition sloped = Condition::parse("slope=20,obstacle=0.03@0.3");
  const Terrain ts = make_terrain(sloped, 1);
  const TerrainBox s = obstacle_bar(*sloped.obstacle, ts, Eigen::Vector3d::Zero());
  // Its centre is half its height above the plane, 0.3 m + half its depth along it.
  EXPECT_NEAR(ts.plane_normal.dot(s.center), 0.015, 1e-12);
  const Eigen::Vector3d along(std::cos(ts.slope_rad), 0, std::sin(ts.slope_rad));
  EXPECT_NEAR(along.dot(s.center), 0.3 + 0.5 * s.size.x(), 1e-12);
  EXPECT_NEAR((s.rotation * Eigen::Vector3d::UnitZ() - ts.plane_normal).norm(), 0, 1e-12);
}

TEST(RoughTerrain, FollowsThePapersRecipe) {
  const RoughTerrainRecipe recipe;
  const Terrain t = make_terrain(Condition::parse("rough:5"), 1, recipe);
  const int nx = static_cast<int>(std::round((recipe.x_max - recipe.x_min) / 0.5)) + 1;
  const int ny = static_cast<int>(std::round((recipe.y_max - recipe.y_min) / 0.5)) + 1;
  ASSERT_EQ(t.tiles.size(), static_cast<size_t>(nx * ny));
  double sum_dx = 0, sum_tilt = 0, max_tilt = 0;
  size_t k = 0;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j, ++k) {
      const TerrainBox& b = t.tiles[k];
      EXPECT_EQ(b.size, Eigen::Vector3d(0.70, 0.70, 0.14));
      // Translation of each tile from its grid point: X and Y each in [0, 30] cm.
      const double dx = b.center.x() - (recipe.x_min + 0.5 * i);
      const double dy = b.center.y() - (recipe.y_min + 0.5 * j);
      EXPECT_GE(dx, 0.0);
      EXPECT_LE(dx, 0.30);
      EXPECT_GE(dy, 0.0);
      EXPECT_LE(dy, 0.30);
      EXPECT_DOUBLE_EQ(b.center.z(), 0.0);  // centred on the floor's grid point
      sum_dx += dx;
      // Pitch and roll each in [0, 3] degrees: the tile's up axis is tilted by at most ~4.2.
      const Eigen::Vector3d up = b.rotation.col(2);
      const double pitch = std::atan2(up.x(), up.z()) * 180 / M_PI;
      const double roll = std::asin(-up.y()) * 180 / M_PI;
      EXPECT_GE(pitch, -1e-9);
      EXPECT_LE(pitch, 3.0 + 1e-9);
      EXPECT_GE(roll, -1e-9);
      EXPECT_LE(roll, 3.0 + 1e-9);
      sum_tilt += pitch;
      max_tilt = std::max(max_tilt, pitch);
    }
  }
  // Uniform distributions: means near the middle of their ranges, the range used to the top.
  EXPECT_NEAR(sum_dx / t.tiles.size(), 0.15, 0.015);
  EXPECT_NEAR(sum_tilt / t.tiles.size(), 1.5, 0.15);
  EXPECT_GT(max_tilt, 2.9);
}

TEST(RoughTerrain, SeedFixesTheField) {
  const Terrain a = make_terrain(Condition::parse("rough:5"), 1);
  const Terrain b = make_terrain(Condition::parse("rough:5"), 99);  // run seed ignored
  const Terrain c = make_terrain(Condition::parse("rough:6"), 1);
  const Terrain d = make_terrain(Condition::parse("rough"), 6);  // no fixed seed: the run's
  EXPECT_EQ(a.tiles[10].center, b.tiles[10].center);
  EXPECT_NE(a.tiles[10].center, c.tiles[10].center);
  EXPECT_EQ(c.tiles[10].center, d.tiles[10].center);
  EXPECT_TRUE(make_terrain(Condition::parse("flat"), 1).tiles.empty());
}

TEST(RoughTerrain, RoughnessScalesTheRecipesAmplitudes) {
  // roughness=S: the same random draws, translations and tilts times S. 0 is level tiles on
  // their grid points; 1 is the recipe itself.
  const Condition half = Condition::parse("roughness=0.5,rough:5");
  EXPECT_TRUE(half.rough);
  EXPECT_DOUBLE_EQ(half.rough_scale, 0.5);
  EXPECT_EQ(half.to_string(), "rough:5,roughness=0.5");
  EXPECT_EQ(Condition::parse("roughness=0.25").to_string(), "roughness=0.25");
  EXPECT_EQ(Condition::parse(Condition::parse("roughness=0.25").to_string()),
            Condition::parse("roughness=0.25"));
  EXPECT_EQ(Condition::parse("roughness=1"), Condition::parse("rough"));
  EXPECT_THROW(Condition::parse("roughness=3"), InputError);
  EXPECT_THROW(Condition::parse("roughness"), InputError);

  const Terrain full = make_terrain(Condition::parse("rough:5"), 1);
  const Terrain scaled = make_terrain(half, 1);
  const Terrain level = make_terrain(Condition::parse("rough:5,roughness=0"), 1);
  const RoughTerrainRecipe recipe;
  ASSERT_EQ(full.tiles.size(), scaled.tiles.size());
  for (std::size_t k = 0; k < full.tiles.size(); ++k) {
    // Tiles are laid x-major over 13 grid rows in y (-3 .. 3 m every 0.5 m).
    const Eigen::Vector2d grid(recipe.x_min + 0.5 * static_cast<double>(k / 13),
                               recipe.y_min + 0.5 * static_cast<double>(k % 13));
    const Eigen::Vector2d full_offset = full.tiles[k].center.head<2>() - grid;
    const Eigen::Vector2d half_offset = scaled.tiles[k].center.head<2>() - grid;
    EXPECT_NEAR((half_offset - 0.5 * full_offset).norm(), 0.0, 1e-12) << k;
    EXPECT_NEAR((level.tiles[k].center.head<2>() - grid).norm(), 0.0, 1e-12) << k;
    EXPECT_TRUE(level.tiles[k].rotation.isIdentity(1e-15)) << k;
    // Half the pitch and roll: the up axis is tilted about half as far.
    const double full_tilt = std::acos(full.tiles[k].rotation(2, 2));
    const double half_tilt = std::acos(scaled.tiles[k].rotation(2, 2));
    EXPECT_NEAR(half_tilt, 0.5 * full_tilt, 1e-3 * full_tilt + 1e-9) << k;
  }
}

TEST(Slope, PlaneNormalIsTiltedAgainstTheCrawlDirection) {
  const Terrain t = make_terrain(Condition::parse("slope=20"), 1);
  EXPECT_NEAR(std::acos(t.plane_normal.z()) * 180 / M_PI, 20.0, 1e-12);
  EXPECT_LT(t.plane_normal.x(), 0.0);
}

TEST(Condition, AnAddedItemReplacesItsKeyAndDropsFlat) {
  EXPECT_EQ(with_condition_item("flat", "push=20@5:left"), "push=20@5:left");
  EXPECT_EQ(with_condition_item("", "obstacle=0.01@0.3"), "obstacle=0.01@0.3");
  EXPECT_EQ(with_condition_item("slope=10,push=5@20", "push=20@5:left"), "slope=10,push=20@5:left");
  EXPECT_EQ(with_condition_item("rough:7, push=5@20", "obstacle=0.01@0.3"),
            "rough:7,push=5@20,obstacle=0.01@0.3");
  // "rough" and "roughness" are different keys; the result parses as the combination.
  const std::string both = with_condition_item("roughness=0.5", "rough");
  EXPECT_EQ(both, "roughness=0.5,rough");
  const Condition c = Condition::parse(with_condition_item("slope=10", "push=20@5:left"));
  EXPECT_DOUBLE_EQ(c.slope_deg, 10);
  ASSERT_TRUE(c.push);
  EXPECT_EQ(c.push->direction, Condition::PushDirection::Left);
}

}  // namespace
}  // namespace sg
