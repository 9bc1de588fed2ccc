// Moving, retiming and pasting a selection of keys as one undoable edit.
#include "keyframes/key_range_edit.h"

#include <gtest/gtest.h>

#include "edit_fixtures.h"
#include "fixtures.h"

namespace sg {
namespace {

using test::edited_and_undoable;
using test::expect_rejected;

// Keys at 0, 0.5, 1.25 and 2 s.
Motion four_key_motion() {
  Motion m = test::three_key_motion();
  m.keys.push_back(Key{2.0, test::uniform_pose(5), Interpolation::Linear, {}});
  return m;
}

std::vector<double> times(const Motion& m) {
  std::vector<double> t;
  for (const Key& key : m.keys) t.push_back(key.time);
  return t;
}

TEST(RetimeKeys, MovesASelectionTogetherAndKeepsTheirPoses) {
  const Motion m = four_key_motion();
  RetimeKeys* edit = nullptr;
  auto owned = std::make_unique<RetimeKeys>(RetimeKeys::moved({1, 2}, 0.25));
  edit = owned.get();
  EditHistory history(m, test::robot_joints());
  history.perform(std::move(owned));
  EXPECT_EQ(times(history.motion()), (std::vector<double>{0.0, 0.75, 1.5, 2.0}));
  EXPECT_EQ(history.motion().keys[1].angles, m.keys[1].angles);
  EXPECT_EQ(edit->new_indices(), (std::set<std::size_t>{1, 2}));
  EXPECT_EQ(edit->label(), "Move keys");
  ASSERT_TRUE(history.undo());
  EXPECT_EQ(history.motion(), m);
}

TEST(RetimeKeys, ASelectionMayPassOtherKeysAndIsTrackedThere) {
  const Motion m = four_key_motion();
  EditHistory history(m, test::robot_joints());
  const auto& edit = history.perform(std::make_unique<RetimeKeys>(RetimeKeys::moved({0, 1}, 1.6)));
  // 0 -> 1.6 and 0.5 -> 2.1 pass the keys at 1.25 and 2.
  EXPECT_EQ(times(history.motion()), (std::vector<double>{1.25, 1.6, 2.0, 2.1}));
  EXPECT_EQ(edit.new_indices(), (std::set<std::size_t>{1, 3}));
  EXPECT_EQ(history.motion().keys[1].angles, m.keys[0].angles);
}

TEST(RetimeKeys, ScalesARangeAboutAPivot) {
  const Motion m = four_key_motion();
  // Keys 1..3 twice as slow about key 1's time: 0.5, 2.0, 3.5.
  const Motion slow = edited_and_undoable(
      m, std::make_unique<RetimeKeys>(std::set<std::size_t>{1, 2, 3}, 2.0, 0.5));
  EXPECT_EQ(times(slow), (std::vector<double>{0.0, 0.5, 2.0, 3.5}));
  const Motion fast = edited_and_undoable(
      m, std::make_unique<RetimeKeys>(std::set<std::size_t>{0, 1, 2, 3}, 0.5, 0.0));
  EXPECT_EQ(times(fast), (std::vector<double>{0.0, 0.25, 0.625, 1.0}));
  EXPECT_EQ(RetimeKeys({1}, 0.5, 0).label(), "Retime keys");
}

TEST(RetimeKeys, Rejections) {
  const Motion m = four_key_motion();
  expect_rejected(m, std::make_unique<RetimeKeys>(RetimeKeys::moved({1}, 0.75)),
                  "key 1 would land at 1.25 s, where key 2 is");
  expect_rejected(m, std::make_unique<RetimeKeys>(RetimeKeys::moved({0, 1}, -0.1)),
                  "Move keys: key 0: time -0.1 s is negative");
  expect_rejected(m, std::make_unique<RetimeKeys>(RetimeKeys::moved({}, 0.1)), "no keys selected");
  expect_rejected(m, std::make_unique<RetimeKeys>(RetimeKeys::moved({4}, 0.1)), "no key 4");
  expect_rejected(m, std::make_unique<RetimeKeys>(std::set<std::size_t>{1}, 0.0, 0.0),
                  "is not a positive number");
  Motion loop = m;
  loop.loop = true;
  loop.period = 2.4;
  expect_rejected(loop, std::make_unique<RetimeKeys>(RetimeKeys::moved({3}, 0.4)),
                  "is not before the loop period 2.4 s");
}

TEST(PasteKeys, DuplicatesARangeAtATimeKeepingItsSpacing) {
  const Motion m = four_key_motion();
  const std::vector<Key> copied = copy_keys(m, {1, 2});
  EXPECT_EQ(copied[0].time, 0.0);
  EXPECT_EQ(copied[1].time, 0.75);
  EditHistory history(m, test::robot_joints());
  const auto& edit = history.perform(std::make_unique<PasteKeys>(copied, 3.0));
  EXPECT_EQ(times(history.motion()), (std::vector<double>{0.0, 0.5, 1.25, 2.0, 3.0, 3.75}));
  EXPECT_EQ(edit.new_indices(), (std::set<std::size_t>{4, 5}));
  EXPECT_EQ(history.motion().keys[5].angles, m.keys[2].angles);
  EXPECT_EQ(history.motion().keys[5].interp, m.keys[2].interp);
  ASSERT_TRUE(history.undo());
  EXPECT_EQ(history.motion(), m);
}

TEST(PasteKeys, APastedKeyAtAnExistingKeysTimeReplacesIt) {
  const Motion m = four_key_motion();
  const Motion pasted = edited_and_undoable(m, std::make_unique<PasteKeys>(copy_keys(m, {0}), 2.0));
  EXPECT_EQ(times(pasted), times(m));
  EXPECT_EQ(pasted.keys[3].angles, m.keys[0].angles);
}

TEST(PasteKeys, Rejections) {
  Motion m = four_key_motion();
  expect_rejected(m, std::make_unique<PasteKeys>(std::vector<Key>{}, 1.0), "nothing copied yet");
  expect_rejected(m, std::make_unique<PasteKeys>(copy_keys(m, {0}), -1.0), "is negative");
  m.loop = true;
  m.period = 2.4;
  expect_rejected(m, std::make_unique<PasteKeys>(copy_keys(m, {1, 2}), 1.8),
                  "copied key 1: time 2.55 s is not before the loop period 2.4 s");
  Key bad = m.keys[0];
  bad.angles[3] = test::deg(170);  // l_knee_pitch beyond 130
  expect_rejected(m, std::make_unique<PasteKeys>(std::vector<Key>{bad}, 1.0), "outside its limits");
  // A partial key replacing the only key that sets a joint.
  Motion sparse = four_key_motion();
  for (std::size_t k = 1; k < 4; ++k) {
    sparse.keys[k].set.assign(sparse.joints.size(), true);
    sparse.keys[k].set[0] = false;
    normalise_key(sparse.keys[k]);
  }
  expect_rejected(sparse, std::make_unique<PasteKeys>(copy_keys(sparse, {1}), 0.0),
                  "no other key sets \"l_hip_yaw\"");
}

TEST(EditGroup, AppliesItsEditsAsOneUndoStepOrNoneOfThem) {
  const Motion m = four_key_motion();
  std::vector<std::unique_ptr<MotionEdit>> parts;
  parts.push_back(std::make_unique<SetAngle>(1, 3, test::deg(40)));
  parts.push_back(std::make_unique<MoveKey>(1, 0.6));
  const Motion edited =
      edited_and_undoable(m, std::make_unique<EditGroup>("Move key point", std::move(parts)));
  EXPECT_EQ(edited.keys[1].time, 0.6);
  EXPECT_EQ(edited.keys[1].angles[3], test::deg(40));
  // The second part refused: the first is reverted with it.
  std::vector<std::unique_ptr<MotionEdit>> bad;
  bad.push_back(std::make_unique<SetAngle>(1, 3, test::deg(40)));
  bad.push_back(std::make_unique<MoveKey>(1, 1.25));
  expect_rejected(m, std::make_unique<EditGroup>("Move key point", std::move(bad)),
                  "key 2 is already at 1.25 s");
}

}  // namespace
}  // namespace sg
