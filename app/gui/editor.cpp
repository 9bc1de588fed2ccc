#include "app/gui/editor.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "keyframes/angle_units.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/name_suggestion.h"
#include "keyframes/io/number_text.h"
#include "keyframes/key_range_edit.h"
#include "keyframes/motion_edit.h"
#include "keyframes/motion_validate.h"

namespace sg {

namespace {
const char* const kWhere = "editor";
}

Motion new_motion(const std::vector<JointLimit>& limits, const std::string& name) {
  Motion m;
  m.name = name;
  Key k;
  for (const JointLimit& j : limits) {
    m.joints.push_back(j.name);
    k.angles.push_back(std::clamp(0.0, j.lower, j.upper));
  }
  m.keys.push_back(k);
  return m;
}

Editor::Editor(MotionDocument document, std::vector<JointLimit> limits)
    : document_(std::move(document)), limits_(std::move(limits)) {}

void Editor::replace_document(MotionDocument document) {
  document_ = std::move(document);
  ++document_id_;
  clear_selection();
  joint_ = 0;
  playhead_ = 0;
  dragged_.clear();
}

void Editor::select_key(std::size_t key, bool add_to_selection) {
  if (key >= motion().keys.size())
    throw std::invalid_argument("key " + std::to_string(key) + " does not exist (the motion has " +
                                std::to_string(motion().keys.size()) + " keys)");
  if (!add_to_selection) keys_.clear();
  keys_.insert(key);
  key_ = key;
  playhead_ = motion().keys[key].time;
}

void Editor::select(const std::string& joint, double key) {
  const std::size_t j = joint_index(joint);
  if (key < 0 || key != std::floor(key) || key >= static_cast<double>(motion().keys.size()))
    throw InputError(kWhere, 0,
                     "select: key " + std::to_string(static_cast<long long>(key)) +
                         " does not exist (the motion has " + std::to_string(motion().keys.size()) +
                         " keys, 0-based)");
  select_key(static_cast<std::size_t>(key));
  joint_ = static_cast<int>(j);
}

void Editor::select_joint(int joint) {
  if (joint >= 0 && joint < static_cast<int>(motion().joints.size())) joint_ = joint;
}

void Editor::select_keys(std::set<std::size_t> keys) {
  std::erase_if(keys, [&](std::size_t k) { return k >= motion().keys.size(); });
  keys_ = std::move(keys);
  if (keys_.empty())
    key_.reset();
  else
    key_ = *keys_.begin();
}

void Editor::clear_selection() {
  key_.reset();
  keys_.clear();
}

void Editor::step_key(int direction) {
  const auto& keys = motion().keys;
  if (keys.empty()) return;
  const double eps = 1e-9;
  std::optional<std::size_t> target;
  if (direction > 0) {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i].time > playhead_ + eps) {
        target = i;
        break;
      }
    if (!target) target = motion().loop ? 0 : keys.size() - 1;
  } else {
    for (std::size_t i = keys.size(); i-- > 0;)
      if (keys[i].time < playhead_ - eps) {
        target = i;
        break;
      }
    if (!target) target = motion().loop ? keys.size() - 1 : 0;
  }
  select_key(*target);
}

void Editor::set_playhead(double t) {
  if (!std::isfinite(t)) return;
  playhead_ = std::clamp(t, 0.0, timeline_end());
}

double Editor::timeline_end() const {
  const Motion& m = motion();
  double end = m.loop ? m.period : (m.keys.empty() ? 0.0 : m.keys.back().time);
  return std::max(end, 1.0);
}

std::size_t Editor::joint_index(const std::string& joint) const {
  const int by_name = motion().joint_index(joint);
  if (by_name >= 0) return static_cast<std::size_t>(by_name);
  if (!joint.empty() && std::all_of(joint.begin(), joint.end(), ::isdigit)) {
    const std::size_t i = std::stoul(joint);
    if (i < motion().joints.size()) return i;
  }
  throw InputError(
      kWhere, 0, "no joint '" + joint + "' in this motion" + did_you_mean(joint, motion().joints));
}

std::size_t Editor::require_selected() const {
  if (!key_) throw std::invalid_argument("no key selected");
  return *key_;
}

void Editor::set_angle(std::size_t key, std::size_t joint, double radians) {
  document_.history().perform(std::make_unique<SetAngle>(key, joint, radians));
}

void Editor::set_selected_angle(const std::string& joint, double degrees) {
  const std::size_t j = joint_index(joint);
  set_angle(require_selected(), j, degrees_to_radians(degrees));
  joint_ = static_cast<int>(j);
}

