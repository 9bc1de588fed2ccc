#include "keyframes/edit_history.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "fixtures.h"

namespace sg {
namespace {

using test::deg;

// Sets l_knee_pitch of key 0: a cheap edit whose effect is easy to read back.
std::unique_ptr<SetAngle> knee(double degrees) {
  return std::make_unique<SetAngle>(0, 3, deg(degrees));
}

double knee_of(const EditHistory& history) {
  return history.motion().keys[0].angles[3];
}

TEST(EditHistory, StartsEmptyAndClean) {
  EditHistory history(test::three_key_motion());
  EXPECT_EQ(history.motion(), test::three_key_motion());
  EXPECT_FALSE(history.can_undo());
  EXPECT_FALSE(history.can_redo());
  EXPECT_FALSE(history.undo());
  EXPECT_FALSE(history.redo());
  EXPECT_EQ(history.undo_label(), "");
  EXPECT_EQ(history.redo_label(), "");
  EXPECT_FALSE(history.is_dirty());
  EXPECT_EQ(history.motion(), test::three_key_motion());
}

TEST(EditHistory, UndoAndRedoWalkThroughTheEdits) {
  EditHistory history(test::three_key_motion(), test::robot_joints());
  history.perform(knee(10));
  history.perform(std::make_unique<MoveKey>(2, 2.0));
  history.perform(knee(30));
  EXPECT_EQ(history.undo_count(), 3u);
  EXPECT_EQ(knee_of(history), deg(30));
  EXPECT_EQ(history.undo_label(), "Set angle");

  ASSERT_TRUE(history.undo());
  EXPECT_EQ(knee_of(history), deg(10));
  EXPECT_EQ(history.undo_label(), "Move key");
  EXPECT_EQ(history.redo_label(), "Set angle");
  ASSERT_TRUE(history.undo());
  EXPECT_EQ(history.motion().keys[2].time, 1.25);
  ASSERT_TRUE(history.undo());
  EXPECT_EQ(history.motion(), test::three_key_motion());
  EXPECT_FALSE(history.undo());
  EXPECT_EQ(history.redo_count(), 3u);

  ASSERT_TRUE(history.redo());
  ASSERT_TRUE(history.redo());
  EXPECT_EQ(history.motion().keys[2].time, 2.0);
  EXPECT_EQ(knee_of(history), deg(10));
  ASSERT_TRUE(history.redo());
  EXPECT_EQ(knee_of(history), deg(30));
  EXPECT_FALSE(history.redo());
}

TEST(EditHistory, ANewEditDropsTheRedoBranch) {
  EditHistory history(test::three_key_motion(), test::robot_joints());
  history.perform(knee(10));
  history.perform(knee(20));
  history.undo();
  EXPECT_TRUE(history.can_redo());
  history.perform(std::make_unique<DeleteKey>(1));
  EXPECT_FALSE(history.can_redo());
  EXPECT_FALSE(history.redo());
  EXPECT_EQ(history.undo_label(), "Delete key");
  EXPECT_EQ(history.motion().keys.size(), 2u);
  EXPECT_EQ(knee_of(history), deg(10));
}

TEST(EditHistory, ARejectedEditChangesNothing) {
  EditHistory history(test::three_key_motion(), test::robot_joints());
  history.perform(knee(10));
  history.perform(knee(20));
  history.undo();
  const Motion before = history.motion();
  EXPECT_THROW(history.perform(knee(200)), std::invalid_argument);
  EXPECT_EQ(history.motion(), before);
  EXPECT_EQ(history.undo_count(), 1u);
  EXPECT_EQ(history.redo_count(), 1u);  // the redo branch survives a failed edit
  EXPECT_TRUE(history.redo());
  EXPECT_EQ(knee_of(history), deg(20));
}

TEST(EditHistory, PerformReturnsTheEdit) {
  EditHistory history(test::three_key_motion(), test::robot_joints());
  const MoveKey& move = history.perform(std::make_unique<MoveKey>(0, 1.0));
  EXPECT_EQ(move.new_index(), 1u);
  EXPECT_EQ(history.motion().keys[move.new_index()].time, 1.0);
}

TEST(EditHistory, DirtyMarkerFollowsTheSavedState) {
  EditHistory history(test::three_key_motion(), test::robot_joints());
  history.perform(knee(10));
  EXPECT_TRUE(history.is_dirty());
  history.undo();
  EXPECT_FALSE(history.is_dirty());  // back where the file was loaded
  history.redo();
  EXPECT_TRUE(history.is_dirty());
  history.mark_saved();
  EXPECT_FALSE(history.is_dirty());
  history.perform(knee(20));
  EXPECT_TRUE(history.is_dirty());
  history.undo();
  EXPECT_FALSE(history.is_dirty());
  history.undo();
  EXPECT_TRUE(history.is_dirty());  // before the save
  history.redo();
  EXPECT_FALSE(history.is_dirty());
}

TEST(EditHistory, SavedStateOnADroppedBranchIsGoneForGood) {
  EditHistory history(test::three_key_motion(), test::robot_joints());
  history.perform(knee(10));
  history.perform(knee(20));
  history.mark_saved();
  history.undo();
  history.perform(knee(30));  // same number of edits as at the save, but a different motion
  EXPECT_TRUE(history.is_dirty());
  history.undo();
  EXPECT_TRUE(history.is_dirty());
  history.redo();
  EXPECT_TRUE(history.is_dirty());
  history.mark_saved();
  EXPECT_FALSE(history.is_dirty());
}

TEST(EditHistory, DepthLimitForgetsTheOldestEdits) {
  EditHistory history(test::three_key_motion(), test::robot_joints(), 3);
  EXPECT_FALSE(history.is_dirty());
  for (int i = 1; i <= 5; ++i) history.perform(knee(10.0 * i));
  EXPECT_EQ(history.undo_count(), 3u);
  EXPECT_TRUE(history.undo());
  EXPECT_TRUE(history.undo());
  EXPECT_TRUE(history.undo());
  EXPECT_FALSE(history.undo());
  EXPECT_EQ(knee_of(history), deg(20));  // the state after edit 2, the oldest still known
  // The loaded state can no longer be reached, so the motion is modified for good.
  EXPECT_TRUE(history.is_dirty());
  EXPECT_EQ(history.redo_count(), 3u);
}

TEST(EditHistory, DepthLimitKeepsAReachableSavedState) {
  EditHistory history(test::three_key_motion(), test::robot_joints(), 2);
  history.perform(knee(10));
  history.mark_saved();
  history.perform(knee(20));
  history.perform(knee(30));  // drops edit 1; the save is now at the bottom of the stack
  history.undo();
  history.undo();
  EXPECT_FALSE(history.is_dirty());
  EXPECT_EQ(knee_of(history), deg(10));
  history.redo();
  history.perform(knee(40));  // replaces edit 3; undoing 4 and 2 still reaches the save
  history.undo();
  history.undo();
  EXPECT_FALSE(history.is_dirty());
  history.redo();
  history.redo();
  history.perform(knee(50));  // drops edit 2, and with it the way back to the save
  history.undo();
  history.undo();
  EXPECT_EQ(knee_of(history), deg(20));
  EXPECT_TRUE(history.is_dirty());
}

TEST(EditHistory, LimitsReachEveryEdit) {
  EditHistory limited(test::three_key_motion(), test::robot_joints());
  EXPECT_THROW(limited.perform(knee(-1)), std::invalid_argument);
  EditHistory unlimited(test::three_key_motion());
  unlimited.perform(knee(-1));
  EXPECT_EQ(knee_of(unlimited), deg(-1));
  EXPECT_TRUE(unlimited.limits().empty());
  EXPECT_EQ(limited.limits(), test::robot_joints());
}

}  // namespace
}  // namespace sg
