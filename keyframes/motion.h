// A key-frame motion: joint angles at a few instants ("keys") and how to get from one key to
// the next. This is the in-memory model; motion_file.h reads and writes it, motion_edit.h
// changes it undoably. All angles here are radians and all times seconds.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sg {

// How the segment from one key to the next is filled in.
enum class Interpolation {
  Step,    // hold the key's pose until the next key, then jump
  Linear,  // straight line from key to key
  Cubic,   // smooth (C1) curve through the keys that never overshoots them
};

// "step", "linear", "cubic": the spelling used in motion files.
std::string_view interpolation_name(Interpolation interp);
std::optional<Interpolation> interpolation_from_name(std::string_view name);

// A key sets the angles of all joints (a full key) or of some (a partial key, as Blender's and
// Choregraphe's keys are per joint): a joint that a key does not set is interpolated across it,
// from the keys before and after that do set it.
struct Key {
  double time = 0;             // seconds from motion start
  std::vector<double> angles;  // radians, one per Motion::joints entry, same order; 0 where unset
  Interpolation interp = Interpolation::Linear;  // kind of the segments that start at this key
  // Which joints the key sets, one flag per joint. Empty: every joint (the only kind of key
  // motion format version 1 has). Kept canonical by the reader and the edits: empty rather than
  // all true, and angle 0 where a flag is false, so that == compares meaning.
  std::vector<bool> set;

  bool sets(std::size_t joint) const { return set.empty() || set[joint]; }
  bool is_full() const { return set.empty(); }
  // How many joints it sets, of `joints`.
  std::size_t set_count(std::size_t joints) const;

  bool operator==(const Key&) const = default;
};

// Makes a key's flags canonical: an all-true `set` becomes empty, and the angles of unset joints 0.
void normalise_key(Key& key);

// A joint as the robot defines it; motion files are read against a list of these.
struct JointLimit {
  std::string name;
  double lower;  // radians, lower < upper; -/+infinity for a joint without limits
  double upper;

  bool operator==(const JointLimit&) const = default;
};

// Torso orientation in the world at t = 0, e.g. pitch 80 degrees for a crawl that starts prone.
// Radians; the rotation is Rz(yaw) * Ry(pitch) * Rx(roll), the URDF "rpy" convention.
struct StartOrientation {
  double roll = 0;
  double pitch = 0;
  double yaw = 0;

  bool operator==(const StartOrientation&) const = default;
};

// Plain data plus read-only queries. The invariants that make a motion meaningful (keys sorted
// by strictly increasing time, one angle per joint, loop period after the last key, ...) are
// checked by validate_motion() (motion_validate.h) and kept by the edit operations; sample()
// assumes them.
struct Motion {
  std::string name;
  std::string description;          // free text, may be empty
  std::vector<std::string> joints;  // joint names; after loading, exactly the robot's order
  std::vector<Key> keys;            // strictly increasing time
  bool loop = false;  // if true, keys lie in [0, period) and q(t) repeats with the period
  double period = 0;  // seconds; 0 unless loop
  StartOrientation start;

  // Joint angles q(t), one per joint. Between keys, segment i (key i to key i + 1) is filled
  // in as keys[i].interp says. With partial keys each joint does this over the keys that set
  // it: its segment from one such key to the next is filled in as the first one's interp says,
  // and the keys that do not set it play no part in its curve. Before the first key and after the
  // last the motion holds the first/last pose, unless it loops: then q(t) = q(t mod period) for
  // every t, and the segment after the last key runs to the first key at keys[0].time + period.
  // Exact at key times. No keys: a zero pose. Throws std::invalid_argument for a NaN t, or an
  // infinite t of a loop.
  Eigen::VectorXd sample(double t) const;

  // True if some key sets only some joints (the motion needs format version 2).
  bool has_partial_keys() const;

  // The period of a loop, otherwise the time of the last key (0 without keys).
  double duration() const;

  // Position of the joint in `joints`, or -1.
  int joint_index(std::string_view joint) const;

  bool operator==(const Motion&) const = default;
};

}  // namespace sg
