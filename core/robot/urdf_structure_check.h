// A first pass over the URDF XML (tinyxml2, which keeps line numbers) that checks what urdfdom
// would report without a usable location: joint types we cannot simulate, unknown or
// duplicate names, links with two parents, cycles, disconnected trees, unknown collision shapes,
// and robots beyond the size sensegraph simulates. Linear in the size of the file (times the log of
// the number of links, for the name lookups).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace sg {

// The largest robot sensegraph loads (docs/errors.md, "Limits", for why these numbers). A
// robot beyond them is refused before its elements are checked one by one.
struct RobotSizeLimits {
  int max_links = 1000;
  int max_joints = 1000;  // all of them, fixed ones included
  int max_collision_shapes = 4000;
};

struct UrdfOutline {
  struct JointOutline {
    std::string type;  // "revolute", "continuous" or "fixed"
    std::string parent, child;
  };
  std::string robot_name;
  std::vector<std::string> joint_order;  // joints in document order
  std::map<std::string, int> link_line;
  std::map<std::string, int> joint_line;
  std::map<std::string, JointOutline> joints;
  // Per link, the line of each collision's geometry element, in document order.
  std::map<std::string, std::vector<int>> collision_lines;
  std::vector<std::string> warnings;  // what urdfdom ignores (check_urdf_numbers)
};

// Throws InputError(file_label, line, reason) on the first structural problem.
UrdfOutline check_urdf_structure(const std::string& urdf_text, const std::string& file_label,
                                 const RobotSizeLimits& limits = {});

}  // namespace sg
