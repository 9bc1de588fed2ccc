// Robots of meshes: package:// paths found as ROS tools find them (made-up folder trees), mesh
// files read with their <mesh scale>, and a mesh collision shape resting on the ground as the
// box of the same size does.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/robot/mesh_file.h"
#include "core/robot/resource_path.h"
#include "core/robot/robot_loader.h"
#include "core/sim/simulation.h"
#include "keyframes/io/input_error.h"
#include "tests/keyframes/fixtures.h"

namespace sg {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

void put_float(std::string& out, float v) {
  char b[4];
  std::memcpy(b, &v, 4);
  out.append(b, 4);
}

// A binary STL of the unit cube centred at the origin: 12 triangles, outward winding.
std::string unit_cube_stl() {
  std::string out(80, ' ');  // the header must not start with "solid" (that is ASCII STL)
  out.replace(0, 9, "unit cube");
  const std::uint32_t count = 12;
  char n[4];
  std::memcpy(n, &count, 4);
  out.append(n, 4);
  // Each face: its axis, its sign, and two triangles over its corners.
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {-1.0f, 1.0f}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto corner = [&](float a, float b) {
        float p[3];
        p[axis] = 0.5f * sign;
        p[u] = a;
        p[v] = b;
        return std::array<float, 3>{p[0], p[1], p[2]};
      };
      std::array<std::array<float, 3>, 4> c = {corner(-.5f, -.5f), corner(.5f, -.5f),
                                               corner(.5f, .5f), corner(-.5f, .5f)};
      if (sign < 0) std::swap(c[1], c[3]);
      for (const auto& tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        for (int k = 0; k < 3; ++k) put_float(out, k == axis ? sign : 0.0f);
        for (const int i : tri)
          for (int k = 0; k < 3; ++k) put_float(out, c[i][k]);
        out.append(2, '\0');
      }
    }
  }
  return out;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// A 1 kg cube of 10 cm (the collision `geometry`) with a 1 g marker link on one hinge: the
// loader needs an actuated joint.
std::string cube_urdf(const std::string& geometry) {
  return R"(<?xml version="1.0"?>
<robot name="cube">
  <link name="cube">
    <inertial><mass value="1.0"/>
      <inertia ixx="0.001667" iyy="0.001667" izz="0.001667" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision>
      <geometry>)" +
         geometry + R"(</geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="cube"/><child link="tip"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="tip">
    <inertial><mass value="0.001"/>
      <inertia ixx="1e-7" iyy="1e-7" izz="1e-7" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>
)";
}

std::string mesh_element(const std::string& filename, const std::string& scale = "0.1 0.1 0.1") {
  return "<mesh filename=\"" + filename + "\" scale=\"" + scale + "\"/>";
}

// Loads urdf text written to dir/robots/cube.urdf (the mesh lookups start there).
RobotModel load_in(const fs::path& dir, const std::string& urdf,
                   const std::vector<std::string>& package_path = {}) {
  write(dir / "robots/cube.urdf", urdf);
  return load_robot((dir / "robots/cube.urdf").string(), "", package_path);
}

