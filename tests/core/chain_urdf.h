// A robot of any size for the loader's size tests and benchmark: a chain of `links` box links,
// each hinged to the one before it (the shape a script makes of a long robot). Link i is at
// line i + 3 of the text, joint j at line links + j + 2.
#pragma once

#include <string>

namespace sg::test {

inline std::string chain_urdf(int links) {
  std::string out = "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n";
  for (int i = 0; i < links; ++i) {
    out += "  <link name=\"l" + std::to_string(i) +
           "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" "
           "iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial><collision><geometry><box "
           "size=\"0.02 0.02 0.05\"/></geometry></collision></link>\n";
  }
  for (int i = 1; i < links; ++i) {
    out += "  <joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" +
           std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) +
           "\"/><origin xyz=\"0 0 0.05\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" "
           "effort=\"1\" velocity=\"6\"/></joint>\n";
  }
  return out + "</robot>\n";
}

}  // namespace sg::test
