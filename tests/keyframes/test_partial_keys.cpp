// Partial keys (motion format version 2): a key sets some joints, and each joint is
// interpolated over the keys that set it, as Blender's and Choregraphe's per-joint keys are.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "edit_fixtures.h"
#include "fixtures.h"
#include "keyframes/mirror.h"
#include "keyframes/motion_edit.h"
#include "keyframes/motion_file.h"
#include "keyframes/motion_validate.h"

namespace sg {
namespace {

using test::deg;
using test::edited_and_undoable;
using test::expect_rejected;

// Unlimited joints a, b, c, which validate_motion() checks the motion against.
const std::vector<JointLimit> kJoints = {{"a", -INFINITY, INFINITY},
                                         {"b", -INFINITY, INFINITY},
                                         {"c", -INFINITY, INFINITY}};

// Three joints a, b, c; keys at 0 s and 2 s set all of them, the key at 1 s only a.
Motion three_joint_motion(Interpolation first = Interpolation::Linear) {
  Motion m;
  m.name = "partial";
  m.joints = {"a", "b", "c"};
  m.keys = {Key{0.0, {0.0, 0.0, 0.0}, first, {}},
            Key{1.0, {3.0, 0.0, 0.0}, Interpolation::Linear, {true, false, false}},
            Key{2.0, {2.0, 2.0, -2.0}, Interpolation::Linear, {}}};
  return m;
}

TEST(PartialKeys, AJointAKeyDoesNotSetIsInterpolatedAcrossIt) {
  const Motion m = three_joint_motion();
  EXPECT_TRUE(m.has_partial_keys());
  // a passes through the partial key's 3; b and c go straight from key 0 to key 2.
  EXPECT_DOUBLE_EQ(m.sample(0.5)[0], 1.5);
  EXPECT_DOUBLE_EQ(m.sample(1.0)[0], 3.0);
  EXPECT_DOUBLE_EQ(m.sample(1.5)[0], 2.5);
  EXPECT_DOUBLE_EQ(m.sample(1.0)[1], 1.0);
  EXPECT_DOUBLE_EQ(m.sample(1.5)[1], 1.5);
  EXPECT_DOUBLE_EQ(m.sample(1.5)[2], -1.5);
  // Outside the keys each joint holds its own first and last set value.
  EXPECT_DOUBLE_EQ(m.sample(5.0)[0], 2.0);
  EXPECT_DOUBLE_EQ(m.sample(-1.0)[1], 0.0);
}

TEST(PartialKeys, ASegmentAcrossAPartialKeyTakesTheInterpolationOfTheKeyItStartsAt) {
  const Motion m = three_joint_motion(Interpolation::Step);
  // b's segment runs from key 0 (step) to key 2: it holds 0 across the partial key.
  EXPECT_DOUBLE_EQ(m.sample(1.5)[1], 0.0);
  // a's segment from key 0 is a step too, and from the partial key on it is linear.
  EXPECT_DOUBLE_EQ(m.sample(0.5)[0], 0.0);
  EXPECT_DOUBLE_EQ(m.sample(1.5)[0], 2.5);
}

TEST(PartialKeys, CubicCurvesPassThroughOnlyTheKeysThatSetTheJoint) {
  Motion m = three_joint_motion();
  for (Key& key : m.keys) key.interp = Interpolation::Cubic;
  // b is cubic from 0 to 2 with zero end slopes: symmetric about its midpoint in time.
  EXPECT_NEAR(m.sample(1.0)[1], 1.0, 1e-12);
  EXPECT_NEAR(m.sample(0.5)[1] + m.sample(1.5)[1], 2.0, 1e-12);
  // a rises to its key's 3 and the curve never overshoots it (monotone cubic).
  for (double t = 0; t <= 2.0; t += 0.01) EXPECT_LE(m.sample(t)[0], 3.0 + 1e-12) << t;
  EXPECT_DOUBLE_EQ(m.sample(1.0)[0], 3.0);
}

TEST(PartialKeys, ALoopWrapsEachJointOverItsOwnKeys) {
  Motion m = three_joint_motion();
  m.loop = true;
  m.period = 4.0;
  // b is set at 0 and 2 only: from 2 s it returns to key 0's value at 4 s.
  EXPECT_DOUBLE_EQ(m.sample(3.0)[1], 1.0);
  // Now a partial key is the only one that sets c late in the loop: c's seam runs from it.
  m.keys[0].set = {true, true, false};
  m.keys[0].angles[2] = 0;
  // c is set by key 2 only (-2): constant.
  EXPECT_DOUBLE_EQ(m.sample(0.5)[2], -2.0);
  EXPECT_DOUBLE_EQ(m.sample(3.5)[2], -2.0);
  EXPECT_TRUE(validate_motion(m, kJoints).empty());
}

TEST(PartialKeys, FlagsAreCanonicalSoEqualityComparesMeaning) {
  Key all_true{0.0, {1.0, 2.0}, Interpolation::Linear, {true, true}};
  normalise_key(all_true);
  EXPECT_TRUE(all_true.is_full());
  Key partial{0.0, {1.0, 2.0}, Interpolation::Linear, {false, true}};
  normalise_key(partial);
  EXPECT_EQ(partial.angles[0], 0.0);
  EXPECT_EQ(partial.set_count(2), 1u);
}

TEST(PartialKeys, ValidationNamesAJointNoKeySetsAndBadFlags) {
  Motion m = three_joint_motion();
  m.keys.erase(m.keys.begin() + 2);
  m.keys[0].set = {true, false, true};
  m.keys[0].angles[1] = 0;
  auto problems = validate_motion(m, kJoints);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "no key sets joint \"b\"");
  m = three_joint_motion();
  m.keys[1].set = {true, false};
  problems = validate_motion(m, kJoints);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("2 set flags for 3 joints"), std::string::npos) << problems[0];
  m.keys[1].set = {false, false, false};
  problems = validate_motion(m, kJoints);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("sets no joint"), std::string::npos) << problems[0];
}

