// Helpers for the edit tests: perform an edit and check its undo and redo, or check that it is
// refused without a trace.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fixtures.h"
#include "keyframes/edit_history.h"
#include "keyframes/motion_edit.h"

namespace sg::test {

// Performs the edit on `original` and checks that undo gives `original` back bitwise and redo
// the edited motion; returns the edited motion.
inline Motion edited_and_undoable(const Motion& original, std::unique_ptr<MotionEdit> edit,
                                  const std::vector<JointLimit>& limits = robot_joints()) {
  EditHistory history(original, limits);
  history.perform(std::move(edit));
  const Motion edited = history.motion();
  EXPECT_NE(edited, original) << "the edit changed nothing";
  EXPECT_TRUE(history.undo());
  EXPECT_EQ(history.motion(), original);
  EXPECT_TRUE(history.redo());
  EXPECT_EQ(history.motion(), edited);
  return edited;
}

// The edit must be refused with std::invalid_argument whose message contains `why`, leaving
// the motion and the history as they were.
inline void expect_rejected(const Motion& original, std::unique_ptr<MotionEdit> edit,
                            const std::string& why,
                            const std::vector<JointLimit>& limits = robot_joints()) {
  EditHistory history(original, limits);
  try {
    history.perform(std::move(edit));
    ADD_FAILURE() << "accepted; expected \"" << why << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
  EXPECT_EQ(history.motion(), original);
  EXPECT_FALSE(history.can_undo());
}

}  // namespace sg::test
