// The URDF loader: the built-in robot's numbers, and every kind of bad robot file rejected
// with the line of the element at fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "chain_urdf.h"
#include "core/robot/kinematics.h"
#include "core/robot/robot_loader.h"
#include "core/robot/robot_side_file.h"
#include "keyframes/io/input_error.h"
#include "robot_fixture.h"

namespace sg {
namespace {

TEST(RobotLoader, BuiltInHumanoidHas22JointsAndAVisionClassMass) {
  const RobotModel& r = test::humanoid();
  EXPECT_EQ(r.name, "humanoid22");
  EXPECT_EQ(r.joints.size(), 22u);
  EXPECT_EQ(r.links.size(), 23u);
  EXPECT_NEAR(r.total_mass(), 2.62, 1e-9);
  EXPECT_GE(r.fsr_count(),
            static_cast<int>(r.links.size()) - 8);  // every link with a shape is covered
  const RobotJoint& knee = r.joints[r.joint_index("l_knee_pitch")];
  EXPECT_NEAR(knee.lower, 0.0, 1e-6);
  EXPECT_NEAR(knee.upper, 150.0 * M_PI / 180.0, 1e-6);
  EXPECT_TRUE(knee.limited);
  EXPECT_DOUBLE_EQ(knee.servo.max_torque, 2.5);  // side-file override
  EXPECT_DOUBLE_EQ(r.joints[r.joint_index("neck_yaw")].servo.max_torque, 1.5);
  EXPECT_DOUBLE_EQ(r.sensors.encoder_sigma, 0.0175);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(RobotLoader, LinksArePartOfOneTreeParentsFirst) {
  const RobotModel& r = test::humanoid();
  EXPECT_EQ(r.links[0].parent_joint, -1);
  for (size_t i = 1; i < r.links.size(); ++i) {
    const int j = r.links[i].parent_joint;
    ASSERT_GE(j, 0) << r.links[i].name;
    EXPECT_LT(r.joints[j].parent_link, static_cast<int>(i));
  }
}

TEST(RobotLoader, StandingHeightIsThatOfASmallHumanoid) {
  // Zero posture stands straight: from the soles to the top of the head 40-45 cm.
  const RobotModel& r = test::humanoid();
  const auto pose = forward_kinematics(r, Eigen::VectorXd::Zero(22), Eigen::Isometry3d::Identity());
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < r.links.size(); ++i) {
    for (const CollisionShape& s : r.links[i].shapes) {
      const Eigen::Isometry3d t = pose[i] * s.origin;
      const double half = s.kind == CollisionShape::Kind::Box ? 0.5 * s.size.z() : s.size.x();
      lo = std::min(lo, t.translation().z() - half);
      hi = std::max(hi, t.translation().z() + half);
    }
  }
  EXPECT_GT(hi - lo, 0.40);
  EXPECT_LT(hi - lo, 0.45);
}

// tests/core/data/two_links.urdf: the line numbers below are its lines.
const std::string& two_links() {
  return test::two_links_urdf();
}

TEST(RobotLoader, GeneralUrdfWithFixedJointsAndCylinders) {
  const RobotModel r = parse_robot_urdf(two_links(), "arm.urdf");
  ASSERT_EQ(r.joints.size(), 1u);
  EXPECT_EQ(r.links.size(), 2u);  // the fixed marker is merged into its parent
  EXPECT_DOUBLE_EQ(r.joints[0].servo.max_torque, 3.0);
  EXPECT_DOUBLE_EQ(r.joints[0].servo.max_speed, 4.0);
  EXPECT_EQ(r.links[1].shapes[0].kind, CollisionShape::Kind::Cylinder);
  EXPECT_NEAR(r.total_mass(), 1.5, 1e-12);  // the massless marker, merged, adds nothing
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = two_links();
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
  return s;
}

void expect_rejected(const std::string& text, int line, const std::string& reason) {
  try {
    parse_robot_urdf(text, "bad.urdf");
    FAIL() << "accepted; expected line " << line << ": " << reason;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.urdf");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
}

void expect_rejected_with(const std::string& text, const RobotSizeLimits& limits, int line,
                          const std::string& reason) {
  try {
    parse_robot_urdf(text, "bad.urdf", limits);
    FAIL() << "accepted; expected line " << line << ": " << reason;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
}

// Issue 16: a URDF that urdfdom's check_urdf accepts must load. The Poppy Humanoid's has a
// <mass> straight under a <link> (no value attribute, outside <inertial>), which urdfdom
// ignores: a warning with its line, and the link's real mass is what its <inertial> says.
TEST(RobotLoader, AnElementWhereUrdfDoesNotReadItIsAWarningNotAnError) {
  const std::string text = with("</link>", "  <mass>0.18508</mass>\n</link>");
  const RobotModel r = parse_robot_urdf(text, "stray.urdf");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("stray.urdf:"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("<mass> in <link> is not where URDF reads it; ignored"),
            std::string::npos)
      << r.warnings[0];
  EXPECT_NEAR(r.total_mass(), 1.5, 1e-12);  // as without it
  // Where urdfdom does read it, the same <mass> without a value is still an error.
  expect_rejected(with("<mass value=", "<mass valu="), 4, "<mass> has no value attribute");
}

TEST(RobotLoader, RejectsMalformedXml) {
  // tinyxml2 reports a mismatched closing tag at the element it fails to close.
  expect_rejected(with("</robot>", "</robt>"), 2, "malformed XML: mismatched element");
  expect_rejected(with(R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="0 1 0>)"), 14, "malformed XML");
}

// Meshes load (tests/core/test_mesh_robot.cpp); one whose package is nowhere is refused at its
// <mesh> element's line.
TEST(RobotLoader, RejectsAMeshCollisionWhosePackageIsNotFound) {
  expect_rejected(with(R"(<cylinder radius="0.02" length="0.2"/>)",
                       R"(<mesh filename="package://no_such_package_xyz/tip.stl"/>)"),
                  9, "link 'tip': package 'no_such_package_xyz' not found (searched: ");
}

TEST(RobotLoader, RejectsPrismaticJoints) {
  expect_rejected(with(R"(type="revolute")", R"(type="prismatic")"), 12,
                  "only revolute, continuous and fixed");
}

TEST(RobotLoader, RejectsUnknownLinks) {
  expect_rejected(with(R"(<child link="tip"/>)", R"(<child link="tipp"/>)"), 13,
                  "unknown child link 'tipp'");
}

TEST(RobotLoader, RejectsDuplicateJointNames) {
  expect_rejected(with(R"(name="fix")", R"(name="j1")"), 17, "duplicate joint 'j1'");
}

TEST(RobotLoader, RejectsCycles) {
  // marker -> base closes the loop base -> tip -> marker -> base (base then has a parent).
  std::string s =
      with("</robot>",
           R"(  <joint name="loop" type="fixed"><parent link="marker"/><child link="base"/></joint>
</robot>)");
  try {
    parse_robot_urdf(s, "bad.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("cycle"), std::string::npos) << e.what();
  }
}

TEST(RobotLoader, RejectsDisconnectedTrees) {
  expect_rejected(with(R"(<link name="marker"/>)", R"(<link name="marker"/>
  <link name="stray"/>)"),
                  12, "not one tree");
}

TEST(RobotLoader, RejectsALinkWithTwoParents) {
  expect_rejected(with("</robot>", R"(  <joint name="again" type="fixed">
    <parent link="base"/><child link="tip"/>
  </joint>
</robot>)"),
                  22, "link 'tip' has two parent joints");
}

// A safety net without a line: what urdfdom refuses beyond the checks above (here a URDF of a
// newer version than urdfdom reads) is still one InputError naming the file.
TEST(RobotLoader, WhatUrdfdomRefusesBeyondTheChecksIsStillAnInputError) {
  try {
    parse_robot_urdf(with(R"(<robot name="arm">)", R"(<robot name="arm" version="2.0">)"),
                     "bad.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.reason(),
              "urdfdom rejected the file: Invalid 'version' specified; only version 1.0 is "
              "currently supported");
  }
}

TEST(RobotLoader, RejectsInvertedLimits) {
  expect_rejected(with(R"(lower="-1" upper="1")", R"(lower="1" upper="-1")"), 15,
                  "lower limit must be below");
}

// Found by fuzz_robot_urdf (tests/fuzz/corpus/robot_urdf/regression-cr-in-joint-name.urdf):
// the structure check (tinyxml2) and urdfdom (TinyXML 1) read a carriage return in a name
// differently, and the lookup of urdfdom's name among the checked ones threw std::out_of_range
// out of the loader. Now the two readings must agree on every link and joint.
TEST(RobotLoader, RejectsNamesTheXmlReadersReadDifferently) {
  expect_rejected(with(R"(name="j1")", "name=\"j1\r\""), 12, "joint 'j1");
  expect_rejected(with(R"(name="j1")", "name=\"j1\r\""), 12, "is read differently");
  // The same carriage return in a link's name and in the joint that names it as its child
  // passes the structure check, which reads both alike.
  std::string marker = with(R"(<link name="marker"/>)", "<link name=\"marker\r\"/>");
  const std::string child = R"(<child link="marker"/>)";
  marker.replace(marker.find(child), child.size(), "<child link=\"marker\r\"/>");
  expect_rejected(marker, 11, "link 'marker\\x0");
}

// A URDF cut short (an interrupted copy) is reported at its end, wherever the cut is.
TEST(RobotLoader, RejectsATruncatedFileAtItsEnd) {
  const std::string whole = two_links();
  for (const std::string& before : {std::string("<joint name=\"fix\""), std::string("velocity="),
                                    std::string("</robot>"), std::string("ixx=\"0.01\"")}) {
    const std::string cut = whole.substr(0, whole.find(before));
    expect_rejected(cut, 1 + static_cast<int>(std::count(cut.begin(), cut.end(), '\n')),
                    "malformed XML: the file ends before </robot> (truncated?)");
  }
  expect_rejected("\n\n", 1, "empty file");
}

TEST(RobotLoader, RejectsDuplicateLinkNames) {
  expect_rejected(with(R"(<link name="marker"/>)", R"(<link name="tip"/>)"), 11,
                  "duplicate link 'tip' (first at line 7)");
}

// A joint tree with no root at all: every link is some joint's child.
TEST(RobotLoader, RejectsACycleWithoutARoot) {
  const std::string s = with("</robot>", R"(  <joint name="back" type="fixed">
    <parent link="marker"/><child link="base"/>
  </joint>
</robot>)");
  expect_rejected(s, 3, "the joints form a cycle through link 'base'");
}

// urdfdom would refuse a malformed number without a line, and reads "nan" into a limit or an
// origin that would only show as a robot exploding in ODE: each is refused where it is.
TEST(RobotLoader, RejectsNumbersThatAreNotFinite) {
  expect_rejected(with(R"(lower="-1")", R"(lower="nan")"), 15,
                  "joint 'j1': <limit> lower=\"nan\": 'nan' is not a finite number");
  expect_rejected(with(R"(upper="1")", R"(upper="inf")"), 15, "'inf' is not a finite number");
  expect_rejected(with(R"(<origin xyz="0 0 0.1"/>)", R"(<origin xyz="0 -inf 0.1"/>)"), 14,
                  "joint 'j1': <origin> xyz=\"0 -inf 0.1\": '-inf' is not a finite number");
  expect_rejected(with(R"(<mass value="0.5"/>)", R"(<mass value="1e400"/>)"), 8,
                  "link 'tip': <mass> value=\"1e400\": '1e400' is out of range for a double");
  expect_rejected(with(R"(radius="0.02")", R"(radius="NaN")"), 9, "'NaN' is not a finite number");
  expect_rejected(with(R"(<mass value="1"/>)", R"(<mass value="-1"/>)"), 4,
                  "link 'base': <mass> value=\"-1\": a mass cannot be negative");
}

TEST(RobotLoader, AHugeButFiniteAxisComponentStillGivesAUnitAxis) {
  // (1e308, 1, 0): the plain norm's squares overflow to infinity and would have normalised
  // the axis to zero (found by fuzz_robot_urdf); the stable norm does not.
  const RobotModel m =
      parse_robot_urdf(with(R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="1e308 1 0"/>)"), "arm.urdf");
  EXPECT_NEAR(m.joints[0].axis.norm(), 1.0, 1e-12);
  EXPECT_NEAR(m.joints[0].axis.x(), 1.0, 1e-12);
  expect_rejected(with(R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="1e-12 0 0"/>)"), 12,
                  "zero or invalid axis");
}

TEST(RobotLoader, RejectsMalformedNumbersAtTheirLine) {
  expect_rejected(with(R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="0 1"/>)"), 14,
                  "<axis> xyz=\"0 1\": needs 3 numbers, has 2");
  expect_rejected(with(R"(effort="3")", R"(effort="three")"), 15,
                  "<limit> effort=\"three\": 'three' is not a number");
  expect_rejected(with(R"(<box size="0.1 0.1 0.1"/>)", R"(<box size="0.1,0.1,0.1"/>)"), 5,
                  "link 'base': <box> size=\"0.1,0.1,0.1\": '0.1,0.1,0.1' is not a number");
}

// urdfdom refuses these too, but without a line ("joint limit: no effort").
TEST(RobotLoader, RejectsMissingNumbersUrdfdomRequiresAtTheirLine) {
  expect_rejected(with(R"( effort="3")", ""), 15, "joint 'j1': <limit> has no effort attribute");
  expect_rejected(with(R"( length="0.2")", ""), 9,
                  "link 'tip': <cylinder> has no length attribute");
  expect_rejected(with(R"(<mass value="1"/>)", ""), 4, "link 'base': <inertial> has no <mass>");
}

TEST(RobotLoader, AnOversizedOrFolderPathIsAnInputError) {
  const std::string huge = testing::TempDir() + "sg_huge_robot.urdf";
  { std::ofstream(huge) << two_links(); }
  std::filesystem::resize_file(huge, (std::uintmax_t{64} << 20) + 1);  // sparse: no disk used
  try {
    load_robot(huge);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.reason().rfind("file too large (more than 64 MiB", 0), 0u) << e.what();
  }
  std::filesystem::remove(huge);
  try {
    load_robot("/");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.reason(), "cannot open file: Is a directory");
  }
}

TEST(RobotLoader, UnreadableFileNamesIt) {
  try {
    load_robot("/nonexistent/robot.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/robot.urdf");
  }
}

// Fixed joints are merged depth first in the order of each link's child joints (urdfdom's: by
// joint name), and the links the actuated joints start follow in that order too: base's shapes
// are its own, then those of the fixed link before the hinge j2, then those of the one after it;
// the hinge below the first fixed link comes before j2.
TEST(RobotLoader, FixedJointsMergeInTheOrderOfTheChildJoints) {
  auto link = [](const std::string& name) {
    return "  <link name=\"" + name +
           "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
           "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial><collision><geometry><box "
           "size=\"0.1 0.1 0.1\"/></geometry></collision></link>\n";
  };
  auto joint = [](const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child) {
    return "  <joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/>" +
           (type == "revolute" ? "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"6\"/>"
                               : "") +
           "</joint>\n";
  };
  std::string text = "<robot name=\"tree\">\n";
  for (const char* name : {"base", "a", "a_tip", "b", "c", "c_tip"}) text += link(name);
  text += joint("j1_fix", "fixed", "base", "a");
  text += joint("ja", "revolute", "a", "a_tip");
  text += joint("j2", "revolute", "base", "b");
  text += joint("j3_fix", "fixed", "base", "c");
  text += joint("jc", "revolute", "c", "c_tip");
  text += "</robot>\n";
  const RobotModel r = parse_robot_urdf(text, "tree.urdf");
  std::vector<std::string> links;
  for (const RobotLink& l : r.links) links.push_back(l.name);
  EXPECT_EQ(links, (std::vector<std::string>{"base", "a_tip", "b", "c_tip"}));
  EXPECT_EQ(r.fsr_names(),
            (std::vector<std::string>{"base_0", "a_0", "c_0", "a_tip_0", "b_0", "c_tip_0"}));
  EXPECT_EQ(r.joint_names(), (std::vector<std::string>{"ja", "j2", "jc"}));
  EXPECT_DOUBLE_EQ(r.links[0].mass, 3.0);
}

// A chain of fixed joints as long as the size limit allows is merged without recursion.
TEST(RobotLoader, ALongChainOfFixedJointsMergesIntoOneLink) {
  std::string text = test::chain_urdf(1000);
  const std::string revolute = "type=\"revolute\"";
  // Every joint but the first is fixed.
  size_t at = text.find(revolute);
  at = text.find(revolute, at + 1);
  for (; at != std::string::npos; at = text.find(revolute, at + 1))
    text.replace(at, revolute.size(), "type=\"fixed\"   ");
  const RobotModel r = parse_robot_urdf(text, "chain.urdf");
  ASSERT_EQ(r.links.size(), 2u);
  EXPECT_EQ(r.links[1].shapes.size(), 999u);
  EXPECT_NEAR(r.links[1].mass, 99.9, 1e-9);
}

// The size limits (docs/errors.md, "Limits"): a robot just within them loads, one link, joint
// or collision shape more is refused at that element's line, before anything else is checked.
TEST(RobotLoader, AChainAtTheSizeLimitLoads) {
  const RobotSizeLimits limits;
  // Elements in comments and CDATA, and a '>' in a quoted value, are not counted or confused.
  std::string text = test::chain_urdf(limits.max_links);
  text.replace(text.find("<link name=\"l1\">"), 0,
               "<!-- <link name=\"old\"/>\n <joint name=\"old\"/> -->\n"
               "<gazebo reference=\"a>b\"><![CDATA[<link name=\"x\"/>]]></gazebo>\n  ");
  const RobotModel r = parse_robot_urdf(text, "chain.urdf");
  EXPECT_EQ(r.links.size(), static_cast<size_t>(limits.max_links));
  EXPECT_EQ(r.joints.size(), static_cast<size_t>(limits.max_links - 1));
  EXPECT_EQ(r.fsr_count(), limits.max_links);
  // Parents first, in a chain: each link hangs from the one before it.
  for (size_t i = 1; i < r.links.size(); ++i)
    EXPECT_EQ(r.joints[r.links[i].parent_joint].parent_link, static_cast<int>(i) - 1);
}

TEST(RobotLoader, AChainBeyondTheSizeLimitIsRefusedAtTheFirstLinkTooMany) {
  const int n = RobotSizeLimits{}.max_links;
  // Link n (the n + 1st) is at line n + 3; a bad number further down is never reached.
  std::string text = test::chain_urdf(n + 1);
  const std::string good = "lower=\"-1\"";
  text.replace(text.rfind(good), good.size(), "lower=\"x\"");
  expect_rejected(text, n + 3,
                  "the robot has more than 1000 links (sensegraph simulates robots of up to "
                  "1000 links, 1000 joints and 4000 collision shapes");
  try {
    parse_robot_urdf(text, "big.urdf");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("big.urdf:1003: the robot has more than 1000 links", 0),
              0u)
        << e.what();
  }
}

TEST(RobotLoader, TooManyJointsOrCollisionShapesAreRefusedAtTheFirstOneTooMany) {
  RobotSizeLimits small;
  small.max_links = 10;
  small.max_joints = 4;
  small.max_collision_shapes = 6;
  // 5 links, 4 joints, 5 shapes: within.
  EXPECT_NO_THROW(parse_robot_urdf(test::chain_urdf(5), "chain.urdf", small));
  small.max_joints = 3;  // joint j4 at line 5 + 4 + 2
  expect_rejected_with(test::chain_urdf(5), small, 11, "the robot has more than 3 joints");
  small.max_joints = 4;
  small.max_collision_shapes = 4;  // the shape of link l4, on its line 4 + 3
  expect_rejected_with(test::chain_urdf(5), small, 7, "the robot has more than 4 collision shapes");
}

// The cycle check walks each link once: a chain of the largest size closed into a ring is
// found (every link then has a parent, so the walk from the first link goes all the way round).
TEST(RobotLoader, ACycleThroughALongChainIsFound) {
  const int n = RobotSizeLimits{}.max_links - 1;
  std::string text = test::chain_urdf(n);
  text.replace(text.rfind("</robot>"), 8,
               "<joint name=\"ring\" type=\"fixed\"><parent link=\"l" + std::to_string(n - 1) +
                   "\"/><child link=\"l0\"/></joint>\n</robot>");
  expect_rejected(text, 3, "the joints form a cycle through link 'l0'");
}

TEST(RobotSideFile, RejectsUnknownJointsAndBadNumbers) {
  RobotModel r = parse_robot_urdf(two_links(), "arm.urdf");
  auto expect_bad = [&](const std::string& text, int line, const std::string& reason) {
    try {
      apply_side_file_text(r, text, "arm.json");
      FAIL() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    }
  };
  expect_bad("{\"format\": \"sensegraph-robot-side\", \"version\": 1,\n \"servos\": {\"j9\": {}}}",
             2, "unknown joint \"j9\"");
  expect_bad(
      "{\"format\": \"sensegraph-robot-side\", \"version\": 1,\n \"servo_defaults\": {\n\"kp\": "
      "-3}}",
      3, "\"kp\" must be > 0, is -3");
  expect_bad("{\"format\": \"sensegraph-robot-side\", \"version\": 2}", 1,
             "format version 2 is newer than this sensegraph reads (version 1)");
  expect_bad("{\"format\": \"sensegraph-robot-side\", \"version\": 1, \"sensor\": {}}", 1,
             "unknown field \"sensor\" (did you mean \"sensors\"?)");
  expect_bad("{\"format\": \"sensegraph-robot-side\", \"version\": 1,", 1, "malformed JSON");
  apply_side_file_text(r, R"({"format": "sensegraph-robot-side", "version": 1,
      "servo_defaults": {"kp": 12}, "servos": {"j1": {"max_torque": 0.7}},
      "sensors": {"encoder_sigma_rad": 0.01, "fsr_sigma_n": 0.2, "noise": true}})",
                       "arm.json");
  EXPECT_DOUBLE_EQ(r.joints[0].servo.kp, 12);
  EXPECT_DOUBLE_EQ(r.joints[0].servo.max_torque, 0.7);
  EXPECT_DOUBLE_EQ(r.sensors.fsr_sigma, 0.2);
  EXPECT_TRUE(r.sensors.noise_enabled);
}

// "fsr_time_constant_s" was accepted as a known field but never applied, so a side file could
// not change the FSR response docs/robot.md describes (found reading the reader while writing
// its fuzz target).
TEST(RobotSideFile, AppliesTheFsrTimeConstant) {
  RobotModel r = parse_robot_urdf(two_links(), "arm.urdf");
  apply_side_file_text(r, R"({"format": "sensegraph-robot-side", "version": 1,
      "sensors": {"fsr_time_constant_s": 0.025}})",
                       "arm.json");
  EXPECT_DOUBLE_EQ(r.sensors.fsr_time_constant, 0.025);
  apply_side_file_text(r, R"({"format": "sensegraph-robot-side", "version": 1,
      "sensors": {"fsr_time_constant_s": 0}})",
                       "arm.json");
  EXPECT_EQ(r.sensors.fsr_time_constant, 0.0);  // raw contact forces
  try {
    apply_side_file_text(r, R"({"format": "sensegraph-robot-side", "version": 1,
      "sensors": {"fsr_time_constant_s": -0.01}})",
                         "arm.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(e.reason().find("\"fsr_time_constant_s\" must be >= 0, is -0.01"), std::string::npos)
        << e.what();
  }
}