// --- the file -------------------------------------------------------------------------------

Motion robot_motion_with_a_partial_key() {
  Motion m = test::three_key_motion();
  Key& key = m.keys[1];
  key.set.assign(m.joints.size(), false);
  key.set[2] = key.set[3] = true;  // l_hip_pitch and l_knee_pitch
  normalise_key(key);
  return m;
}

TEST(PartialKeysFile, Version2KeepsPartialKeysAndVersion1IsWrittenWithoutThem) {
  const Motion partial = robot_motion_with_a_partial_key();
  const std::string text = motion_to_json(partial);
  EXPECT_NE(text.find("\"version\": 2"), std::string::npos);
  const Motion back = parse_motion(text, "partial.json", test::robot_joints());
  EXPECT_EQ(back, partial);
  EXPECT_EQ(back.keys[1].set_count(back.joints.size()), 2u);
  // The key's pose object lists only the joints it sets.
  const std::size_t key1 = text.find("\"time\": 0.5");
  ASSERT_NE(key1, std::string::npos);
  const std::string key1_text = text.substr(key1, text.find('}', key1) - key1);
  EXPECT_NE(key1_text.find("l_knee_pitch"), std::string::npos);
  EXPECT_EQ(key1_text.find("r_knee_pitch"), std::string::npos);

  const std::string full = motion_to_json(test::three_key_motion());
  EXPECT_NE(full.find("\"version\": 1"), std::string::npos);
}

std::string version2_file(const std::string& keys) {
  return "{\"format\": \"sensegraph-motion\", \"version\": 2, \"name\": \"p\",\n\"keys\": [\n" +
         keys + "\n]}";
}

TEST(PartialKeysFile, BadPartialKeysAreRefusedAtTheirLine) {
  // Version 1 still requires every joint, and says that version 2 would not.
  test::expect_input_error(
      "{\"format\": \"sensegraph-motion\", \"version\": 1, \"name\": \"p\",\n\"keys\": [\n"
      "{\"time\": 0, \"pose\": " +
          test::pose_json({}, {"neck_yaw"}) + "}\n]}",
      3, "\"pose\" is missing joint \"neck_yaw\" (a version 1 key sets every joint");
  test::expect_input_error(version2_file("{\"time\": 0, \"pose\": " + test::pose_json() + "},\n" +
                                         "{\"time\": 1, \"pose\": {}}"),
                           4, "\"pose\" sets no joint");
  test::expect_input_error(
      version2_file("{\"time\": 0, \"pose\": " + test::pose_json({}, {"neck_yaw", "waist_yaw"}) +
                    "},\n" + "{\"time\": 1, \"pose\": {\"l_knee_pitch\": 10}}"),
      2, "no key sets 2 joints: \"waist_yaw\", \"neck_yaw\"");
  test::expect_input_error(version2_file("{\"time\": 0, \"pose\": " + test::pose_json() + "},\n" +
                                         "{\"time\": 1, \"pose\": {\"l_knee_pitch\": 150}}"),
                           4, "outside its limits");
}

// --- the edits ------------------------------------------------------------------------------

TEST(PartialKeyEdits, SettingAJointAPartialKeyLeftUnsetMakesItSetThere) {
  const Motion original = robot_motion_with_a_partial_key();
  const Motion edited = edited_and_undoable(original, std::make_unique<SetAngle>(1, 0, deg(10)));
  EXPECT_TRUE(edited.keys[1].sets(0));
  EXPECT_EQ(edited.keys[1].set_count(edited.joints.size()), 3u);
  EXPECT_DOUBLE_EQ(edited.sample(0.5)[0], deg(10));
}

