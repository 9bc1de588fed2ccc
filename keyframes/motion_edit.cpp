#include "keyframes/motion_edit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "keyframes/io/number_text.h"
#include "keyframes/mirror.h"
#include "keyframes/motion_edit_checks.h"
#include "keyframes/motion_validate.h"

namespace sg {

using namespace edit_checks;

namespace {

// A time a key may be put at: finite, not negative, before the period of a loop, and not the
// time of another key (`moving` is the index of a key that is being moved, whose own time is
// no obstacle).
void check_key_time(const Motion& motion, double time, const std::string& edit,
                    std::ptrdiff_t moving = -1) {
  check_time_in_range(motion, time, edit);
  for (std::size_t i = 0; i < motion.keys.size(); ++i) {
    if (static_cast<std::ptrdiff_t>(i) != moving && motion.keys[i].time == time) {
      reject(edit, "key " + std::to_string(i) + " is already at " + seconds(time));
    }
  }
}

void check_strictly_increasing(const std::vector<double>& times, const std::string& edit) {
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i]))
      reject(edit, "key " + std::to_string(i) + " time would not be finite");
    if (i > 0 && !(times[i] > times[i - 1])) {
      reject(edit, "key " + std::to_string(i) + " would no longer come after key " +
                       std::to_string(i - 1));
    }
  }
}

// Index at which a key with this time keeps the keys sorted.
std::size_t insertion_index(const std::vector<Key>& keys, double time) {
  const auto it = std::lower_bound(keys.begin(), keys.end(), time,
                                   [](const Key& key, double t) { return key.time < t; });
  return static_cast<std::size_t>(it - keys.begin());
}

// The interpolation of the segment that contains `time`.
Interpolation segment_interpolation(const Motion& motion, double time) {
  if (motion.keys.empty()) return Interpolation::Linear;
  const std::size_t after = insertion_index(motion.keys, time);
  if (after > 0) return motion.keys[after - 1].interp;
  // Before the first key: a loop is on its seam segment, which starts at the last key.
  return motion.loop ? motion.keys.back().interp : motion.keys.front().interp;
}

std::vector<double> times_of(const std::vector<Key>& keys) {
  std::vector<double> times;
  times.reserve(keys.size());
  for (const Key& key : keys) times.push_back(key.time);
  return times;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

InsertKey::InsertKey(double time) : time_(time), sample_pose_(true) {}

InsertKey::InsertKey(double time, std::vector<double> pose, Interpolation interp,
                     std::vector<bool> set)
    : time_(time),
      sample_pose_(false),
      pose_(std::move(pose)),
      interp_(interp),
      set_(std::move(set)) {}

InsertKey::InsertKey(double time, std::vector<double> pose, std::string label)
    : time_(time), sample_pose_(false), pose_(std::move(pose)), label_(std::move(label)) {}

void InsertKey::apply(Motion& motion, const std::vector<JointLimit>& limits) {
  check_key_time(motion, time_, label());
  Key key;
  key.time = time_;
  // Sampling the same state again on redo gives the same pose, so nothing needs keeping.
  key.angles = sample_pose_ ? copy_pose_at(motion, time_) : pose_;
  key.interp = sample_pose_ || !interp_ ? segment_interpolation(motion, time_) : *interp_;
  if (!sample_pose_) key.set = set_;
  check_key_angles(motion, key, limits, label());
  normalise_key(key);
  index_ = insertion_index(motion.keys, time_);
  motion.keys.insert(motion.keys.begin() + static_cast<std::ptrdiff_t>(index_), std::move(key));
}

void InsertKey::revert(Motion& motion) const {
  motion.keys.erase(motion.keys.begin() + static_cast<std::ptrdiff_t>(index_));
}

DeleteKey::DeleteKey(std::size_t key) : index_(key) {}

void DeleteKey::apply(Motion& motion, const std::vector<JointLimit>&) {
  check_key_index(motion, index_, label());
  if (motion.keys.size() == 1) reject(label(), "a motion needs at least one key");
  if (!motion.keys[index_].is_full() || motion.has_partial_keys()) {
    std::vector<Key> rest = motion.keys;
    rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(index_));
    check_every_joint_set(motion, rest, label());
  }
  removed_ = motion.keys[index_];
  motion.keys.erase(motion.keys.begin() + static_cast<std::ptrdiff_t>(index_));
}

