// The editor's state: selection by joint name and key, edits through the undo history, the
// selection kept valid through undo, and one-line errors that change nothing.
#include <gtest/gtest.h>

#include "app/gui/editor.h"
#include "keyframes/angle_units.h"
#include "keyframes/io/input_error.h"
#include "tests/core/robot_fixture.h"

namespace sg {
namespace {

Editor crawl_editor() {
  const auto limits = test::humanoid().joint_limits();
  return Editor(MotionDocument(test::crawl_motion(), limits, ""), limits);
}

TEST(Editor, SelectsByJointNameAndKeyAndSetsTheAngleUndoably) {
  Editor ed = crawl_editor();
  const std::size_t j = ed.joint_index("l_shoulder_pitch");
  const double before = ed.motion().keys[3].angles[j];
  ed.select("l_shoulder_pitch", 3);
  EXPECT_EQ(ed.selected_key(), 3u);
  EXPECT_EQ(ed.selected_joint(), static_cast<int>(j));
  EXPECT_DOUBLE_EQ(ed.playhead(), ed.motion().keys[3].time);  // selecting moves the playhead
  ed.set_selected_angle("l_shoulder_pitch", -60);
  EXPECT_DOUBLE_EQ(ed.motion().keys[3].angles[j], degrees_to_radians(-60));
  EXPECT_TRUE(ed.document().dirty());
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.motion().keys[3].angles[j], before);
  EXPECT_FALSE(ed.document().dirty());
  EXPECT_TRUE(ed.redo());
  EXPECT_DOUBLE_EQ(ed.motion().keys[3].angles[j], degrees_to_radians(-60));
}

TEST(Editor, BadSelectionsAndAnglesAreErrorsThatChangeNothing) {
  Editor ed = crawl_editor();
  try {
    ed.select("l_shoulder_pich", 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("did you mean \"l_shoulder_pitch\""), std::string::npos);
  }
  EXPECT_THROW(ed.select("l_shoulder_pitch", 99), InputError);
  EXPECT_FALSE(ed.selected_key());
  EXPECT_THROW(ed.set_selected_angle("l_shoulder_pitch", 10), std::invalid_argument);  // no key
  ed.select("l_knee_pitch", 0);
  const Motion before = ed.motion();
  EXPECT_THROW(ed.set_selected_angle("l_knee_pitch", 300), std::invalid_argument);  // limits
  EXPECT_EQ(ed.motion(), before);
  EXPECT_FALSE(ed.document().history().can_undo());
}

// What the viewport's edits land on: the key shown at the playhead, else a new key there.
TEST(Editor, AnglesPosedAtThePlayheadGoToTheKeyShownOrANewKey) {
  Editor ed = crawl_editor();
  const Motion before = ed.motion();
  const std::size_t knee = ed.joint_index("l_knee_pitch"), elbow = ed.joint_index("l_elbow_pitch");
  ed.select("l_knee_pitch", 2);
  EXPECT_EQ(ed.key_at_playhead(), 2u);
  EXPECT_EQ(ed.set_angles_at_playhead({{knee, 1.0}, {elbow, -0.5}}, "Reach with l_shin"), 2u);
  EXPECT_EQ(ed.motion().keys[2].angles[knee], 1.0);
  EXPECT_EQ(ed.motion().keys[2].angles[elbow], -0.5);
  EXPECT_EQ(ed.document().history().undo_count(), 1u);
  EXPECT_EQ(ed.document().history().undo_label(), "Reach with l_shin");
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.motion(), before);

