// The argument checks the edit operations share (motion_edit.cpp, key_range_edit.cpp): each
// throws std::invalid_argument("EDIT: reason") and leaves the motion alone.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "keyframes/motion.h"

namespace sg::edit_checks {

[[noreturn]] void reject(const std::string& edit, const std::string& why);

// "0.4 s": how a time reads in a rejection.
std::string seconds(double t);

void check_key_index(const Motion& motion, std::size_t key, const std::string& edit);

// A full pose for the motion: one finite angle per joint, each within its limits.
void check_pose(const Motion& motion, const std::vector<double>& pose,
                const std::vector<JointLimit>& limits, const std::string& edit);

// The angles a key sets, each finite and within its joint's limits, and its flags (none, or
// one per joint setting at least one).
void check_key_angles(const Motion& motion, const Key& key, const std::vector<JointLimit>& limits,
                      const std::string& edit);

// A time a key may be put at: finite, not negative, and before the period of a loop.
void check_time_in_range(const Motion& motion, double time, const std::string& edit);

// The joint no key would set if `keys` replaced the motion's keys, or nullopt. Partial keys
// can leave a joint without a curve; every edit that removes or unsets keys asks this.
std::optional<std::string> joint_left_unset(const Motion& motion, const std::vector<Key>& keys);
void check_every_joint_set(const Motion& motion, const std::vector<Key>& keys,
                           const std::string& edit);

}  // namespace sg::edit_checks