void DeleteKey::revert(Motion& motion) const {
  motion.keys.insert(motion.keys.begin() + static_cast<std::ptrdiff_t>(index_), removed_);
}

MoveKey::MoveKey(std::size_t key, double new_time) : index_(key), new_time_(new_time) {}

void MoveKey::apply(Motion& motion, const std::vector<JointLimit>&) {
  check_key_index(motion, index_, label());
  check_key_time(motion, new_time_, label(), static_cast<std::ptrdiff_t>(index_));
  old_time_ = motion.keys[index_].time;
  Key key = std::move(motion.keys[index_]);
  motion.keys.erase(motion.keys.begin() + static_cast<std::ptrdiff_t>(index_));
  key.time = new_time_;
  new_index_ = insertion_index(motion.keys, new_time_);
  motion.keys.insert(motion.keys.begin() + static_cast<std::ptrdiff_t>(new_index_), std::move(key));
}

void MoveKey::revert(Motion& motion) const {
  Key key = std::move(motion.keys[new_index_]);
  motion.keys.erase(motion.keys.begin() + static_cast<std::ptrdiff_t>(new_index_));
  key.time = old_time_;
  motion.keys.insert(motion.keys.begin() + static_cast<std::ptrdiff_t>(index_), std::move(key));
}

// ---------------------------------------------------------------------------------------------

SetAngle::SetAngle(std::size_t key, std::size_t joint, double radians)
    : key_(key), joint_(joint), radians_(radians) {}

void SetAngle::apply(Motion& motion, const std::vector<JointLimit>& limits) {
  check_key_index(motion, key_, label());
  if (joint_ >= motion.joints.size()) {
    reject(label(), "no joint " + std::to_string(joint_) + " (the motion has " +
                        std::to_string(motion.joints.size()) + ")");
  }
  std::vector<double>& angles = motion.keys[key_].angles;
  if (angles.size() != motion.joints.size()) {
    reject(label(), "key " + std::to_string(key_) + " does not have one angle per joint");
  }
  const std::string& name = motion.joints[joint_];
  if (!std::isfinite(radians_)) reject(label(), "angle of \"" + name + "\" is not finite");
  if (const JointLimit* joint = find_joint(limits, name)) {
    if (auto problem = angle_limit_problem(*joint, radians_)) reject(label(), *problem);
  }
  old_radians_ = angles[joint_];
  old_set_ = motion.keys[key_].set;
  angles[joint_] = radians_;
  // Setting a joint a partial key leaves to interpolation makes the key set it.
  if (!old_set_.empty()) {
    motion.keys[key_].set[joint_] = true;
    normalise_key(motion.keys[key_]);
  }
}

void SetAngle::revert(Motion& motion) const {
  motion.keys[key_].angles[joint_] = old_radians_;
  motion.keys[key_].set = old_set_;
}

UnsetJoint::UnsetJoint(std::size_t key, std::size_t joint) : key_(key), joint_(joint) {}

void UnsetJoint::apply(Motion& motion, const std::vector<JointLimit>&) {
  check_key_index(motion, key_, label());
  if (joint_ >= motion.joints.size()) {
    reject(label(), "no joint " + std::to_string(joint_) + " (the motion has " +
                        std::to_string(motion.joints.size()) + ")");
  }
  Key key = motion.keys[key_];
  const std::string& name = motion.joints[joint_];
  if (!key.sets(joint_))
    reject(label(), "key " + std::to_string(key_) + " does not set \"" + name + "\"");
  if (key.set_count(motion.joints.size()) == 1) {
    reject(label(), "\"" + name + "\" is the only joint key " + std::to_string(key_) +
                        " sets; delete the key instead");
  }
  if (key.set.empty()) key.set.assign(motion.joints.size(), true);
  key.set[joint_] = false;
  normalise_key(key);
  std::vector<Key> keys = motion.keys;
  keys[key_] = key;
  check_every_joint_set(motion, keys, label());
  old_ = std::exchange(motion.keys[key_], std::move(key));
}

void UnsetJoint::revert(Motion& motion) const {
  motion.keys[key_] = old_;
}