  // The selected key elsewhere in time is not the one shown: the key at the playhead is.
  ed.select_key(5);
  ed.set_playhead(before.keys[7].time);
  EXPECT_EQ(ed.key_at_playhead(), 7u);
  // Between keys: a new key there, q(t) with the posed angle, selected; one undo removes it.
  const double t = 0.5 * (before.keys[3].time + before.keys[4].time);
  ed.set_playhead(t);
  EXPECT_FALSE(ed.key_at_playhead());
  const Eigen::VectorXd q = before.sample(t);
  const std::size_t k = ed.set_angles_at_playhead({{knee, 0.7}}, "Turn l_knee_pitch");
  EXPECT_EQ(k, 4u);
  EXPECT_EQ(ed.selected_key(), 4u);
  ASSERT_EQ(ed.motion().keys.size(), before.keys.size() + 1);
  EXPECT_EQ(ed.motion().keys[4].time, t);
  for (std::size_t j = 0; j < ed.motion().joints.size(); ++j)
    EXPECT_EQ(ed.motion().keys[4].angles[j], j == knee ? 0.7 : q[static_cast<Eigen::Index>(j)]);
  EXPECT_EQ(ed.document().history().undo_count(), 1u);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.motion(), before);
  // An angle beyond the limits changes nothing.
  ed.select("l_knee_pitch", 2);
  EXPECT_THROW(ed.set_angles_at_playhead({{knee, 5.0}}, "Turn l_knee_pitch"),
               std::invalid_argument);
  EXPECT_EQ(ed.motion(), before);
}

// Several joints dragged at once show in the preview, and clearing them shows the motion.
TEST(Editor, DraggedAnglesShowInThePreview) {
  Editor ed = crawl_editor();
  ed.select("l_knee_pitch", 2);
  const std::vector<double> shown = ed.preview_pose();
  ed.set_dragged_angles({{1, 0.25}, {3, 0.5}});
  std::vector<double> want = shown;
  want[1] = 0.25;
  want[3] = 0.5;
  EXPECT_EQ(ed.preview_pose(), want);
  ed.set_dragged_angle(std::make_pair(std::size_t{3}, 0.1));
  want = shown;
  want[3] = 0.1;
  EXPECT_EQ(ed.preview_pose(), want);
  ed.set_dragged_angles({});
  EXPECT_EQ(ed.preview_pose(), shown);
}

TEST(Editor, JointsCanBeNamedByIndex) {
  Editor ed = crawl_editor();
  EXPECT_EQ(ed.joint_index("0"), 0u);
  EXPECT_EQ(ed.joint_index(ed.motion().joints[5]), 5u);
  EXPECT_THROW(ed.joint_index("999"), InputError);
}

TEST(Editor, InsertSelectsTheNewKeyAndDeleteTakesTheSelection) {
  Editor ed = crawl_editor();
  const std::size_t n = ed.motion().keys.size();
  const std::size_t k = ed.insert_key(0.05);
  EXPECT_EQ(ed.motion().keys.size(), n + 1);
  EXPECT_EQ(ed.selected_key(), k);
  EXPECT_DOUBLE_EQ(ed.motion().keys[k].time, 0.05);
  ed.delete_selected();
  EXPECT_EQ(ed.motion().keys.size(), n);
  // Box selection deletes every selected key; undo brings them back one by one.
  ed.select_keys({1, 2, 3});
  ed.delete_selected();
  EXPECT_EQ(ed.motion().keys.size(), n - 3);
  ed.undo();
  ed.undo();
  ed.undo();
  EXPECT_EQ(ed.motion(), test::crawl_motion());
}

TEST(Editor, UndoKeepsTheSelectionInRange) {
  Editor ed = crawl_editor();
  const std::size_t k = ed.insert_key(ed.motion().period - 0.01);  // the last key
  ed.select_key(k);
  ed.undo();
  ASSERT_TRUE(ed.selected_key());
  EXPECT_LT(*ed.selected_key(), ed.motion().keys.size());
}

TEST(Editor, MovingAKeyKeepsItSelectedWhereItLands) {
  Editor ed = crawl_editor();
  const Key moved = ed.motion().keys[1];
  ed.move_key(1, ed.motion().keys[4].time + 0.01);
  ASSERT_TRUE(ed.selected_key());
  EXPECT_EQ(ed.motion().keys[*ed.selected_key()].angles, moved.angles);
}

TEST(Editor, ArrowsStepThroughTheKeysAndWrapInALoop) {
  Editor ed = crawl_editor();
  ed.set_playhead(0);
  ed.step_key(+1);
  EXPECT_EQ(ed.selected_key(), 1u);
  ed.step_key(-1);
  EXPECT_EQ(ed.selected_key(), 0u);
  ed.step_key(-1);  // before the first key of a loop: the last one
  EXPECT_EQ(ed.selected_key(), ed.motion().keys.size() - 1);
}

