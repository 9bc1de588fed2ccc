#include "keyframes/edit_history.h"

#include <utility>

namespace sg {

EditHistory::EditHistory(Motion motion, std::vector<JointLimit> limits, std::size_t max_depth)
    : motion_(std::move(motion)), limits_(std::move(limits)), max_depth_(max_depth) {}

void EditHistory::perform_edit(std::unique_ptr<MotionEdit> edit) {
  edit->apply(motion_, limits_);  // throws before changing anything
  try {
    undo_.push_back(std::move(edit));
  } catch (...) {  // out of memory: keep motion and history in step
    edit->revert(motion_);
    throw;
  }
  // The saved state was on the branch being dropped: no sequence of undo/redo reaches it now.
  if (saved_at_ && *saved_at_ >= undo_.size()) saved_at_.reset();
  redo_.clear();
  if (max_depth_ > 0 && undo_.size() > max_depth_) {
    undo_.pop_front();
    if (saved_at_) saved_at_ = *saved_at_ == 0 ? std::nullopt : std::optional(*saved_at_ - 1);
  }
}

bool EditHistory::undo() {
  if (undo_.empty()) return false;
  redo_.reserve(redo_.size() + 1);  // so that moving the edit over cannot fail after revert
  undo_.back()->revert(motion_);
  redo_.push_back(std::move(undo_.back()));
  undo_.pop_back();
  return true;
}

bool EditHistory::redo() {
  if (redo_.empty()) return false;
  redo_.back()->apply(motion_, limits_);
  try {
    undo_.push_back(std::move(redo_.back()));
  } catch (...) {
    redo_.back()->revert(motion_);
    throw;
  }
  redo_.pop_back();
  return true;
}

std::string EditHistory::undo_label() const {
  return undo_.empty() ? "" : undo_.back()->label();
}

std::string EditHistory::redo_label() const {
  return redo_.empty() ? "" : redo_.back()->label();
}

void EditHistory::mark_saved() {
  saved_at_ = undo_.size();
}

bool EditHistory::is_dirty() const {
  return !saved_at_ || *saved_at_ != undo_.size();
}

}  // namespace sg
