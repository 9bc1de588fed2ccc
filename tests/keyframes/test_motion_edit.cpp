// Each edit operation: its effect, its argument checks, and exact undo/redo.
#include "keyframes/motion_edit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "edit_fixtures.h"
#include "fixtures.h"
#include "keyframes/edit_history.h"
#include "keyframes/mirror.h"

namespace sg {
namespace {

using test::deg;
using test::edited_and_undoable;
using test::expect_rejected;

double max_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

std::vector<double> times(const Motion& motion) {
  std::vector<double> result;
  for (const Key& key : motion.keys) result.push_back(key.time);
  return result;
}

// ---------------------------------------------------------------------------------------------

TEST(InsertKey, SampledPoseLeavesTheMotionUnchangedAtThatInstant) {
  const Motion original = test::three_key_motion();  // keys at 0 (cubic), 0.5 (linear), 1.25
  const Motion edited = edited_and_undoable(original, std::make_unique<InsertKey>(0.25));
  ASSERT_EQ(edited.keys.size(), 4u);
  EXPECT_EQ(edited.keys[1].time, 0.25);
  EXPECT_EQ(edited.keys[1].interp, Interpolation::Cubic);  // of the segment it split
  const Eigen::VectorXd q = original.sample(0.25);
  EXPECT_EQ(edited.keys[1].angles, std::vector<double>(q.data(), q.data() + q.size()));
}

TEST(InsertKey, SplittingALinearSegmentKeepsItsShape) {
  const Motion original = test::three_key_motion();
  EditHistory history(original, test::robot_joints());
  const InsertKey& insert = history.perform(std::make_unique<InsertKey>(0.8));
  EXPECT_EQ(insert.index(), 2u);
  EXPECT_EQ(history.motion().keys[2].interp, Interpolation::Linear);
  for (double t = 0.5; t < 1.25; t += 0.01) {
    EXPECT_LT(max_difference(history.motion().sample(t), original.sample(t)), 1e-12) << "t=" << t;
  }
}

TEST(InsertKey, GivenPoseAndInterpolationOutsideTheKeys) {
  const Motion original = test::three_key_motion();
  const std::vector<double> pose = test::uniform_pose(5);
  const Motion edited =
      edited_and_undoable(original, std::make_unique<InsertKey>(3.0, pose, Interpolation::Step));
  ASSERT_EQ(edited.keys.size(), 4u);
  EXPECT_EQ(edited.keys[3], (Key{3.0, pose, Interpolation::Step, {}}));
  EXPECT_EQ(edited.duration(), 3.0);
}

TEST(InsertKey, Rejections) {
  Motion motion = test::three_key_motion();
  expect_rejected(motion, std::make_unique<InsertKey>(0.5), "key 1 is already at 0.5 s");
  expect_rejected(motion, std::make_unique<InsertKey>(-0.1), "time -0.1 s is negative");
  expect_rejected(motion, std::make_unique<InsertKey>(NAN), "time is not finite");
  expect_rejected(
      motion, std::make_unique<InsertKey>(0.1, std::vector<double>(3, 0.0), Interpolation::Linear),
      "the pose has 3 angles for 22 joints");
  std::vector<double> bent = test::uniform_pose(0);
  bent[9] = deg(-20);
  expect_rejected(motion, std::make_unique<InsertKey>(0.1, bent, Interpolation::Linear),
                  "\"r_knee_pitch\" is -20 deg, outside its limits [0, 130] deg");
  motion.loop = true;
  motion.period = 2.0;
  expect_rejected(motion, std::make_unique<InsertKey>(2.0), "not before the loop period 2 s");
  expect_rejected(motion, std::make_unique<InsertKey>(7.5), "not before the loop period");
}

TEST(InsertKey, LoopSeamSegmentGivesTheInterpolationOfTheLastKey) {
  Motion original = test::three_key_motion();
  for (Key& key : original.keys) key.time += 0.5;  // keys at 0.5, 1.0, 1.75
  original.loop = true;
  original.period = 2.0;
  const Motion edited = edited_and_undoable(original, std::make_unique<InsertKey>(0.1));
  EXPECT_EQ(edited.keys[0].time, 0.1);
  EXPECT_EQ(edited.keys[0].interp, Interpolation::Step);  // the seam runs from the last key
  EXPECT_EQ(edited.sample(0.1), original.sample(0.1));
}

TEST(DeleteKey, RemovesAndRestores) {
  const Motion original = test::three_key_motion();
  const Motion edited = edited_and_undoable(original, std::make_unique<DeleteKey>(1));
  EXPECT_EQ(times(edited), (std::vector<double>{0.0, 1.25}));
  EXPECT_EQ(edited.keys[1], original.keys[2]);
}

TEST(DeleteKey, Rejections) {
  Motion motion = test::three_key_motion();
  expect_rejected(motion, std::make_unique<DeleteKey>(3), "no key 3 (the motion has 3)");
  motion.keys.resize(1);
  expect_rejected(motion, std::make_unique<DeleteKey>(0), "a motion needs at least one key");
}

TEST(MoveKey, BetweenItsNeighbours) {
  const Motion original = test::three_key_motion();
  EditHistory history(original, test::robot_joints());
  const MoveKey& move = history.perform(std::make_unique<MoveKey>(1, 0.7));
  EXPECT_EQ(move.new_index(), 1u);
  EXPECT_EQ(times(history.motion()), (std::vector<double>{0.0, 0.7, 1.25}));
  EXPECT_EQ(history.motion().keys[1].angles, original.keys[1].angles);
  history.undo();
  EXPECT_EQ(history.motion(), original);
}

TEST(MoveKey, PastANeighbourReSortsAndTracksTheKey) {
  const Motion original = test::three_key_motion();
  EditHistory history(original, test::robot_joints());
  const MoveKey& move = history.perform(std::make_unique<MoveKey>(0, 2.0));
  EXPECT_EQ(move.new_index(), 2u);
  const Motion& moved = history.motion();
  EXPECT_EQ(times(moved), (std::vector<double>{0.5, 1.25, 2.0}));
  EXPECT_EQ(moved.keys[2].angles, original.keys[0].angles);
  EXPECT_EQ(moved.keys[2].interp, original.keys[0].interp);
  const Motion after = moved;
  ASSERT_TRUE(history.undo());
  EXPECT_EQ(history.motion(), original);
  ASSERT_TRUE(history.redo());
  EXPECT_EQ(history.motion(), after);
}

TEST(MoveKey, Rejections) {
  Motion motion = test::three_key_motion();
  expect_rejected(motion, std::make_unique<MoveKey>(0, 1.25), "key 2 is already at 1.25 s");
  expect_rejected(motion, std::make_unique<MoveKey>(2, -1.0), "negative");
  expect_rejected(motion, std::make_unique<MoveKey>(5, 1.0), "no key 5");
  motion.loop = true;
  motion.period = 1.5;
  expect_rejected(motion, std::make_unique<MoveKey>(1, 1.5), "not before the loop period 1.5 s");
}

TEST(MoveKey, ToItsOwnTimeIsAllowed) {
  const Motion original = test::three_key_motion();
  EditHistory history(original, test::robot_joints());
  history.perform(std::make_unique<MoveKey>(1, 0.5));
  EXPECT_EQ(history.motion(), original);
  EXPECT_EQ(history.undo_label(), "Move key");
}

TEST(SetAngle, SetsOneAngle) {
  const Motion original = test::three_key_motion();
  const Motion edited = edited_and_undoable(original, std::make_unique<SetAngle>(2, 3, deg(100)));
  EXPECT_EQ(edited.keys[2].angles[3], deg(100));
  Motion expected = original;
  expected.keys[2].angles[3] = deg(100);
  EXPECT_EQ(edited, expected);
}

TEST(SetAngle, RespectsLimitsWhenGiven) {
  const Motion motion = test::three_key_motion();
  expect_rejected(motion, std::make_unique<SetAngle>(0, 3, deg(131)),
                  "Set angle: \"l_knee_pitch\" is 131 deg, outside its limits [0, 130] deg");
  expect_rejected(motion, std::make_unique<SetAngle>(0, 22, 0.0), "no joint 22");
  expect_rejected(motion, std::make_unique<SetAngle>(0, 1, INFINITY), "not finite");
  // Without limits any finite angle goes.
  const Motion unlimited =
      edited_and_undoable(motion, std::make_unique<SetAngle>(0, 3, deg(131)), {});
  EXPECT_EQ(unlimited.keys[0].angles[3], deg(131));
}

TEST(SetAngles, SetsSeveralAnglesOfOneKeyAsOneEdit) {
  const Motion original = test::three_key_motion();
  EditHistory history(original, test::robot_joints());
  history.perform(std::make_unique<SetAngles>(
      1, std::vector<std::pair<std::size_t, double>>{{3, deg(40)}, {15, deg(-20)}}, "Pose limb"));
  Motion expected = original;
  expected.keys[1].angles[3] = deg(40);
  expected.keys[1].angles[15] = deg(-20);
  EXPECT_EQ(history.motion(), expected);
  EXPECT_EQ(history.undo_label(), "Pose limb");
  EXPECT_EQ(history.undo_count(), 1u);
  EXPECT_TRUE(history.undo());
  EXPECT_EQ(history.motion(), original);
  EXPECT_TRUE(history.redo());
  EXPECT_EQ(history.motion(), expected);
}

TEST(SetAngles, RejectsAnyBadAngleAndChangesNone) {
  const Motion motion = test::three_key_motion();
  using Angles = std::vector<std::pair<std::size_t, double>>;
  expect_rejected(motion, std::make_unique<SetAngles>(0, Angles{{2, deg(5)}, {3, deg(131)}}),
                  "\"l_knee_pitch\" is 131 deg, outside its limits [0, 130] deg");
  expect_rejected(motion, std::make_unique<SetAngles>(0, Angles{{22, 0.0}}), "no joint 22");
  expect_rejected(motion, std::make_unique<SetAngles>(0, Angles{{1, 0.1}, {1, 0.2}}),
                  "is set twice");
  expect_rejected(motion, std::make_unique<SetAngles>(3, Angles{{1, 0.1}}), "no key 3");
}

TEST(InsertKey, APoseWithoutInterpolationTakesTheSegments) {
  const Motion original = test::three_key_motion();  // keys at 0 (cubic), 0.5 (linear), 1.25
  const std::vector<double> pose = test::uniform_pose(0);
  const Motion edited = edited_and_undoable(
      original, std::make_unique<InsertKey>(0.25, pose, std::string("Key from simulation")));
  ASSERT_EQ(edited.keys.size(), 4u);
  EXPECT_EQ(edited.keys[1].angles, pose);
  EXPECT_EQ(edited.keys[1].interp, Interpolation::Cubic);
  EditHistory history(original, test::robot_joints());
  history.perform(std::make_unique<InsertKey>(0.25, pose, std::string("Key from simulation")));
  EXPECT_EQ(history.undo_label(), "Key from simulation");
}

TEST(SetInterpolation, SetsTheKindOfTheSegment) {
  const Motion original = test::three_key_motion();
  const Motion edited =
      edited_and_undoable(original, std::make_unique<SetInterpolation>(1, Interpolation::Cubic));
  EXPECT_EQ(edited.keys[1].interp, Interpolation::Cubic);
  expect_rejected(original, std::make_unique<SetInterpolation>(1, static_cast<Interpolation>(9)),
                  "invalid interpolation kind 9");
}

TEST(CopyPaste, CopiesAKeyOrAnInstantAndPastesAsOneEdit) {
  const Motion original = test::three_key_motion();
  const std::vector<double> copied = copy_pose(original, 2);
  EXPECT_EQ(copied, original.keys[2].angles);
  EXPECT_THROW(copy_pose(original, 3), std::invalid_argument);
  const Motion edited = edited_and_undoable(original, std::make_unique<PastePose>(0, copied));
  EXPECT_EQ(edited.keys[0].angles, original.keys[2].angles);
  EXPECT_EQ(edited.keys[0].time, original.keys[0].time);

  const std::vector<double> between = copy_pose_at(original, 0.9);
  const Eigen::VectorXd q = original.sample(0.9);
  EXPECT_EQ(between, std::vector<double>(q.data(), q.data() + q.size()));
  const Motion pasted = edited_and_undoable(original, std::make_unique<PastePose>(1, between));
  EXPECT_EQ(pasted.keys[1].angles, between);
}

TEST(CopyPaste, PasteRejections) {
  const Motion motion = test::three_key_motion();
  expect_rejected(motion, std::make_unique<PastePose>(0, std::vector<double>(21, 0.0)),
                  "the pose has 21 angles for 22 joints");
  std::vector<double> pose = test::uniform_pose(0);
  pose[15] = deg(10);
  expect_rejected(motion, std::make_unique<PastePose>(0, pose),
                  "\"l_elbow_pitch\" is 10 deg, outside its limits [-130, 0] deg");
  pose[15] = NAN;
  expect_rejected(motion, std::make_unique<PastePose>(0, pose), "not finite");
}

// A key that is clearly lopsided, so that mirroring changes every pair.
Motion lopsided_motion() {
  Motion motion = test::three_key_motion();
  const auto set = [&](std::size_t key, const char* joint, double degrees) {
    motion.keys[key].angles[static_cast<std::size_t>(motion.joint_index(joint))] = deg(degrees);
  };
  set(1, "l_hip_roll", 30);
  set(1, "r_hip_roll", -5);
  set(1, "l_knee_pitch", 60);
  set(1, "r_knee_pitch", 10);
  set(1, "l_shoulder_roll", 80);
  set(1, "waist_yaw", 25);
  set(2, "neck_yaw", -40);
  motion.start = StartOrientation{deg(5), deg(80), deg(-30)};
  return motion;
}

TEST(Mirror, MirrorsOneKey) {
  const Motion original = lopsided_motion();
  const Motion edited = edited_and_undoable(original, std::make_unique<MirrorKey>(1));
  const auto angle = [&](const Motion& m, const char* joint) {
    return m.keys[1].angles[static_cast<std::size_t>(m.joint_index(joint))];
  };
  EXPECT_EQ(angle(edited, "r_hip_roll"), -deg(30));
  EXPECT_EQ(angle(edited, "l_hip_roll"), deg(5));
  EXPECT_EQ(angle(edited, "r_knee_pitch"), deg(60));
  EXPECT_EQ(angle(edited, "l_knee_pitch"), deg(10));
  EXPECT_EQ(angle(edited, "r_shoulder_roll"), -deg(80));
  EXPECT_EQ(angle(edited, "waist_yaw"), -deg(25));
  EXPECT_EQ(edited.keys[1].angles,
            mirror_pose(mirror_map_from_names(original.joints), original.keys[1].angles));
  EXPECT_EQ(edited.keys[2], original.keys[2]);  // other keys untouched
  EXPECT_EQ(edited.start, original.start);
}

TEST(Mirror, WholeMotionIncludingStartOrientation) {
  const Motion original = lopsided_motion();
  const Motion edited = edited_and_undoable(original, std::make_unique<MirrorMotion>());
  const MirrorMap map = mirror_map_from_names(original.joints);
  for (std::size_t i = 0; i < original.keys.size(); ++i) {
    EXPECT_EQ(edited.keys[i].angles, mirror_pose(map, original.keys[i].angles));
    EXPECT_EQ(edited.keys[i].time, original.keys[i].time);
  }
  EXPECT_EQ(edited.start, (StartOrientation{-deg(5), deg(80), deg(30)}));
}

TEST(Mirror, TwiceIsTheIdentity) {
  const Motion original = lopsided_motion();
  EditHistory history(original, test::robot_joints());
  history.perform(std::make_unique<MirrorMotion>());
  EXPECT_NE(history.motion(), original);
  history.perform(std::make_unique<MirrorMotion>());
  EXPECT_EQ(history.motion(), original);
  history.perform(std::make_unique<MirrorKey>(1));
  history.perform(std::make_unique<MirrorKey>(1));
  EXPECT_EQ(history.motion(), original);
}

TEST(Mirror, RejectsAMirroredAngleOutsideAsymmetricLimits) {
  std::vector<JointLimit> limits = test::robot_joints();
  limits[7].lower = deg(-20);  // r_hip_roll can no longer mirror l_hip_roll = 30
  const Motion motion = lopsided_motion();
  expect_rejected(motion, std::make_unique<MirrorKey>(1),
                  "\"r_hip_roll\" is -30 deg, outside its limits [-20, 25] deg", limits);
  expect_rejected(motion, std::make_unique<MirrorMotion>(), "\"r_hip_roll\"", limits);
  expect_rejected(motion, std::make_unique<MirrorKey>(4), "no key 4", limits);
}

TEST(ShiftKeys, OpensAGapAndUndoesExactly) {
  Motion original = test::three_key_motion();
  original.keys[1].time = 0.7;  // 0.7 + 0.1 - 0.1 != 0.7 in floating point
  const Motion edited = edited_and_undoable(original, std::make_unique<ShiftKeys>(1, 0.1));
  EXPECT_EQ(times(edited), (std::vector<double>{0.0, 0.7 + 0.1, 1.25 + 0.1}));
  EXPECT_EQ(edited.keys[1].angles, original.keys[1].angles);
}

TEST(ShiftKeys, ClosesAGapOrMovesEverything) {
  const Motion original = test::three_key_motion();
  const Motion closed = edited_and_undoable(original, std::make_unique<ShiftKeys>(2, -0.5));
  EXPECT_EQ(times(closed), (std::vector<double>{0.0, 0.5, 0.75}));
  const Motion later = edited_and_undoable(original, std::make_unique<ShiftKeys>(0, 1.0));
  EXPECT_EQ(times(later), (std::vector<double>{1.0, 1.5, 2.25}));
}

TEST(ShiftKeys, Rejections) {
  Motion motion = test::three_key_motion();
  expect_rejected(motion, std::make_unique<ShiftKeys>(1, -0.5),
                  "key 1 would no longer come after key 0");
  expect_rejected(motion, std::make_unique<ShiftKeys>(0, -0.1), "before the start");
  expect_rejected(motion, std::make_unique<ShiftKeys>(3, 0.1), "no key 3");
  expect_rejected(motion, std::make_unique<ShiftKeys>(0, NAN), "not finite");
  motion.loop = true;
  motion.period = 1.5;
  expect_rejected(motion, std::make_unique<ShiftKeys>(2, 0.25),
                  "the last key would be at 1.5 s, not before the loop period 1.5 s");
}

TEST(ScaleTiming, ScalesKeysAndPeriod) {
  Motion original = test::three_key_motion();
  original.loop = true;
  original.period = 1.5;
  const Motion edited = edited_and_undoable(original, std::make_unique<ScaleTiming>(1.0 / 3.0));
  const double third = 1.0 / 3.0;
  EXPECT_EQ(times(edited), (std::vector<double>{0.0, 0.5 * third, 1.25 * third}));
  EXPECT_EQ(edited.period, 1.5 * third);
  EXPECT_LT(max_difference(edited.sample(0.9 * third), original.sample(0.9)), 1e-12);
}

TEST(ScaleTiming, Rejections) {
  const Motion motion = test::three_key_motion();
  expect_rejected(motion, std::make_unique<ScaleTiming>(0.0), "not a positive number");
  expect_rejected(motion, std::make_unique<ScaleTiming>(-2.0), "not a positive number");
  expect_rejected(motion, std::make_unique<ScaleTiming>(NAN), "not a positive number");
  expect_rejected(motion, std::make_unique<ScaleTiming>(1.5e308), "key 2 time would not be finite");
  // So small that the first two key times both round to zero.
  expect_rejected(motion, std::make_unique<ScaleTiming>(std::numeric_limits<double>::denorm_min()),
                  "key 1 would no longer come after key 0");
}

TEST(SetLoop, TurnsLoopingOnAndOff) {
  const Motion original = test::three_key_motion();
  const Motion looping = edited_and_undoable(original, std::make_unique<SetLoop>(true, 2.0));
  EXPECT_TRUE(looping.loop);
  EXPECT_EQ(looping.period, 2.0);
  const Motion stopped = edited_and_undoable(looping, std::make_unique<SetLoop>(false, 5.0));
  EXPECT_FALSE(stopped.loop);
  EXPECT_EQ(stopped.period, 0.0);  // a motion that does not loop has no period
  EXPECT_EQ(stopped, original);
  const Motion longer = edited_and_undoable(looping, std::make_unique<SetLoop>(true, 3.0));
  EXPECT_EQ(longer.period, 3.0);
}

TEST(SetLoop, Rejections) {
  const Motion motion = test::three_key_motion();
  expect_rejected(motion, std::make_unique<SetLoop>(true, 1.25),
                  "period 1.25 s must be greater than the last key's time 1.25 s");
  expect_rejected(motion, std::make_unique<SetLoop>(true, -1.0), "not a positive number");
  expect_rejected(motion, std::make_unique<SetLoop>(true, INFINITY), "not a positive number");
}

TEST(Edits, KeepAValidMotionValid) {
  // A long editing session through every operation: the result must still pass validation.
  EditHistory history(lopsided_motion(), test::robot_joints());
  history.perform(std::make_unique<InsertKey>(0.25));
  history.perform(std::make_unique<MoveKey>(0, 1.6));
  history.perform(std::make_unique<SetAngle>(1, 3, deg(120)));
  history.perform(std::make_unique<SetInterpolation>(2, Interpolation::Cubic));
  history.perform(std::make_unique<PastePose>(0, copy_pose_at(history.motion(), 0.3)));
  history.perform(std::make_unique<MirrorMotion>());
  history.perform(std::make_unique<ShiftKeys>(1, 0.05));
  history.perform(std::make_unique<ScaleTiming>(1.5));
  history.perform(std::make_unique<SetLoop>(true, 3.0));
  history.perform(std::make_unique<DeleteKey>(2));
  EXPECT_TRUE(validate_motion(history.motion(), test::robot_joints()).empty())
      << ::testing::PrintToString(validate_motion(history.motion(), test::robot_joints()));
  while (history.undo()) {
  }
  EXPECT_EQ(history.motion(), lopsided_motion());
}

}  // namespace
}  // namespace sg