std::size_t Editor::insert_key(double time) {
  const std::size_t k = document_.history().perform(std::make_unique<InsertKey>(time)).index();
  select_key(k);
  return k;
}

Editor::Inserted Editor::insert_key_at_playhead() {
  const double t = insertion_time();
  const bool nudged = t != playhead_;
  return {insert_key(t), nudged};
}

Editor::Inserted Editor::insert_joint_key_at_playhead(std::size_t joint) {
  if (joint >= motion().joints.size())
    throw std::invalid_argument("no joint " + std::to_string(joint) + " in this motion");
  const double t = insertion_time();
  const bool nudged = t != playhead_;
  std::vector<double> pose(motion().joints.size(), 0.0);
  pose[joint] = motion().sample(t)[static_cast<Eigen::Index>(joint)];
  std::vector<bool> set(motion().joints.size(), false);
  set[joint] = true;
  // A partial key sets one segment kind for the joint from here on: the one it splits.
  const Interpolation interp = [&] {
    for (std::size_t k = motion().keys.size(); k-- > 0;)
      if (motion().keys[k].time <= t && motion().keys[k].sets(joint))
        return motion().keys[k].interp;
    return motion().keys.empty() ? Interpolation::Linear : motion().keys.front().interp;
  }();
  const std::size_t k =
      document_.history()
          .perform(std::make_unique<InsertKey>(t, std::move(pose), interp, std::move(set)))
          .index();
  select_key(k);
  joint_ = static_cast<int>(joint);
  return {k, nudged};
}

double Editor::insertion_time() const {
  const auto& keys = motion().keys;
  const auto at = [&](double t) {
    return std::any_of(keys.begin(), keys.end(), [&](const Key& key) { return key.time == t; });
  };
  if (!at(playhead_)) return playhead_;
  const double nudged = std::round((playhead_ + kInsertNudge) * 1e6) / 1e6;
  const bool inside = motion().loop ? nudged < motion().period : true;
  if (at(nudged) || !inside) {
    throw std::invalid_argument("a key is already at the playhead (" + shortest_text(playhead_) +
                                " s) and " + shortest_text(nudged) + " s is " +
                                (inside ? "taken too" : "past the loop period") +
                                "; move the playhead to where the new key goes");
  }
  return nudged;
}

void Editor::unset_joint(std::size_t key, std::size_t joint) {
  document_.history().perform(std::make_unique<UnsetJoint>(key, joint));
}

void Editor::set_joint_keyed(std::size_t key, std::size_t joint, bool keyed) {
  if (key >= motion().keys.size() || joint >= motion().joints.size()) return;
  if (motion().keys[key].sets(joint) == keyed) return;
  if (!keyed) return unset_joint(key, joint);
  // Keying a joint at the angle it already has there: the curve is unchanged at the key.
  const double angle = motion().sample(motion().keys[key].time)[static_cast<Eigen::Index>(joint)];
  set_angle(key, joint, angle);
}

std::size_t Editor::set_key_point(std::size_t key, std::size_t joint, double time,
                                  double radians) {
  std::vector<std::unique_ptr<MotionEdit>> parts;
  parts.push_back(std::make_unique<SetAngle>(key, joint, radians));
  parts.push_back(std::make_unique<MoveKey>(key, time));
  auto& group = document_.history().perform(
      std::make_unique<EditGroup>("Move key point", std::move(parts)));
  const std::size_t k = static_cast<MoveKey&>(group.part(1)).new_index();
  select_key(k);
  joint_ = static_cast<int>(joint);
  return k;
}

void Editor::move_selected_keys(double shift) {
  if (keys_.empty()) throw std::invalid_argument("no key selected");
  const auto& edit =
      document_.history().perform(std::make_unique<RetimeKeys>(RetimeKeys::moved(keys_, shift)));
  select_placed(edit.new_indices());
}

void Editor::retime_selected(double factor, double pivot) {
  if (keys_.empty()) throw std::invalid_argument("no key selected");
  const auto& edit =
      document_.history().perform(std::make_unique<RetimeKeys>(keys_, factor, pivot));
  select_placed(edit.new_indices());
}

double Editor::selection_start() const {
  return keys_.empty() ? playhead_ : motion().keys[*keys_.begin()].time;
}

void Editor::paste_keys() {
  if (copied_keys_.empty())
    throw std::invalid_argument("no keys copied yet (Ctrl+C copies the selected keys)");
  const auto& edit =
      document_.history().perform(std::make_unique<PasteKeys>(copied_keys_, playhead_));
  select_placed(edit.new_indices());
}