// Found by fuzz_robot_side_file (tests/fuzz/corpus/robot_side_file/regression-*): a "format"
// that is not a string escaped as nlohmann's type_error instead of an InputError, and a
// version beyond 32 bits wrapped to 1 and was accepted.
TEST(RobotSideFile, RejectsAFormatOrVersionOfTheWrongType) {
  RobotModel r = parse_robot_urdf(two_links(), "arm.urdf");
  auto expect_bad = [&](const std::string& text, const std::string& reason) {
    try {
      apply_side_file_text(r, text, "arm.json");
      FAIL() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 1) << e.what();
      EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    }
  };
  expect_bad(R"({"format": 7, "version": 1})",
             "not a sensegraph robot side file: \"format\" is a number (7), expected "
             "\"sensegraph-robot-side\"");
  expect_bad(R"({"format": null, "version": 1})", "\"format\" is null, expected");
  expect_bad(R"({"version": 1})", "\"format\" is missing");
  expect_bad(R"({"format": "sensegraph-robot-side", "version": 4294967297})",
             "format version 4294967297 is newer");
  expect_bad(R"({"format": "sensegraph-robot-side", "version": -1})",
             "unsupported format version -1 (this sensegraph reads version 1)");
  expect_bad(R"({"format": "sensegraph-robot-side", "version": 1.0})", "must be an integer");
}

