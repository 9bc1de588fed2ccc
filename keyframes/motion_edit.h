// The edits the key-frame editor can make to a motion, as command objects that EditHistory
// (edit_history.h) applies, undoes and redoes.
//
// Every edit checks its arguments when it is applied, against the motion as it is then and the
// robot's joint limits, and throws std::invalid_argument without touching the motion if they
// make no sense. Applied with the robot's limits to a motion that is valid for the robot
// (validate_motion() empty), an edit that succeeds leaves it valid. revert() restores the
// motion bitwise, because each edit keeps the values it replaced instead of computing them
// back (t + dt - dt is not always t).
//
// Keys are addressed by index in Motion::keys, joints by index in Motion::joints.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "keyframes/motion.h"

namespace sg {

class MotionEdit {
 public:
  virtual ~MotionEdit() = default;

  // What an Undo/Redo menu entry calls it: "Move key", "Set angle", ...
  virtual std::string label() const = 0;

  // Makes the change. `limits` are the robot's joints; an angle for a joint listed there must lie
  // within its limits, joints not listed (or an empty list) are not limited. On
  // std::invalid_argument the motion is unchanged.
  virtual void apply(Motion& motion, const std::vector<JointLimit>& limits) = 0;

  // Undoes the last apply(). `motion` must be exactly as that apply() left it.
  virtual void revert(Motion& motion) const = 0;
};

// Adds a key at `time`, which must not be negative, not be the time of an existing key and, in a
// loop, lie before the period. Without a pose the key takes q(time), so the motion is unchanged
// at that instant, and the interpolation of the segment it splits (of the nearest key outside
// the keys' range); it sets every joint. With a pose and `set` flags (one per joint, at least
// one true) it is a partial key: the joints it does not set keep their curves. With a pose and a
// label but no interpolation, the key takes the pose and the segment's interpolation (a
// posture made elsewhere, keyed at that time).
class InsertKey : public MotionEdit {
 public:
  explicit InsertKey(double time);
  InsertKey(double time, std::vector<double> pose, Interpolation interp,
            std::vector<bool> set = {});
  InsertKey(double time, std::vector<double> pose, std::string label);
  std::string label() const override { return label_; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;
  // Where the key went; valid after apply().
  std::size_t index() const { return index_; }

 private:
  double time_;
  bool sample_pose_;
  std::vector<double> pose_;
  std::optional<Interpolation> interp_;  // none: the segment's
  std::vector<bool> set_;
  std::string label_ = "Insert key";
  std::size_t index_ = 0;
};

// Removes a key; the last remaining key cannot be removed, nor the last key that sets a joint.
class DeleteKey : public MotionEdit {
 public:
  explicit DeleteKey(std::size_t key);
  std::string label() const override { return "Delete key"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  std::size_t index_;
  Key removed_;
};

// Moves a key to a new time, carrying its pose and interpolation. The key may pass its
// neighbours: the keys are re-sorted and new_index() tells where it ended up, so that the editor
// can keep it selected while it is dragged. Rejected: a time another key already has, a
// negative time, and in a loop a time at or after the period.
class MoveKey : public MotionEdit {
 public:
  MoveKey(std::size_t key, double new_time);
  std::string label() const override { return "Move key"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;
  std::size_t new_index() const { return new_index_; }

 private:
  std::size_t index_;
  double new_time_;
  double old_time_ = 0;
  std::size_t new_index_ = 0;
};

// Sets one joint angle (radians) of one key; a partial key that did not set the joint now does.
class SetAngle : public MotionEdit {
 public:
  SetAngle(std::size_t key, std::size_t joint, double radians);
  std::string label() const override { return "Set angle"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  std::size_t key_;
  std::size_t joint_;
  double radians_;
  double old_radians_ = 0;
  std::vector<bool> old_set_;
};

// Makes a key leave one joint to interpolation (a partial key). Rejected for a joint the key
// does not set, the only joint it sets (delete the key instead), and the last key that sets
// the joint.
class UnsetJoint : public MotionEdit {
 public:
  UnsetJoint(std::size_t key, std::size_t joint);
  std::string label() const override { return "Unset joint"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  std::size_t key_;
  std::size_t joint_;
  Key old_;
};

// Sets several joint angles (radians) of one key at once, one undo step: a limb posed in the
// 3D viewport, a posture keyed from the simulation. Each joint at most once.
class SetAngles : public MotionEdit {
 public:
  SetAngles(std::size_t key, std::vector<std::pair<std::size_t, double>> angles,
            std::string label = "Set angles");
  std::string label() const override { return label_; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  std::size_t key_;
  std::vector<std::pair<std::size_t, double>> angles_;
  std::string label_;
  std::vector<double> old_angles_;
};

// Sets the interpolation of the segment that starts at a key.
class SetInterpolation : public MotionEdit {
 public:
  SetInterpolation(std::size_t key, Interpolation interp);
  std::string label() const override { return "Set interpolation"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  std::size_t key_;
  Interpolation interp_;
  Interpolation old_interp_ = Interpolation::Linear;
};

// The pose of a key (for a partial key with the angles its unset joints have there), or q(t),
// for pasting elsewhere. Throws std::invalid_argument for a key
// index out of range.
std::vector<double> copy_pose(const Motion& motion, std::size_t key);
std::vector<double> copy_pose_at(const Motion& motion, double time);

// Replaces all angles of a key with a copied pose (one angle per joint); the key then sets every
// joint.
class PastePose : public MotionEdit {
 public:
  PastePose(std::size_t key, std::vector<double> pose);
  std::string label() const override { return "Paste pose"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  std::size_t key_;
  std::vector<double> pose_;
  std::vector<double> old_pose_;
  std::vector<bool> old_set_;
};

// Mirrors one key's pose left/right with mirror_map_from_names(motion.joints) (mirror.h).
// Rejected if a mirrored angle falls outside its new joint's limits (asymmetric limits), or if a
// partial key's mirrored flags leave a joint that no other key sets.
class MirrorKey : public MotionEdit {
 public:
  explicit MirrorKey(std::size_t key);
  std::string label() const override { return "Mirror key"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  std::size_t key_;
  Key old_;
};

// Mirrors every key, and the start orientation's roll and yaw: the whole motion performed by
// the other side of the body.
class MirrorMotion : public MotionEdit {
 public:
  std::string label() const override { return "Mirror motion"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  std::vector<Key> old_keys_;
  StartOrientation old_start_;
};

// Adds dt (seconds, either sign) to the time of key `first` and every later key: opens or
// closes a gap before `first`. Rejected if key `first` would no longer come after key
// first - 1, if a time would become negative, or in a loop if the last key would reach the
// period.
class ShiftKeys : public MotionEdit {
 public:
  ShiftKeys(std::size_t first, double dt);
  std::string label() const override { return "Shift keys"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  std::size_t first_;
  double dt_;
  std::vector<double> old_times_;
};

// Multiplies every key time and the loop period by factor > 0: a faster (factor < 1) or slower
// version of the same motion.
class ScaleTiming : public MotionEdit {
 public:
  explicit ScaleTiming(double factor);
  std::string label() const override { return "Scale timing"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  double factor_;
  std::vector<double> old_times_;
  double old_period_ = 0;
};

// Makes the motion loop with the given period (after the last key) or stop looping (period is
// ignored and becomes 0, as validate_motion() requires).
class SetLoop : public MotionEdit {
 public:
  SetLoop(bool loop, double period);
  std::string label() const override { return loop_ ? "Set loop" : "Clear loop"; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  bool loop_;
  double period_;
  bool old_loop_ = false;
  double old_period_ = 0;
};

// Replaces the whole motion (recovering an autosave, reverting to a file): one undoable step.
// The new motion is checked against the limits like any edit's result.
class ReplaceMotion : public MotionEdit {
 public:
  ReplaceMotion(Motion motion, std::string label = "Replace motion");
  std::string label() const override { return label_; }
  void apply(Motion& motion, const std::vector<JointLimit>& limits) override;
  void revert(Motion& motion) const override;

 private:
  Motion new_, old_;
  std::string label_;
};

}  // namespace sg
