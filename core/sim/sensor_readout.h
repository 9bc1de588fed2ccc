// What a real sensor reports of a true value (issue 16, item 3; Condition::sensor_noise): the
// encoder of a 4096-step servo (a 12-bit magnetic encoder, as in the Dynamixel MX servos of
// robots like the VisiON 4G) reports a whole number of steps of 360 / 4096 degrees.
#pragma once

#include <cmath>
#include <numbers>

namespace sg {

inline constexpr int kEncoderSteps = 4096;                                      // per turn
inline constexpr double kEncoderStep = 2.0 * std::numbers::pi / kEncoderSteps;  // rad

// The nearest whole step to a sensed angle (rad): what the servo's position register holds.
// Step 0 is the joint's zero.
inline double quantise_encoder(double angle) {
  return kEncoderStep * std::nearbyint(angle / kEncoderStep);
}

}  // namespace sg
