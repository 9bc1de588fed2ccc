// Fuzzes the motion file reader, parse_motion(), against the built-in robot's joints.
// Bad input must end in sg::InputError; a motion it accepts must also satisfy what the rest
// of the program relies on: it validates, and it survives a write and a re-read.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz_robot.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_file.h"
#include "keyframes/motion_validate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<sg::JointLimit> joints = sg::fuzz::builtin_robot().joint_limits();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sg::Motion motion;
  try {
    motion = sg::parse_motion(text, "fuzz.json", joints);
  } catch (const sg::InputError&) {
    return 0;
  }
  // The reader promises the same rules as validate_motion(); the editor trusts both.
  if (!sg::validate_motion(motion, joints).empty()) std::abort();
  // Saving what was loaded must give a file that loads: the editor's save path. Angles may
  // move by one unit in the last place once (motion_file.h), after which the text is stable.
  const std::string once = sg::motion_to_json(motion);
  const std::string twice = sg::motion_to_json(sg::parse_motion(once, "once.json", joints));
  const std::string thrice = sg::motion_to_json(sg::parse_motion(twice, "twice.json", joints));
  if (twice != thrice) std::abort();
  return 0;
}
