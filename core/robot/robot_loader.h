// Loads a robot from a URDF file (urdfdom) and its side file. The loader is general: any URDF
// tree of revolute, continuous and fixed joints with box, cylinder, sphere and mesh collision
// shapes loads (mesh files found as resource_path.h says); fixed joints are merged into their
// parent link. Every problem is reported as
// InputError with the URDF line of the element at fault.
#pragma once

#include <string>
#include <vector>

#include "core/robot/resource_path.h"
#include "core/robot/robot_model.h"
#include "core/robot/urdf_structure_check.h"

namespace sg {

// The side file defaults to "<urdf without .urdf>.json" next to the URDF; when it does not
// exist, default servo and sensor parameters are used and a warning is recorded.
// Mesh packages are looked for next to the URDF, then in package_path (--package-path), then
// in ROS_PACKAGE_PATH.
RobotModel load_robot(const std::string& urdf_path, const std::string& side_file_path = "",
                      const std::vector<std::string>& package_path = {});

// Parses URDF text; file_label names it in error messages. A robot beyond `limits` is refused
// (InputError at the first link, joint or collision shape too many) before any other check.
// Mesh files are found through `search` (relative paths from its robot_dir).
// Linear in the file's size, up to the log of the number of links for name lookups.
RobotModel parse_robot_urdf(const std::string& urdf_text, const std::string& file_label,
                            const RobotSizeLimits& limits = {}, const ResourceSearch& search = {});

// Path of the built-in robot (assets/robot/humanoid22.urdf), found relative to the
// executable's install tree or the source tree.
std::string builtin_robot_path();

}  // namespace sg
