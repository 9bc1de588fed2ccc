#include "keyframes/mirror.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace sg {

namespace {

constexpr std::pair<std::string_view, std::string_view> kSidePrefixes[] = {
    {"l_", "r_"}, {"r_", "l_"}, {"left_", "right_"}, {"right_", "left_"}};

// The name of the same joint on the other side, if the name says which side it is on.
std::optional<std::string> other_side_name(const std::string& name) {
  for (const auto& [prefix, other] : kSidePrefixes) {
    if (name.starts_with(prefix)) return std::string(other) + name.substr(prefix.size());
  }
  return std::nullopt;
}

bool reverses_under_reflection(const std::string& name) {
  return name.find("roll") != std::string::npos || name.find("yaw") != std::string::npos;
}

}  // namespace

MirrorMap mirror_map_from_names(const std::vector<std::string>& joints) {
  MirrorMap map;
  map.reserve(joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    std::size_t partner = j;
    if (const auto other = other_side_name(joints[j])) {
      const auto it = std::find(joints.begin(), joints.end(), *other);
      if (it != joints.end()) partner = static_cast<std::size_t>(it - joints.begin());
    }
    map.push_back({partner, reverses_under_reflection(joints[j]) ? -1.0 : 1.0});
  }
  return map;
}

std::vector<double> mirror_pose(const MirrorMap& map, const std::vector<double>& pose) {
  if (map.size() != pose.size()) {
    throw std::invalid_argument("mirror_pose: " + std::to_string(pose.size()) +
                                " angles for a mirror map of " + std::to_string(map.size()) +
                                " joints");
  }
  std::vector<double> mirrored(pose.size());
  for (std::size_t j = 0; j < pose.size(); ++j) mirrored[j] = map[j].sign * pose[map[j].partner];
  return mirrored;
}

Key mirror_key(const MirrorMap& map, const Key& key) {
  Key mirrored = key;
  mirrored.angles = mirror_pose(map, key.angles);
  if (!key.set.empty()) {
    if (key.set.size() != map.size()) {
      throw std::invalid_argument("mirror_key: " + std::to_string(key.set.size()) +
                                  " set flags for a mirror map of " + std::to_string(map.size()) +
                                  " joints");
    }
    for (std::size_t j = 0; j < map.size(); ++j) mirrored.set[j] = key.set[map[j].partner];
    normalise_key(mirrored);  // -0 angles of unset joints back to 0
  }
  return mirrored;
}

}  // namespace sg
