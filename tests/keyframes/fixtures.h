// Shared fixtures for the keyframes tests: a 22-joint small humanoid with realistic limits, and
// helpers to write motion files inline.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "keyframes/angle_units.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion.h"
#include "keyframes/motion_file.h"

namespace sg::test {

inline double deg(double degrees) {
  return degrees_to_radians(degrees);
}

// Left and right limits mirror each other (a roll range [-25, 45] on the left is [-45, 25] on
// the right), as on the real robot.
inline std::vector<JointLimit> robot_joints() {
  const auto joint = [](const char* name, double lower, double upper) {
    return JointLimit{name, deg(lower), deg(upper)};
  };
  return {
      joint("l_hip_yaw", -45, 45),          joint("l_hip_roll", -25, 45),
      joint("l_hip_pitch", -120, 45),       joint("l_knee_pitch", 0, 130),
      joint("l_ankle_pitch", -75, 45),      joint("l_ankle_roll", -25, 30),
      joint("r_hip_yaw", -45, 45),          joint("r_hip_roll", -45, 25),
      joint("r_hip_pitch", -120, 45),       joint("r_knee_pitch", 0, 130),
      joint("r_ankle_pitch", -75, 45),      joint("r_ankle_roll", -30, 25),
      joint("l_shoulder_pitch", -120, 180), joint("l_shoulder_roll", -10, 100),
      joint("l_arm_yaw", -90, 90),          joint("l_elbow_pitch", -130, 0),
      joint("r_shoulder_pitch", -120, 180), joint("r_shoulder_roll", -100, 10),
      joint("r_arm_yaw", -90, 90),          joint("r_elbow_pitch", -130, 0),
      joint("waist_yaw", -90, 90),          joint("neck_yaw", -90, 90),
  };
}

inline std::vector<std::string> joint_names() {
  std::vector<std::string> names;
  for (const JointLimit& joint : robot_joints()) names.push_back(joint.name);
  return names;
}

// A pose object on one line, so that line numbers in inline test files stay obvious: every
// robot joint at 0 degrees, except those in `set` (value written verbatim, so "\"zero\"" or
// "1e999" can be injected; names that are not robot joints are appended at the end) and those
// in `drop`, which are left out.
inline std::string pose_json(std::initializer_list<std::pair<std::string, std::string>> set = {},
                             std::initializer_list<std::string> drop = {}) {
  std::vector<std::pair<std::string, std::string>> entries;
  for (const std::string& name : joint_names()) entries.emplace_back(name, "0");
  for (const auto& [name, value] : set) {
    bool found = false;
    for (auto& entry : entries) {
      if (entry.first == name) {
        entry.second = value;
        found = true;
      }
    }
    if (!found) entries.emplace_back(name, value);
  }
  std::string text = "{";
  for (const auto& [name, value] : entries) {
    if (std::find(drop.begin(), drop.end(), name) != drop.end()) continue;
    text += (text.size() > 1 ? ", \"" : "\"") + name + "\": " + value;
  }
  return text + "}";
}

// Every robot joint at `degrees`, clamped to its limits; for building motions in memory.
inline std::vector<double> uniform_pose(double degrees) {
  std::vector<double> pose;
  for (const JointLimit& joint : robot_joints()) {
    pose.push_back(std::clamp(deg(degrees), joint.lower, joint.upper));
  }
  return pose;
}

// A three-key motion of the test robot with distinct, limit-respecting angles per key.
inline Motion three_key_motion() {
  Motion motion;
  motion.name = "test";
  motion.joints = joint_names();
  motion.keys = {Key{0.0, uniform_pose(0), Interpolation::Cubic, {}},
                 Key{0.5, uniform_pose(20), Interpolation::Linear, {}},
                 Key{1.25, uniform_pose(-10), Interpolation::Step, {}}};
  return motion;
}

// Asserts that parsing text fails at `line` with a one-line reason containing `reason_part`.
inline void expect_input_error(const std::string& text, int line, const std::string& reason_part) {
  try {
    parse_motion(text, "test.json", robot_joints());
    ADD_FAILURE() << "expected an InputError containing \"" << reason_part << "\"";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.json");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
    EXPECT_EQ(e.reason().find('\n'), std::string::npos) << "reason is not one line: " << e.what();
  }
}

// A bad file and what its reader must say: InputError(file, line, a reason containing this).
struct BadInputCase {
  std::string text;
  int line;
  std::string reason;
};

// Each case read by `read` must be refused with an InputError naming `file` and the case's
// line, with its reason in the message.
template <typename Read>
void expect_each_refused(const std::vector<BadInputCase>& cases, const std::string& file,
                         Read read) {
  for (const BadInputCase& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      read(c.text);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file);
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.reason().find(c.reason), std::string::npos) << e.what();
    }
  }
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_file(const std::string& path, const std::string& contents) {
  std::ofstream(path, std::ios::binary) << contents;
}

// A fresh, empty directory for one test, removed again when the test ends.
class TempDir {
 public:
  TempDir() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("sg_keyframes_" + std::string(test->test_suite_name()) + "_" + test->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace sg::test
