// Undo and redo for the key-frame editor. The history owns the motion being edited, so every
// change goes through an edit that can be taken back, and knows whether the motion differs
// from what was last saved.
#pragma once

#include <concepts>
#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "keyframes/motion.h"
#include "keyframes/motion_edit.h"

namespace sg {

class EditHistory {
 public:
  // limits: the robot's joints, passed to every edit (see MotionEdit::apply). max_depth: how
  // many edits can be undone, the oldest being forgotten first; 0 means no limit. The motion
  // as given counts as saved.
  explicit EditHistory(Motion motion, std::vector<JointLimit> limits = {},
                       std::size_t max_depth = 0);

  const Motion& motion() const { return motion_; }
  const std::vector<JointLimit>& limits() const { return limits_; }

  // Applies the edit and makes it the next one to undo; whatever could be redone is dropped
  // (a new edit after an undo starts a new branch). If the edit throws (std::invalid_argument
  // for bad arguments) the motion and the history are unchanged. Returns the edit, e.g. to ask
  // a MoveKey where its key went; the reference stays valid while the edit is in the history.
  template <std::derived_from<MotionEdit> Edit>
  Edit& perform(std::unique_ptr<Edit> edit) {
    Edit& performed = *edit;
    perform_edit(std::move(edit));
    return performed;
  }

  // Take back the last edit / repeat the last undone one; false if there is none.
  bool undo();
  bool redo();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  std::size_t undo_count() const { return undo_.size(); }
  std::size_t redo_count() const { return redo_.size(); }

  // Labels for "Undo Move key" / "Redo Move key"; empty if there is nothing to undo/redo.
  std::string undo_label() const;
  std::string redo_label() const;

  // Records the current state as saved. is_dirty() is true whenever the motion is not at the
  // recorded state: after edits, after undoing past it, and for good once the edits leading
  // back to it have been dropped (by a new branch or by max_depth).
  void mark_saved();
  bool is_dirty() const;

 private:
  void perform_edit(std::unique_ptr<MotionEdit> edit);

  Motion motion_;
  std::vector<JointLimit> limits_;
  std::size_t max_depth_;
  std::deque<std::unique_ptr<MotionEdit>> undo_;   // oldest first
  std::vector<std::unique_ptr<MotionEdit>> redo_;  // next to redo last
  // Number of edits on the undo stack when the motion was saved; nullopt once unreachable.
  std::optional<std::size_t> saved_at_ = 0;
};

}  // namespace sg