SetAngles::SetAngles(std::size_t key, std::vector<std::pair<std::size_t, double>> angles,
                     std::string label)
    : key_(key), angles_(std::move(angles)), label_(std::move(label)) {}

void SetAngles::apply(Motion& motion, const std::vector<JointLimit>& limits) {
  check_key_index(motion, key_, label());
  std::vector<double> pose = motion.keys[key_].angles;
  if (pose.size() != motion.joints.size())
    reject(label(), "key " + std::to_string(key_) + " does not have one angle per joint");
  std::vector<bool> seen(pose.size(), false);
  for (const auto& [joint, radians] : angles_) {
    if (joint >= pose.size()) {
      reject(label(), "no joint " + std::to_string(joint) + " (the motion has " +
                          std::to_string(pose.size()) + ")");
    }
    if (seen[joint]) reject(label(), "joint \"" + motion.joints[joint] + "\" is set twice");
    seen[joint] = true;
    pose[joint] = radians;
  }
  check_pose(motion, pose, limits, label());
  old_angles_ = std::exchange(motion.keys[key_].angles, std::move(pose));
}

void SetAngles::revert(Motion& motion) const {
  motion.keys[key_].angles = old_angles_;
}

SetInterpolation::SetInterpolation(std::size_t key, Interpolation interp)
    : key_(key), interp_(interp) {}

void SetInterpolation::apply(Motion& motion, const std::vector<JointLimit>&) {
  check_key_index(motion, key_, label());
  if (interp_ != Interpolation::Step && interp_ != Interpolation::Linear &&
      interp_ != Interpolation::Cubic) {
    reject(label(), "invalid interpolation kind " + std::to_string(static_cast<int>(interp_)));
  }
  old_interp_ = motion.keys[key_].interp;
  motion.keys[key_].interp = interp_;
}

void SetInterpolation::revert(Motion& motion) const {
  motion.keys[key_].interp = old_interp_;
}

std::vector<double> copy_pose(const Motion& motion, std::size_t key) {
  check_key_index(motion, key, "Copy pose");
  if (motion.keys[key].is_full()) return motion.keys[key].angles;
  return copy_pose_at(motion, motion.keys[key].time);  // what the joints it leaves unset are there
}

std::vector<double> copy_pose_at(const Motion& motion, double time) {
  const Eigen::VectorXd q = motion.sample(time);
  return std::vector<double>(q.data(), q.data() + q.size());
}

PastePose::PastePose(std::size_t key, std::vector<double> pose)
    : key_(key), pose_(std::move(pose)) {}

void PastePose::apply(Motion& motion, const std::vector<JointLimit>& limits) {
  check_key_index(motion, key_, label());
  check_pose(motion, pose_, limits, label());
  old_pose_ = motion.keys[key_].angles;
  old_set_ = motion.keys[key_].set;
  motion.keys[key_].angles = pose_;
  motion.keys[key_].set.clear();  // a whole pose: the key now sets every joint
}

void PastePose::revert(Motion& motion) const {
  motion.keys[key_].angles = old_pose_;
  motion.keys[key_].set = old_set_;
}

// ---------------------------------------------------------------------------------------------

MirrorKey::MirrorKey(std::size_t key) : key_(key) {}

void MirrorKey::apply(Motion& motion, const std::vector<JointLimit>& limits) {
  check_key_index(motion, key_, label());
  check_key_angles(motion, motion.keys[key_], {}, label());  // one angle per joint
  const Key mirrored = mirror_key(mirror_map_from_names(motion.joints), motion.keys[key_]);
  check_key_angles(motion, mirrored, limits, label());
  if (!mirrored.is_full()) {
    std::vector<Key> keys = motion.keys;
    keys[key_] = mirrored;
    check_every_joint_set(motion, keys, label());
  }
  old_ = std::exchange(motion.keys[key_], mirrored);
}

void MirrorKey::revert(Motion& motion) const {
  motion.keys[key_] = old_;
}

