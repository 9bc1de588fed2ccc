#include "keyframes/key_range_edit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "keyframes/motion_edit_checks.h"

namespace sg {

using namespace edit_checks;

namespace {

// A key of the result, and whether it is one the edit placed (to be selected afterwards).
struct PlacedKey {
  Key key;
  bool placed = false;
  std::size_t origin = 0;  // index before the edit, for the rejection's wording
};

// Sorts the keys by time and checks that no two share one; returns the indices of the placed
// keys in the sorted result.
std::set<std::size_t> sort_and_check(std::vector<PlacedKey>& keys, const std::string& edit) {
  std::stable_sort(keys.begin(), keys.end(),
                   [](const PlacedKey& a, const PlacedKey& b) { return a.key.time < b.key.time; });
  std::set<std::size_t> placed;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i > 0 && keys[i].key.time == keys[i - 1].key.time) {
      const bool later_moved = keys[i].placed;  // name the key that moved onto the other
      const PlacedKey& moved = later_moved ? keys[i] : keys[i - 1];
      const PlacedKey& there = later_moved ? keys[i - 1] : keys[i];
      reject(edit, "key " + std::to_string(moved.origin) + " would land at " +
                       seconds(moved.key.time) + ", where key " + std::to_string(there.origin) +
                       " is");
    }
    if (keys[i].placed) placed.insert(i);
  }
  return placed;
}

std::vector<Key> keys_of(std::vector<PlacedKey>& placed) {
  std::vector<Key> keys;
  keys.reserve(placed.size());
  for (PlacedKey& p : placed) keys.push_back(std::move(p.key));
  return keys;
}

void check_selection(const Motion& motion, const std::set<std::size_t>& keys,
                     const std::string& edit) {
  if (keys.empty()) reject(edit, "no keys selected");
  check_key_index(motion, *keys.rbegin(), edit);
}

}  // namespace

RetimeKeys::RetimeKeys(std::set<std::size_t> keys, double factor, double pivot, double shift)
    : keys_(std::move(keys)), factor_(factor), pivot_(pivot), shift_(shift) {}

void RetimeKeys::apply(Motion& motion, const std::vector<JointLimit>&) {
  check_selection(motion, keys_, label());
  if (!(factor_ > 0) || !std::isfinite(factor_))
    reject(label(), "factor " + std::to_string(factor_) + " is not a positive number");
  std::vector<PlacedKey> result;
  result.reserve(motion.keys.size());
  for (std::size_t i = 0; i < motion.keys.size(); ++i) {
    PlacedKey p{motion.keys[i], keys_.count(i) > 0, i};
    if (p.placed) {
      p.key.time = pivot_ + (p.key.time - pivot_) * factor_ + shift_;
      check_time_in_range(motion, p.key.time, label() + ": key " + std::to_string(i));
    }
    result.push_back(std::move(p));
  }
  std::set<std::size_t> placed = sort_and_check(result, label());
  old_keys_ = std::exchange(motion.keys, keys_of(result));
  new_indices_ = std::move(placed);
}

void RetimeKeys::revert(Motion& motion) const {
  motion.keys = old_keys_;
}

std::vector<Key> copy_keys(const Motion& motion, const std::set<std::size_t>& keys) {
  check_selection(motion, keys, "Copy keys");
  std::vector<Key> copies;
  const double first = motion.keys[*keys.begin()].time;
  for (std::size_t k : keys) {
    copies.push_back(motion.keys[k]);
    copies.back().time -= first;
  }
  return copies;
}

PasteKeys::PasteKeys(std::vector<Key> keys, double time) : keys_(std::move(keys)), time_(time) {}

void PasteKeys::apply(Motion& motion, const std::vector<JointLimit>& limits) {
  if (keys_.empty()) reject(label(), "nothing copied yet");
  std::vector<PlacedKey> result;
  std::vector<double> pasted_times;
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    PlacedKey p{keys_[i], true, motion.keys.size() + i};
    p.key.time = time_ + keys_[i].time;
    const std::string which = label() + ": copied key " + std::to_string(i);
    check_time_in_range(motion, p.key.time, which);
    check_key_angles(motion, p.key, limits, which);
    pasted_times.push_back(p.key.time);
    result.push_back(std::move(p));
  }
  // The keys not overwritten by a pasted key at their time.
  for (std::size_t i = 0; i < motion.keys.size(); ++i) {
    if (std::find(pasted_times.begin(), pasted_times.end(), motion.keys[i].time) ==
        pasted_times.end())
      result.push_back(PlacedKey{motion.keys[i], false, i});
  }
  std::set<std::size_t> placed = sort_and_check(result, label());
  std::vector<Key> keys = keys_of(result);
  check_every_joint_set(motion, keys, label());
  old_keys_ = std::exchange(motion.keys, std::move(keys));
  new_indices_ = std::move(placed);
}

void PasteKeys::revert(Motion& motion) const {
  motion.keys = old_keys_;
}

EditGroup::EditGroup(std::string label, std::vector<std::unique_ptr<MotionEdit>> edits)
    : label_(std::move(label)), edits_(std::move(edits)) {}

void EditGroup::apply(Motion& motion, const std::vector<JointLimit>& limits) {
  std::size_t applied = 0;
  try {
    for (; applied < edits_.size(); ++applied) edits_[applied]->apply(motion, limits);
  } catch (const std::invalid_argument&) {
    while (applied-- > 0) edits_[applied]->revert(motion);
    throw;
  }
}

void EditGroup::revert(Motion& motion) const {
  for (std::size_t i = edits_.size(); i-- > 0;) edits_[i]->revert(motion);
}

}  // namespace sg
