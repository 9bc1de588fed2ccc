// Where a URDF's mesh file is: `package://PKG/rest` found as ROS tools find it, `file://` URIs,
// and plain paths relative to the robot file. A package is a folder named PKG, or one whose
// package.xml has <name>PKG</name>; it is looked for in the robot file's folder and each of
// its ancestors (the folder itself, or a child folder of it), then in the --package-path
// folders and the ROS_PACKAGE_PATH entries (each of these, a child of it, or a package.xml
// anywhere below it, as rospack crawls). docs/robot.md, "Loading any URDF".
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace sg {

struct ResourceSearch {
  std::filesystem::path robot_dir;        // folder of the robot file ("" = the current folder)
  std::vector<std::string> package_path;  // --package-path folders, then ROS_PACKAGE_PATH's
};

// A resource that cannot be found; what() is the reason without the file:line.
class ResourceNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ResolvedResource {
  std::string path;  // an existing regular file
  std::string note;  // non-empty when something was assumed (a file name matched ignoring case)
};

// Throws ResourceNotFound: "package 'P' not found (searched: ...)", "mesh file 'F' not found".
ResolvedResource resolve_resource(const std::string& uri, const ResourceSearch& search);

// The ROS_PACKAGE_PATH entries (colon-separated, empty entries dropped); none when unset.
std::vector<std::string> ros_package_path();

}  // namespace sg
