// Edits of several keys at once, as motion authors make them in a dope sheet: move a selection
// of keys together, retime it about a pivot, paste copied keys at the playhead. Same contract
// as the edits of motion_edit.h: checked when applied, the motion unchanged on
// std::invalid_argument, revert() bitwise.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "keyframes/motion_edit.h"

namespace sg {

// Each selected key's time t becomes pivot + (t - pivot) * factor + shift; the other keys stay.
// factor 1 moves the selection by `shift` (a drag in the dope sheet); factor 0.5 about the
// first key's time plays that stretch twice as fast. Keys may pass unselected ones: all are
// re-sorted, and new_indices() says where the selected keys went, so that they stay selected.
// Rejected: an empty or out-of-range selection, factor not a positive number, a time that is
// not finite, negative, or (in a loop) not before the period, and two keys at one time.
class RetimeKeys : public MotionEdit {
 public:
  RetimeKeys(std::set<std::size_t> keys, double factor, double pivot, double shift = 0);
  // The drag's case: every selected key `shift` seconds later (earlier if negative).
  static RetimeKeys moved(std::set<std::size_t> keys, double shift) {
    return RetimeKeys(std::move(keys), 1.0, 0.0, shift);
  }
  std::string label() const override { return factor_ == 1 ? "Move keys" : "Retime keys"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;
  const std::set<std::size_t>& new_indices() const { return new_indices_; }

 private:
  std::set<std::size_t> keys_;
  double factor_, pivot_, shift_;
  std::vector<Key> old_keys_;
  std::set<std::size_t> new_indices_;
};

// Copies of the selected keys for PasteKeys, their times measured from the first one's (which
// becomes 0). Throws std::invalid_argument for an empty or out-of-range selection.
std::vector<Key> copy_keys(const Motion& motion, const std::set<std::size_t>& keys);

// Pastes keys copied by copy_keys() so that the first lands at `time` and the others keep their
// spacing. A pasted key at the time of an existing key replaces it, as a paste does in
// Blender's dope sheet. Rejected: no keys, keys for another number of joints, angles beyond the
// limits, a time that is negative or (in a loop) not before the period, and a replacement that
// leaves a joint no key sets.
class PasteKeys : public MotionEdit {
 public:
  PasteKeys(std::vector<Key> keys, double time);
  std::string label() const override { return "Paste keys"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;
  const std::set<std::size_t>& new_indices() const { return new_indices_; }

 private:
  std::vector<Key> keys_;
  double time_;
  std::vector<Key> old_keys_;
  std::set<std::size_t> new_indices_;
};

// Several edits as one undo step, applied in order and reverted in reverse: a key dragged in
// the curve editor changes its angle and its time at once. If one of them is refused, the ones
// before it are reverted and the refusal is passed on, so the motion is unchanged.
class EditGroup : public MotionEdit {
 public:
  EditGroup(std::string label, std::vector<std::unique_ptr<MotionEdit>> edits);
  std::string label() const override { return label_; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;
  MotionEdit& part(std::size_t i) { return *edits_.at(i); }

 private:
  std::string label_;
  std::vector<std::unique_ptr<MotionEdit>> edits_;
};

}  // namespace sg