// After an edit that re-sorted keys: its keys are the selection, the first the primary one,
// and the playhead stays where it was.
void Editor::select_placed(const std::set<std::size_t>& placed) {
  const double playhead = playhead_;
  select_keys(placed);
  playhead_ = std::clamp(playhead, 0.0, timeline_end());
}

void Editor::delete_selected() {
  if (keys_.empty()) throw std::invalid_argument("no key selected");
  if (keys_.size() >= motion().keys.size())
    throw std::invalid_argument("a motion keeps at least one key");
  // Highest index first, so the others keep their indices.
  for (auto it = keys_.rbegin(); it != keys_.rend(); ++it)
    document_.history().perform(std::make_unique<DeleteKey>(*it));
  const std::size_t first = *keys_.begin();
  clear_selection();
  if (!motion().keys.empty()) select_key(std::min(first, motion().keys.size() - 1));
}

void Editor::move_key(std::size_t key, double time) {
  const std::size_t k =
      document_.history().perform(std::make_unique<MoveKey>(key, time)).new_index();
  select_key(k);
}

void Editor::set_interpolation(std::size_t key, Interpolation interp) {
  if (key < motion().keys.size() && motion().keys[key].interp == interp) return;
  document_.history().perform(std::make_unique<SetInterpolation>(key, interp));
}

void Editor::set_loop(bool loop, double period) {
  document_.history().perform(std::make_unique<SetLoop>(loop, period));
  keep_selection_valid();
}

void Editor::set_looping(bool loop) {
  if (loop == motion().loop) return;
  const double last = motion().keys.empty() ? 0.0 : motion().keys.back().time;
  set_loop(loop, last + 0.2);
}

void Editor::copy_pose() {
  clipboard_ = key_ ? sg::copy_pose(motion(), *key_) : copy_pose_at(motion(), playhead_);
  if (!keys_.empty()) copied_keys_ = copy_keys(motion(), keys_);
}

void Editor::paste_pose() {
  if (clipboard_.empty()) throw std::invalid_argument("nothing copied yet");
  document_.history().perform(std::make_unique<PastePose>(require_selected(), clipboard_));
}

void Editor::mirror_key() {
  document_.history().perform(std::make_unique<MirrorKey>(require_selected()));
}

void Editor::mirror_motion() {
  document_.history().perform(std::make_unique<MirrorMotion>());
}

void Editor::scale_timing(double factor) {
  document_.history().perform(std::make_unique<ScaleTiming>(factor));
  if (key_) playhead_ = motion().keys[*key_].time;
}

bool Editor::undo() {
  const bool done = document_.history().undo();
  keep_selection_valid();
  return done;
}

bool Editor::redo() {
  const bool done = document_.history().redo();
  keep_selection_valid();
  return done;
}

void Editor::keep_selection_valid() {
  const std::size_t n = motion().keys.size();
  std::erase_if(keys_, [&](std::size_t k) { return k >= n; });
  if (key_ && *key_ >= n) key_ = n ? std::optional<std::size_t>(n - 1) : std::nullopt;
  if (key_) keys_.insert(*key_);
  playhead_ = std::clamp(playhead_, 0.0, timeline_end());
}

std::vector<double> Editor::preview_pose() const {
  const Eigen::VectorXd q = motion().sample(playhead_);
  std::vector<double> pose(q.data(), q.data() + q.size());
  for (const auto& [joint, radians] : dragged_)
    if (joint < pose.size()) pose[joint] = radians;
  return pose;
}

std::optional<std::size_t> Editor::key_at_playhead() const {
  const std::vector<Key>& keys = motion().keys;
  if (key_ && *key_ < keys.size() && keys[*key_].time == playhead_) return key_;
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (keys[k].time == playhead_) return k;
  return std::nullopt;
}

std::size_t Editor::set_angles_at_playhead(std::vector<std::pair<std::size_t, double>> angles,
                                           const std::string& label) {
  std::size_t key = 0;
  if (const auto k = key_at_playhead()) {
    key = *k;
    document_.history().perform(std::make_unique<SetAngles>(key, std::move(angles), label));
  } else {
    // q(playhead) may leave a joint's limits where a cubic segment overshoots: clamped in.
    std::vector<double> pose = copy_pose_at(motion(), playhead_);
    for (std::size_t j = 0; j < pose.size(); ++j)
      if (const JointLimit* limit = find_joint(limits_, motion().joints[j]))
        pose[j] = std::clamp(pose[j], limit->lower, limit->upper);
    for (const auto& [joint, radians] : angles)
      if (joint < pose.size()) pose[joint] = radians;
    key = document_.history()
              .perform(std::make_unique<InsertKey>(playhead_, std::move(pose), label))
              .index();
  }
  select_key(key);
  return key;
}

}  // namespace sg
