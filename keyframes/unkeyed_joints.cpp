#include "keyframes/unkeyed_joints.h"

#include <algorithm>

#include "keyframes/io/json_fields.h"

namespace sg {

namespace {
// Listing every joint of a 22-joint robot would not fit on a line.
constexpr std::size_t kMaxUnkeyedNamesListed = 6;
}  // namespace

std::vector<std::string> set_unkeyed_joints_to_rest(Motion& motion,
                                                    const std::vector<JointLimit>& robot_joints) {
  std::vector<std::string> filled;
  Key& first = motion.keys.front();
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    const bool keyed = std::any_of(motion.keys.begin(), motion.keys.end(),
                                   [&](const Key& key) { return key.sets(j); });
    if (keyed) continue;
    first.angles[j] = std::clamp(0.0, robot_joints[j].lower, robot_joints[j].upper);
    first.set[j] = true;  // a key that misses a joint is partial, so it has its flags
    filled.push_back(motion.joints[j]);
  }
  for (Key& key : motion.keys) normalise_key(key);
  return filled;
}

std::string unkeyed_joints_text(const std::vector<std::string>& joints) {
  std::string text;
  for (std::size_t i = 0; i < joints.size() && i < kMaxUnkeyedNamesListed; ++i) {
    if (i > 0) text += ", ";
    text += json_quoted(joints[i]);
  }
  if (joints.size() > kMaxUnkeyedNamesListed) {
    text += " and ";
    text += std::to_string(joints.size() - kMaxUnkeyedNamesListed);
    text += " more";
  }
  return text;
}

}  // namespace sg
