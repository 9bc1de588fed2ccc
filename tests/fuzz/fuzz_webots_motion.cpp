// Fuzzes the Webots .motion reader, parse_webots_motion(), against the built-in robot's joints.
// Bad input must end in sg::InputError; a motion it accepts must validate, must export (its
// keys are linear at whole milliseconds, so no two poses can share one), and the export must
// read back and export again to the same text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz_robot.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_validate.h"
#include "keyframes/webots_motion.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<sg::JointLimit> joints = sg::fuzz::builtin_robot().joint_limits();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sg::Motion motion;
  try {
    motion = sg::parse_webots_motion(text, "fuzz.motion", joints, "fuzz").motion;
  } catch (const sg::InputError&) {
    return 0;
  }
  if (!sg::validate_motion(motion, joints).empty()) std::abort();
  // A minutes field of six digits is 16 hours of poses at most: the export stays small.
  const std::string once = sg::webots_motion_text(motion);
  const sg::Motion back = sg::parse_webots_motion(once, "once.motion", joints, "fuzz").motion;
  if (sg::webots_motion_text(back) != once) std::abort();
  return 0;
}