void MirrorMotion::apply(Motion& motion, const std::vector<JointLimit>& limits) {
  const MirrorMap map = mirror_map_from_names(motion.joints);
  std::vector<Key> mirrored;
  for (const Key& key : motion.keys) {
    check_key_angles(motion, key, {}, label());
    mirrored.push_back(mirror_key(map, key));
    check_key_angles(motion, mirrored.back(), limits, label());
  }
  old_keys_ = std::exchange(motion.keys, std::move(mirrored));
  old_start_ = motion.start;
  motion.start.roll = -motion.start.roll;
  motion.start.yaw = -motion.start.yaw;
}

void MirrorMotion::revert(Motion& motion) const {
  motion.keys = old_keys_;
  motion.start = old_start_;
}

// ---------------------------------------------------------------------------------------------

ShiftKeys::ShiftKeys(std::size_t first, double dt) : first_(first), dt_(dt) {}

void ShiftKeys::apply(Motion& motion, const std::vector<JointLimit>&) {
  check_key_index(motion, first_, label());
  if (!std::isfinite(dt_)) reject(label(), "shift is not finite");
  std::vector<double> times = times_of(motion.keys);
  for (std::size_t i = first_; i < times.size(); ++i) times[i] += dt_;
  if (times[first_] < 0) {
    reject(label(), "key " + std::to_string(first_) + " would be at " + seconds(times[first_]) +
                        ", before the start");
  }
  check_strictly_increasing(times, label());
  if (motion.loop && times.back() >= motion.period) {
    reject(label(), "the last key would be at " + seconds(times.back()) +
                        ", not before the loop period " + seconds(motion.period));
  }
  old_times_.assign(times.size() - first_, 0.0);
  for (std::size_t i = first_; i < times.size(); ++i) {
    old_times_[i - first_] = std::exchange(motion.keys[i].time, times[i]);
  }
}

void ShiftKeys::revert(Motion& motion) const {
  for (std::size_t i = 0; i < old_times_.size(); ++i) motion.keys[first_ + i].time = old_times_[i];
}

ScaleTiming::ScaleTiming(double factor) : factor_(factor) {}

void ScaleTiming::apply(Motion& motion, const std::vector<JointLimit>&) {
  if (!std::isfinite(factor_) || factor_ <= 0) {
    reject(label(), "factor " + shortest_text(factor_) + " is not a positive number");
  }
  std::vector<double> times = times_of(motion.keys);
  for (double& time : times) time *= factor_;
  check_strictly_increasing(times, label());
  const double period = motion.period * factor_;
  if (motion.loop && (!std::isfinite(period) || (!times.empty() && times.back() >= period))) {
    reject(label(), "the loop period would no longer come after the last key");
  }
  old_times_ = times_of(motion.keys);
  old_period_ = motion.period;
  for (std::size_t i = 0; i < times.size(); ++i) motion.keys[i].time = times[i];
  motion.period = period;
}

void ScaleTiming::revert(Motion& motion) const {
  for (std::size_t i = 0; i < old_times_.size(); ++i) motion.keys[i].time = old_times_[i];
  motion.period = old_period_;
}

SetLoop::SetLoop(bool loop, double period) : loop_(loop), period_(loop ? period : 0.0) {}

void SetLoop::apply(Motion& motion, const std::vector<JointLimit>&) {
  if (loop_) {
    if (!std::isfinite(period_) || period_ <= 0) {
      reject(label(), "period " + seconds(period_) + " is not a positive number");
    }
    if (!motion.keys.empty() && period_ <= motion.keys.back().time) {
      reject(label(), "period " + seconds(period_) + " must be greater than the last key's time " +
                          seconds(motion.keys.back().time));
    }
  }
  old_loop_ = std::exchange(motion.loop, loop_);
  old_period_ = std::exchange(motion.period, period_);
}

void SetLoop::revert(Motion& motion) const {
  motion.loop = old_loop_;
  motion.period = old_period_;
}

ReplaceMotion::ReplaceMotion(Motion motion, std::string label)
    : new_(std::move(motion)), label_(std::move(label)) {}

void ReplaceMotion::apply(Motion& motion, const std::vector<JointLimit>& limits) {
  const std::vector<std::string> problems = validate_motion(new_, limits);
  if (!problems.empty()) reject(label(), problems.front());
  old_ = std::exchange(motion, new_);
}

void ReplaceMotion::revert(Motion& motion) const {
  motion = old_;
}

}  // namespace sg