TEST(Editor, CopyAndPasteAPose) {
  Editor ed = crawl_editor();
  ed.select_key(2);
  ed.copy_pose();
  ed.select_key(5);
  ed.paste_pose();
  EXPECT_EQ(ed.motion().keys[5].angles, ed.motion().keys[2].angles);
  ed.undo();
  EXPECT_EQ(ed.motion().keys[5].angles, test::crawl_motion().keys[5].angles);
}

TEST(Editor, ADraggedSliderShowsInThePreviewBeforeItIsAnEdit) {
  Editor ed = crawl_editor();
  ed.select_key(0);
  ed.set_dragged_angle(std::make_pair(std::size_t{4}, 0.5));
  EXPECT_DOUBLE_EQ(ed.preview_pose()[4], 0.5);
  EXPECT_NE(ed.motion().keys[0].angles[4], 0.5);
  ed.set_dragged_angle(std::nullopt);
  EXPECT_DOUBLE_EQ(ed.preview_pose()[4], ed.motion().keys[0].angles[4]);
}

TEST(Editor, TheLoopSwitchGivesAPeriodAfterTheLastKey) {
  Editor ed = crawl_editor();
  const double period = ed.motion().period;
  ed.set_looping(false);
  EXPECT_FALSE(ed.motion().loop);
  ed.set_looping(true);
  EXPECT_TRUE(ed.motion().loop);
  EXPECT_NEAR(ed.motion().period, ed.motion().keys.back().time + 0.2, 1e-12);
  ed.undo();
  ed.undo();
  EXPECT_DOUBLE_EQ(ed.motion().period, period);
}

TEST(Editor, ANewMotionHasOneKeyWithinTheLimits) {
  const auto limits = test::humanoid().joint_limits();
  const Motion m = new_motion(limits);
  ASSERT_EQ(m.keys.size(), 1u);
  ASSERT_EQ(m.joints.size(), limits.size());
  for (std::size_t j = 0; j < limits.size(); ++j) {
    EXPECT_GE(m.keys[0].angles[j], limits[j].lower);
    EXPECT_LE(m.keys[0].angles[j], limits[j].upper);
  }
}

TEST(Editor, InsertAtThePlayheadOnAKeyGoesANudgeLaterAndSaysSo) {
  Editor ed = crawl_editor();
  ed.select_key(2);  // the playhead is on key 2 now
  const double t = ed.motion().keys[2].time;
  const std::size_t before = ed.motion().keys.size();
  const Editor::Inserted inserted = ed.insert_key_at_playhead();
  EXPECT_TRUE(inserted.nudged);
  EXPECT_EQ(inserted.key, 3u);
  EXPECT_NEAR(ed.motion().keys[3].time, t + kInsertNudge, 1e-9);
  EXPECT_EQ(ed.motion().keys.size(), before + 1);
  // Off a key, the key goes at the playhead itself.
  ed.set_playhead(t + 0.05);
  EXPECT_FALSE(ed.insert_key_at_playhead().nudged);
  // On a key whose nudge is taken too: a message that says what to do, and nothing changes.
  ed.set_playhead(t);
  const Motion motion = ed.motion();
  try {
    ed.insert_key_at_playhead();
    FAIL() << "inserted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is taken too; move the playhead"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(ed.motion(), motion);
}

TEST(Editor, DraggingASelectionMovesEveryKeyOfItInOneUndoStep) {
  Editor ed = crawl_editor();
  const Motion original = ed.motion();
  ed.select_keys({1, 2, 3});
  ed.move_selected_keys(0.04);
  for (std::size_t k : {1u, 2u, 3u})
    EXPECT_NEAR(ed.motion().keys[k].time, original.keys[k].time + 0.04, 1e-12);
  EXPECT_EQ(ed.motion().keys[4].time, original.keys[4].time);
  EXPECT_EQ(ed.selected_keys(), (std::set<std::size_t>{1, 2, 3}));
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.motion(), original);
}

