// A first pass over the URDF XML (tinyxml2, which keeps line numbers) that checks what urdfdom
// would report without a usable location: joint types we cannot simulate, unknown or
// duplicate names, links with two parents, cycles, disconnected trees, mesh collisions.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace sg {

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
};

// Throws InputError(file_label, line, reason) on the first structural problem.
UrdfOutline check_urdf_structure(const std::string& urdf_text, const std::string& file_label);

}  // namespace sg
