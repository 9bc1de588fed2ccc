// The key-frame editor's state without any drawing: the open document (MotionDocument), the
// selected keys and joint, the playhead, the pose clipboard. Every change to the motion is an
// undoable edit performed through the document's EditHistory. The panels and the headless
// script call the same functions, so a script does exactly what a click does.
//
// Errors (an unknown joint, a key out of range, an angle beyond the joint's limits) throw
// InputError or std::invalid_argument with a one-line reason and change nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/gui/motion_document.h"

namespace sg {

class Editor {
 public:
  Editor(MotionDocument document, std::vector<JointLimit> limits);

  MotionDocument& document() { return document_; }
  const MotionDocument& document() const { return document_; }
  const Motion& motion() const { return document_.motion(); }
  const std::vector<JointLimit>& limits() const { return limits_; }
  // Replaces the document (open, recover); the selection starts over.
  void replace_document(MotionDocument document);
  // Tells one open document from the next: a new value on every replace_document(). UI state
  // that belongs to a document (a drag, a dialog's path) ends when this changes.
  std::uint64_t document_id() const { return document_id_; }

  // Selection: one primary key (what the pose panel edits) plus, for box selection, a set.
  std::optional<std::size_t> selected_key() const { return key_; }
  const std::set<std::size_t>& selected_keys() const { return keys_; }
  int selected_joint() const { return joint_; }
  void select_key(std::size_t key, bool add_to_selection = false);
  // The script's `select JOINT KEY`: by joint name (or 0-based index) and key index.
  void select(const std::string& joint, double key);
  void select_joint(int joint);
  void select_keys(std::set<std::size_t> keys);  // box selection; the first becomes primary
  void clear_selection();
  // The keys right before / after the playhead (arrow keys), selected.
  void step_key(int direction);

  // The scrub time, seconds in [0, duration].
  double playhead() const { return playhead_; }
  void set_playhead(double t);
  double timeline_end() const;  // the period of a loop, else the last key time (at least 1 s)

  // Edits (undoable).
  void set_angle(std::size_t key, std::size_t joint, double radians);
  // The script's `set JOINT DEGREES` on the selected key.
  void set_selected_angle(const std::string& joint, double degrees);
  std::size_t insert_key(double time);  // returns the new key's index, which is selected
  // Insert at the playhead (the Insert key, the button). Selecting a key puts the playhead on
  // it, so a plain insert there would nearly always be refused: a key already at the playhead
  // gets the new one a nudge (kInsertNudge) later, if that time is free and inside the motion.
  struct Inserted {
    std::size_t key;
    bool nudged;  // the key went kInsertNudge after the playhead
  };
  Inserted insert_key_at_playhead();
  // A partial key at the playhead that sets only `joint`, at its angle there (nudged likewise).
  Inserted insert_joint_key_at_playhead(std::size_t joint);
  // A partial key stops (or starts) setting a joint: the joint is then interpolated across it.
  void unset_joint(std::size_t key, std::size_t joint);
  void set_joint_keyed(std::size_t key, std::size_t joint, bool keyed);
  void delete_selected();  // every selected key, one undo step each
  void move_key(std::size_t key, double time);
  // The curve editor's drag of a key's point: the joint's angle there and the key's time, one
  // undo step; the key stays selected where it lands. Returns its new index.
  std::size_t set_key_point(std::size_t key, std::size_t joint, double time, double radians);
  // The selected keys `shift` seconds later (a drag of a selection): one undo step, and they
  // stay selected where they land.
  void move_selected_keys(double shift);
  // The selected keys' timing scaled by factor about `pivot` (seconds): one undo step.
  void retime_selected(double factor, double pivot);
  // The first selected key's time: the retime's default pivot.
  double selection_start() const;
  void set_interpolation(std::size_t key, Interpolation interp);
  void set_loop(bool loop, double period);
  // The loop switch: looping gets a period 0.2 s after the last key (then editable).
  void set_looping(bool loop);
  // Ctrl+C: the pose of the selected key (or q(playhead) without one), and the selected keys.
  void copy_pose();
  void paste_pose();  // Ctrl+V: the pose onto the selected key
  bool has_clipboard() const { return !clipboard_.empty(); }
  // Ctrl+Shift+V: the copied keys at the playhead, their spacing kept (copy, move the
  // playhead, paste: a range duplicated); they become the selection.
  void paste_keys();
  bool has_copied_keys() const { return !copied_keys_.empty(); }
  std::size_t copied_key_count() const { return copied_keys_.size(); }
  void mirror_key();
  void mirror_motion();
  void scale_timing(double factor);

  bool undo();
  bool redo();

  // The joint's index by name or 0-based number; InputError with a suggestion otherwise.
  std::size_t joint_index(const std::string& joint) const;

  // q(t) to preview: the motion at the playhead, with angles being dragged (a slider of the pose
  // panel, a limb in the viewport) shown before they become an edit.
  std::vector<double> preview_pose() const;
  void set_dragged_angle(std::optional<std::pair<std::size_t, double>> joint_radians) {
    dragged_.clear();
    if (joint_radians) dragged_.push_back(*joint_radians);
  }
  void set_dragged_angles(std::vector<std::pair<std::size_t, double>> joint_radians) {
    dragged_ = std::move(joint_radians);
  }
  const std::vector<std::pair<std::size_t, double>>& dragged_angles() const { return dragged_; }

  // The key whose pose the viewport shows: the selected key when the playhead is at its time,
  // else a key at the playhead's time, else none (the playhead is between keys).
  std::optional<std::size_t> key_at_playhead() const;
  // Angles posed at the playhead, as one undoable edit labelled `label`: on key_at_playhead(),
  // or on a new key at the playhead (q(playhead) with these angles). The key becomes selected;
  // returns it.
  std::size_t set_angles_at_playhead(std::vector<std::pair<std::size_t, double>> joint_radians,
                                     const std::string& label);

 private:
  void keep_selection_valid();
  void select_placed(const std::set<std::size_t>& placed);
  // The playhead, or a nudge after it when a key is already there (throws when that is taken).
  double insertion_time() const;
  std::size_t require_selected() const;

  MotionDocument document_;
  std::uint64_t document_id_ = 1;
  std::vector<JointLimit> limits_;
  std::optional<std::size_t> key_;
  std::set<std::size_t> keys_;
  int joint_ = 0;
  double playhead_ = 0;
  std::vector<double> clipboard_;
  std::vector<Key> copied_keys_;  // times from the first copied key
  std::vector<std::pair<std::size_t, double>> dragged_;
};

// How much later than the playhead the Insert key goes when a key is already there: the dope
// sheet's snapping step.
inline constexpr double kInsertNudge = 0.01;

// A new motion for the robot: one key at t = 0 with every joint at 0 (clamped into its limits).
Motion new_motion(const std::vector<JointLimit>& limits, const std::string& name = "untitled");

}  // namespace sg