// Every kind of value in a side file with the wrong type, a joint given twice, numbers that
// are not finite, and a file cut short: each at its line.
TEST(RobotSideFile, RejectsWrongTypesDuplicateJointsAndNonFiniteNumbers) {
  RobotModel r = parse_robot_urdf(two_links(), "arm.urdf");
  auto expect_bad = [&](const std::string& body, int line, const std::string& reason) {
    const std::string text = "{\"format\": \"sensegraph-robot-side\", \"version\": 1,\n" + body;
    try {
      apply_side_file_text(r, text, "arm.json");
      FAIL() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "arm.json");
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    }
  };
  expect_bad("\"description\": 5}", 2, "\"description\" must be a string, not a number (5)");
  expect_bad("\"servo_defaults\": [1]}", 2, "\"servo_defaults\" must be an object, not an array");
  expect_bad("\"servos\": {\"j1\": 3}}", 2, "servo \"j1\" must be an object, not a number (3)");
  expect_bad("\"servos\": {\"j1\": {\"kp\": \"30\"}}}", 2,
             "\"kp\" must be a number, not a string (\"30\")");
  expect_bad("\"sensors\": {\"noise\": 1}}", 2,
             "\"noise\" must be true or false, not a number (1)");
  expect_bad("\"sensors\": {\"fsr_sigma_n\": null}}", 2,
             "\"fsr_sigma_n\" must be a number, not null");
  expect_bad("\"servos\": {\"j1\": {\"kp\": 3},\n  \"j1\": {\"kd\": 0}}}", 3,
             "duplicate key \"j1\" (first at line 2)");
  expect_bad("\"servo_defaults\": {\"max_speed\": 1e400}}", 2, "out of range for a double");
  expect_bad("\"servo_defaults\": {\"kd\": NaN}}", 2, "malformed JSON: invalid literal");
  expect_bad("\"servo_defaults\": {\"kd\": -Infinity}}", 2, "malformed JSON");
  expect_bad("\"servo_defaults\": {\"kd\":\n", 3, "malformed JSON: ");
}

}  // namespace
}  // namespace sg
