// Left/right mirroring of poses: the same motion performed by the other side of the body, by
// reflection in the robot's sagittal (left-right symmetry) plane.
#pragma once

#include <string>
#include <vector>

#include "keyframes/motion.h"

namespace sg {

// For joint j of a list: the mirrored pose takes its angle from joint `partner`, times `sign`.
struct MirrorJoint {
  std::size_t partner;  // j itself for a joint without a partner
  double sign;          // +1 or -1

  bool operator==(const MirrorJoint&) const = default;
};
using MirrorMap = std::vector<MirrorJoint>;

// Derives the map from joint names alone:
//  - "l_x" pairs with "r_x" and "left_x" with "right_x" when both are in the list; any other
//    joint, e.g. "waist_yaw", is its own partner;
//  - a joint whose name contains "roll" or "yaw" turns about an axis that reflection reverses
//    (x forward or z up), so its angle changes sign; pitch joints (axis y, normal to the
//    plane) and all others keep it.
MirrorMap mirror_map_from_names(const std::vector<std::string>& joints);

// mirrored[j] = sign[j] * pose[partner[j]]. With a map from mirror_map_from_names(), applying
// it twice gives the pose back bitwise (pairs are symmetric and partners share their sign).
// Throws std::invalid_argument if the sizes differ.
std::vector<double> mirror_pose(const MirrorMap& map, const std::vector<double>& pose);

// A key mirrored: its pose by mirror_pose(), and a partial key's flags with its joints, so that
// the mirrored key sets r_x where the key set l_x. Throws std::invalid_argument if the sizes
// differ.
Key mirror_key(const MirrorMap& map, const Key& key);

}  // namespace sg