TEST(Editor, CopiedKeysPasteAtThePlayheadAsARangeAndRetimeScalesIt) {
  Editor ed = crawl_editor();
  const Motion original = ed.motion();
  ASSERT_TRUE(original.loop);
  ed.select_keys({0, 1});
  ed.copy_pose();
  ASSERT_EQ(ed.copied_key_count(), 2u);
  // Into a loop made a second longer, after its last key.
  ed.set_loop(true, original.period + 1.0);
  const double end = original.period;
  ed.set_playhead(end + 0.3);
  ed.paste_keys();
  const std::size_t n = original.keys.size();
  ASSERT_EQ(ed.motion().keys.size(), n + 2);
  EXPECT_DOUBLE_EQ(ed.motion().keys[n].time, end + 0.3);
  EXPECT_DOUBLE_EQ(ed.motion().keys[n + 1].time,
                   end + 0.3 + original.keys[1].time - original.keys[0].time);
  EXPECT_EQ(ed.motion().keys[n + 1].angles, original.keys[1].angles);
  EXPECT_EQ(ed.selected_keys(), (std::set<std::size_t>{n, n + 1}));
  // The pasted range twice as slow, about its first key.
  const double gap = ed.motion().keys[n + 1].time - ed.motion().keys[n].time;
  ed.retime_selected(2.0, ed.selection_start());
  EXPECT_DOUBLE_EQ(ed.motion().keys[n + 1].time - ed.motion().keys[n].time, 2 * gap);
  EXPECT_EQ(ed.document().history().undo_label(), "Retime keys");
}

TEST(Editor, AKeyCanLeaveAJointToInterpolationAndTakeItBack) {
  Editor ed = crawl_editor();
  const std::size_t knee = ed.joint_index("l_knee_pitch");
  const double at_key = ed.motion().keys[2].angles[knee];
  ed.set_joint_keyed(2, knee, false);
  EXPECT_FALSE(ed.motion().keys[2].sets(knee));
  EXPECT_TRUE(ed.motion().has_partial_keys());
  // Keyed again, at the angle the curve has there now (not the old one).
  const double interpolated =
      ed.motion().sample(ed.motion().keys[2].time)[static_cast<Eigen::Index>(knee)];
  ed.set_joint_keyed(2, knee, true);
  EXPECT_TRUE(ed.motion().keys[2].is_full());
  EXPECT_EQ(ed.motion().keys[2].angles[knee], interpolated);
  EXPECT_TRUE(ed.undo());
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.motion().keys[2].angles[knee], at_key);
  // A key for one joint at the playhead, between two keys.
  ed.set_playhead(0.5 * (ed.motion().keys[1].time + ed.motion().keys[2].time));
  const Eigen::VectorXd before = ed.motion().sample(ed.playhead());
  const Editor::Inserted inserted = ed.insert_joint_key_at_playhead(knee);
  EXPECT_EQ(ed.motion().keys[inserted.key].set_count(ed.motion().joints.size()), 1u);
  EXPECT_TRUE((ed.motion().sample(ed.playhead()) - before).isZero(1e-12));
}

TEST(Editor, ACurvePointDragMovesTheAngleAndTheTimeInOneUndoStep) {
  Editor ed = crawl_editor();
  const Motion original = ed.motion();
  const std::size_t knee = ed.joint_index("l_knee_pitch");
  const double t = 0.5 * (original.keys[3].time + original.keys[4].time);
  const std::size_t k = ed.set_key_point(3, knee, t, degrees_to_radians(50));
  EXPECT_EQ(k, 3u);
  EXPECT_EQ(ed.motion().keys[3].time, t);
  EXPECT_DOUBLE_EQ(ed.motion().keys[3].angles[knee], degrees_to_radians(50));
  EXPECT_EQ(ed.selected_key(), 3u);
  EXPECT_EQ(ed.document().history().undo_label(), "Move key point");
  EXPECT_TRUE(ed.undo());
  EXPECT_EQ(ed.motion(), original);
  // Onto another key's time: refused whole, the angle too.
  EXPECT_THROW(ed.set_key_point(3, knee, original.keys[4].time, degrees_to_radians(50)),
               std::invalid_argument);
  EXPECT_EQ(ed.motion(), original);
}

}  // namespace
}  // namespace sg
