// Fuzzes the robot side file reader, apply_side_file_text(), on a copy of the built-in robot.
// Bad input must end in sg::InputError; what it accepts must leave servo and sensor
// parameters the simulation can use (positive gains and limits, finite numbers).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "core/robot/robot_side_file.h"
#include "fuzz_robot.h"
#include "keyframes/io/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sg::RobotModel model = sg::fuzz::builtin_robot();
  try {
    sg::apply_side_file_text(model, text, "fuzz.json");
  } catch (const sg::InputError&) {
    return 0;
  }
  // Accepted means a well-formed file of this format and exactly version 1 (not one that
  // merely converts to 1).
  const nlohmann::json root = nlohmann::json::parse(text);
  if (root.at("format") != "sensegraph-robot-side" || root.at("version") != 1) std::abort();
  for (const sg::RobotJoint& j : model.joints) {
    const sg::ServoParams& s = j.servo;
    if (!(s.kp > 0) || !(s.kd >= 0) || !(s.friction >= 0) || !(s.max_torque > 0) ||
        !(s.max_speed > 0) ||
        !std::isfinite(s.kp + s.kd + s.friction + s.max_torque + s.max_speed)) {
      std::abort();
    }
  }
  if (!(model.sensors.encoder_sigma > 0) || !(model.sensors.fsr_sigma > 0) ||
      !std::isfinite(model.sensors.encoder_sigma + model.sensors.fsr_sigma)) {
    std::abort();
  }
  return 0;
}