std::string error_of(const fs::path& dir, const std::string& urdf,
                     const std::vector<std::string>& package_path = {}) {
  try {
    load_in(dir, urdf, package_path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotPackagePath, PackageIsAFolderBesideTheRobotFilesFolder) {
  // Poppy's layout: robots/x.URDF and meshes/ side by side, package://meshes/NAME.
  TempDir tmp;
  write(tmp.path() / "meshes/cube.stl", unit_cube_stl());
  const RobotModel r = load_in(tmp.path(), cube_urdf(mesh_element("package://meshes/cube.stl")));
  ASSERT_EQ(r.links[0].shapes.size(), 1u);
  const CollisionShape& s = r.links[0].shapes[0];
  EXPECT_EQ(s.kind, CollisionShape::Kind::Mesh);
  EXPECT_EQ(fs::path(s.mesh_file), tmp.path() / "meshes/cube.stl");
  EXPECT_EQ(s.mesh->triangles.size(), 12u);
  // <mesh scale> applied: a 10 cm cube.
  EXPECT_NEAR(s.size.x(), 0.1, 1e-6);
  EXPECT_NEAR(s.size.z(), 0.1, 1e-6);
  EXPECT_NEAR(s.mesh->lower.y(), -0.05, 1e-6);
}

TEST(RobotPackagePath, PackageXmlNameWinsOverTheFolderName) {
  // The robot lives inside package "cube_description" whose folder is named otherwise.
  TempDir tmp;
  write(tmp.path() / "src/checkout/package.xml",
        "<package format=\"2\"><name> cube_description </name></package>");
  write(tmp.path() / "src/checkout/meshes/cube.stl", unit_cube_stl());
  const std::string urdf = cube_urdf(mesh_element("package://cube_description/meshes/cube.stl"));
  write(tmp.path() / "src/checkout/urdf/cube.urdf", urdf);
  const RobotModel r = load_robot((tmp.path() / "src/checkout/urdf/cube.urdf").string());
  EXPECT_EQ(fs::path(r.links[0].shapes[0].mesh_file), tmp.path() / "src/checkout/meshes/cube.stl");
}

TEST(RobotPackagePath, PackagePathFoldersAndRosPackagePathAreCrawled) {
  TempDir tmp;
  // The package is far from the robot file: in a workspace's src/, two levels down.
  write(tmp.path() / "ws/src/group/parts/package.xml", "<package><name>parts</name></package>");
  write(tmp.path() / "ws/src/group/parts/m/cube.STL", unit_cube_stl());
  const std::string urdf = cube_urdf(mesh_element("package://parts/m/cube.STL"));
  const fs::path robot_dir = tmp.path() / "elsewhere";
  const std::string missing = error_of(robot_dir, urdf);
  EXPECT_NE(missing.find("cube.urdf:7: link 'cube': package 'parts' not found (searched: "),
            std::string::npos)
      << missing;
  EXPECT_NE(missing.find((robot_dir / "robots").string()), std::string::npos) << missing;
  const RobotModel r = load_in(robot_dir, urdf, {(tmp.path() / "ws").string()});
  EXPECT_EQ(r.links[0].shapes[0].mesh->triangles.size(), 12u);
  // The same through ROS_PACKAGE_PATH (colon-separated, empty entries ignored).
  const std::string env =
      "::" + (tmp.path() / "nothing").string() + ":" + (tmp.path() / "ws").string();
  ASSERT_EQ(setenv("ROS_PACKAGE_PATH", env.c_str(), 1), 0);
  EXPECT_EQ(ros_package_path().size(), 2u);
  const RobotModel via_env = load_in(robot_dir, urdf);
  unsetenv("ROS_PACKAGE_PATH");
  EXPECT_EQ(via_env.links[0].shapes[0].mesh->triangles.size(), 12u);
}

TEST(RobotPackagePath, PlainRelativeAndFileUrisAreFromTheRobotFile) {
  TempDir tmp;
  write(tmp.path() / "robots/parts/cube.stl", unit_cube_stl());
  EXPECT_EQ(load_in(tmp.path(), cube_urdf(mesh_element("parts/cube.stl"))).fsr_count(), 1);
  const std::string uri = "file://" + (tmp.path() / "robots/parts/cube.stl").string();
  EXPECT_EQ(load_in(tmp.path(), cube_urdf(mesh_element(uri))).fsr_count(), 1);
}

TEST(RobotPackagePath, FileNameOfAnotherCaseIsFoundWithAWarning) {
  // Poppy's URDF names l_foot_respondable.STL; the file is l_foot_respondable.stl.
  TempDir tmp;
  write(tmp.path() / "meshes/cube.stl", unit_cube_stl());
  const RobotModel r = load_in(tmp.path(), cube_urdf(mesh_element("package://meshes/cube.STL")));
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("found as 'cube.stl' (the case differs)"), std::string::npos);
}

TEST(RobotMesh, BadMeshFilesGetTheLineOfTheirMeshElement) {
  TempDir tmp;
  write(tmp.path() / "meshes/junk.stl", "this is not a mesh");
  write(tmp.path() / "meshes/empty.stl", "");
  write(tmp.path() / "meshes/cube.stl", unit_cube_stl());
  const struct {
    std::string geometry, reason;
  } cases[] = {
      {mesh_element("package://meshes/junk.stl"), ":7: link 'cube': mesh file '"},
      {mesh_element("package://meshes/empty.stl"), ":7: link 'cube': mesh file '"},
      {mesh_element("package://meshes/none.stl"),
       ":7: link 'cube': mesh file 'package://meshes/none.stl' not found"},
      {mesh_element("package://meshes"), "is not of the form package://PACKAGE/PATH"},
      {mesh_element("http://example.com/cube.stl"), "only package://, file:// and plain paths"},
      {mesh_element("package://meshes/cube.stl", "0 1 1"),
       ":7: link 'cube': mesh scale must be positive"},
      {"<mesh/>", ":7: link 'cube': collision <mesh> without a filename"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(tmp.path(), cube_urdf(c.geometry));
    EXPECT_NE(e.find(c.reason), std::string::npos) << c.geometry << " -> " << e;
  }
}

TEST(RobotMesh, ReadsAsciiStlAndAppliesScalePerAxis) {
  TempDir tmp;
  const fs::path path = tmp.path() / "tri.stl";
  write(path,
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
        "endloop\nendfacet\nendsolid t\n");
  const TriangleMesh m = read_mesh_file(path.string(), Eigen::Vector3d(2, 3, 1));
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_NEAR(m.upper.x(), 2.0, 1e-9);
  EXPECT_NEAR(m.upper.y(), 3.0, 1e-9);
}

// The cube on the ground after 1.5 s: the height of its centre of mass and the sum of its
// touch sensor's readings over the last 0.5 s.
struct Rest {
  double com_z = 0, fsr = 0, weight = 0;
  int fsrs = 0;
};

Rest rest_on(const RobotModel& robot, const std::string& condition) {
  Simulation sim(robot, Condition::parse(condition), SimConfig{}, Eigen::VectorXd::Zero(1));
  for (int i = 0; i < 1000; ++i) sim.step();
  Rest r;
  int n = 0;
  for (int i = 0; i < 500; ++i, ++n) {
    sim.step();
    r.fsr += sim.fsr_forces().sum();
  }
  r.fsr /= n;
  r.com_z = sim.center_of_mass().z();
  r.weight = robot.total_mass() * 9.81;
  r.fsrs = static_cast<int>(sim.fsr_forces().size());
  return r;
}

TEST(PhysicsMesh, MeshCubeRestsOnTheGroundAsTheBoxDoes) {
  TempDir tmp;
  write(tmp.path() / "meshes/cube.stl", unit_cube_stl());
  const RobotModel mesh = load_in(tmp.path(), cube_urdf(mesh_element("package://meshes/cube.stl")));
  const RobotModel box = load_in(tmp.path() / "box", cube_urdf("<box size=\"0.1 0.1 0.1\"/>"));
  ASSERT_EQ(SimConfig{}.dt, SimConfig{}.dt);
  const Rest m = rest_on(mesh, "flat");
  const Rest b = rest_on(box, "flat");
  EXPECT_EQ(m.fsrs, 1);  // one touch sensor per collision mesh
  // Resting at its half height (less a millimetre of contact give), as the box does.
  EXPECT_NEAR(m.com_z, 0.05, 0.002);
  EXPECT_NEAR(m.com_z, b.com_z, 0.001);
  // Its one FSR carries its weight.
  EXPECT_NEAR(m.fsr, m.weight, 0.02 * m.weight);
  EXPECT_NEAR(b.fsr, b.weight, 0.02 * b.weight);
}

TEST(PhysicsMesh, MeshCubeRestsOnRoughTilesAndASlope) {
  // Trimesh against the rough field's boxes and the tilted plane: it comes to rest, above the
  // surface, its FSR carrying its weight.
  TempDir tmp;
  write(tmp.path() / "meshes/cube.stl", unit_cube_stl());
  const RobotModel mesh = load_in(tmp.path(), cube_urdf(mesh_element("package://meshes/cube.stl")));
  for (const std::string condition : {"rough:3", "slope=10"}) {
    const Rest m = rest_on(mesh, condition);
    EXPECT_NEAR(m.fsr, m.weight, 0.05 * m.weight) << condition;
    EXPECT_GT(m.com_z, 0.0) << condition;
  }
}

// The robot we did not make (issue 16, item 4): where the shared folder exists, Poppy loads
// with its package:// meshes, one FSR per collision mesh and the masses of its <inertial>s.
// The cube of cube_urdf(<box>) with a <visual> of `geometry`: what the renderer draws.
std::string cube_with_visual(const std::string& geometry) {
  std::string urdf = cube_urdf("<box size=\"0.1 0.1 0.1\"/>");
  const std::string visual = "<visual><geometry>" + geometry + "</geometry></visual>\n    ";
  urdf.insert(urdf.find("<collision>"), visual);
  return urdf;
}

TEST(RobotMesh, VisualMeshesAreReadForTheRendererAndSimulateNothing) {
  TempDir tmp;
  write(tmp.path() / "meshes/cube.stl", unit_cube_stl());
  const RobotModel r = load_in(
      tmp.path(), cube_with_visual(mesh_element("package://meshes/cube.stl", "0.2 0.2 0.2")));
  const RobotLink& cube = r.links.at(0);
  ASSERT_EQ(cube.shapes.size(), 1u);
  EXPECT_EQ(cube.shapes[0].kind, CollisionShape::Kind::Box);  // the touch sensor's shape
  EXPECT_EQ(r.fsr_count(), 1);
  ASSERT_EQ(cube.visuals.size(), 1u);
  EXPECT_EQ(cube.visuals[0].kind, CollisionShape::Kind::Mesh);
  ASSERT_TRUE(cube.visuals[0].mesh);
  EXPECT_NEAR(cube.visuals[0].size.x(), 0.2, 1e-9);
  // The tip has no geometry at all: nothing to draw.
  EXPECT_TRUE(r.links.at(1).visuals.empty());
}

TEST(RobotMesh, APartWithoutAUsableVisualIsDrawnAsItsCollisionShapes) {
  TempDir tmp;
  // No <visual>: the collision box is what is drawn.
  const RobotModel plain = load_in(tmp.path(), cube_urdf("<box size=\"0.1 0.1 0.1\"/>"));
  ASSERT_EQ(plain.links.at(0).visuals.size(), 1u);
  EXPECT_EQ(plain.links.at(0).visuals[0].kind, CollisionShape::Kind::Box);
  const auto drawn_warning = [](const RobotModel& r) {
    for (const std::string& w : r.warnings)
      if (w.find("drawn as its collision shapes") != std::string::npos) return w;
    return std::string();
  };
  EXPECT_EQ(drawn_warning(plain), "");
  // A visual mesh that is missing: a warning with its line, never an error (it changes no
  // simulated number), and the collision box is drawn instead.
  const RobotModel missing =
      load_in(tmp.path(), cube_with_visual(mesh_element("package://meshes/gone.stl")));
  ASSERT_EQ(missing.links.at(0).visuals.size(), 1u);
  EXPECT_EQ(missing.links.at(0).visuals[0].kind, CollisionShape::Kind::Box);
  const std::string w = drawn_warning(missing);
  // At its link's line: urdfdom keeps no line per <visual>.
  EXPECT_NE(w.find("cube.urdf:3: link 'cube': package 'meshes' not found"), std::string::npos) << w;
}

TEST(RobotMesh, ThePoppyHumanoidLoadsWithoutASideFile) {
  const std::string poppy = "/work/shared/robots/poppy_humanoid/robots/Poppy_Humanoid.URDF";
  if (!fs::exists(poppy)) GTEST_SKIP() << poppy << " is not on this machine";
  const RobotModel r = load_robot(poppy);
  EXPECT_EQ(r.joints.size(), 25u);
  EXPECT_EQ(r.fsr_count(), 26);
  EXPECT_NEAR(r.total_mass(), 2.607, 0.001);
  EXPECT_TRUE(r.side_file.empty());
  for (const RobotLink& l : r.links) {
    for (const CollisionShape& s : l.shapes) EXPECT_EQ(s.kind, CollisionShape::Kind::Mesh);
    // Its <visual> meshes, finer than the collision ones, are what the renderer draws.
    for (const CollisionShape& s : l.visuals) EXPECT_EQ(s.kind, CollisionShape::Kind::Mesh);
  }
  size_t visual_triangles = 0, collision_triangles = 0;
  for (const RobotLink& l : r.links) {
    for (const CollisionShape& s : l.visuals) visual_triangles += s.mesh->triangles.size();
    for (const CollisionShape& s : l.shapes) collision_triangles += s.mesh->triangles.size();
  }
  EXPECT_GT(visual_triangles, 5 * collision_triangles);
}

}  // namespace
}  // namespace sg