TEST(PartialKeyEdits, UnsetJointLeavesItToInterpolation) {
  const Motion original = test::three_key_motion();
  const Motion edited = edited_and_undoable(original, std::make_unique<UnsetJoint>(1, 3));
  EXPECT_FALSE(edited.keys[1].sets(3));
  // l_knee_pitch now goes from key 0's 0 to key 2's value (-10 clamped to 0): 0 all along,
  // where key 1 had it at 20 degrees.
  EXPECT_NEAR(edited.sample(0.5)[3], 0.0, 1e-15);
  EXPECT_NEAR(original.sample(0.5)[3], deg(20), 1e-15);
}

TEST(PartialKeyEdits, UnsetJointRejections) {
  const Motion partial = robot_motion_with_a_partial_key();
  expect_rejected(partial, std::make_unique<UnsetJoint>(1, 0), "key 1 does not set \"l_hip_yaw\"");
  Motion single = partial;
  single.keys[1].set[2] = false;
  single.keys[1].angles[2] = 0;
  expect_rejected(single, std::make_unique<UnsetJoint>(1, 3),
                  "\"l_knee_pitch\" is the only joint key 1 sets; delete the key instead");
  // Two keys left: unsetting a joint in one of them leaves the other; in both, none.
  Motion two = test::three_key_motion();
  two.keys.pop_back();
  EditHistory history(two, test::robot_joints());
  history.perform(std::make_unique<UnsetJoint>(0, 5));
  expect_rejected(history.motion(), std::make_unique<UnsetJoint>(1, 5),
                  "no other key sets \"l_ankle_roll\"");
}

TEST(PartialKeyEdits, DeletingTheLastKeyThatSetsAJointIsRefused) {
  Motion m = test::three_key_motion();
  for (std::size_t k : {0u, 2u}) {
    m.keys[k].set.assign(m.joints.size(), true);
    m.keys[k].set[7] = false;  // r_hip_roll: set only by key 1
    normalise_key(m.keys[k]);
  }
  expect_rejected(m, std::make_unique<DeleteKey>(1), "no other key sets \"r_hip_roll\"");
  edited_and_undoable(m, std::make_unique<DeleteKey>(2));
}

TEST(PartialKeyEdits, MirrorMovesAPartialKeysFlagsToTheOtherSide) {
  Motion m = robot_motion_with_a_partial_key();  // key 1 sets l_hip_pitch and l_knee_pitch
  const Motion mirrored = edited_and_undoable(m, std::make_unique<MirrorKey>(1));
  const int r_knee = mirrored.joint_index("r_knee_pitch");
  const int l_knee = mirrored.joint_index("l_knee_pitch");
  EXPECT_TRUE(mirrored.keys[1].sets(static_cast<std::size_t>(r_knee)));
  EXPECT_FALSE(mirrored.keys[1].sets(static_cast<std::size_t>(l_knee)));
  EXPECT_EQ(mirrored.keys[1].angles[static_cast<std::size_t>(r_knee)],
            m.keys[1].angles[static_cast<std::size_t>(l_knee)]);
}

TEST(PartialKeyEdits, CopyGivesTheWholePoseThereAndPasteMakesTheKeyFull) {
  const Motion m = robot_motion_with_a_partial_key();
  const std::vector<double> copied = copy_pose(m, 1);
  const Eigen::VectorXd there = m.sample(0.5);
  for (std::size_t j = 0; j < copied.size(); ++j)
    EXPECT_EQ(copied[j], there[static_cast<Eigen::Index>(j)]);
  const Motion pasted =
      edited_and_undoable(m, std::make_unique<PastePose>(1, test::uniform_pose(5)));
  EXPECT_TRUE(pasted.keys[1].is_full());
}

TEST(PartialKeyEdits, InsertingAPartialKeyKeepsTheOtherJointsCurves) {
  const Motion m = test::three_key_motion();
  std::vector<bool> set(m.joints.size(), false);
  set[3] = true;
  std::vector<double> pose(m.joints.size(), 0.0);
  pose[3] = deg(60);
  const Motion edited =
      edited_and_undoable(m, std::make_unique<InsertKey>(0.25, pose, Interpolation::Linear, set));
  EXPECT_DOUBLE_EQ(edited.sample(0.25)[3], deg(60));
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    if (j == 3) continue;
    EXPECT_DOUBLE_EQ(edited.sample(0.25)[static_cast<Eigen::Index>(j)],
                     m.sample(0.25)[static_cast<Eigen::Index>(j)])
        << m.joints[j];
  }
  expect_rejected(m,
                  std::make_unique<InsertKey>(0.25, pose, Interpolation::Linear,
                                              std::vector<bool>(m.joints.size(), false)),
                  "the key sets no joint");
}

}  // namespace
}  // namespace sg
