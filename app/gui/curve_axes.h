// The curve editor's axes: time across, joint angle (degrees) up, and the pixels between. Kept
// apart from the drawing so that the mapping a drag relies on can be read and tested alone.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "keyframes/motion.h"

namespace sg {

struct CurveAxes {
  float left = 0, right = 1;    // pixels of t = 0 and t = end
  float top = 0, bottom = 1;    // pixels of the highest and the lowest angle shown
  double end = 1;               // seconds at the right edge
  double high = 90, low = -90;  // degrees at the top and the bottom edge

  float x(double t) const { return left + static_cast<float>(t / end) * (right - left); }
  float y(double degrees) const {
    return top + static_cast<float>((high - degrees) / (high - low)) * (bottom - top);
  }
  double t(float px) const { return (px - left) / (right - left) * end; }
  double degrees(float py) const { return high - (py - top) / (bottom - top) * (high - low); }
};

// The angles to show for some joints, in degrees, low to high: the union of their limits where
// these are finite, widened to take in their curves (sampled at `samples` instants), with a
// margin of 5 % so that a key at a limit is not drawn on the frame. A flat range (one constant
// joint without limits) is opened to +-10 degrees about it.
std::pair<double, double> curve_value_range(const Motion& motion,
                                            const std::vector<JointLimit>& limits,
                                            const std::vector<std::size_t>& joints,
                                            int samples = 200);

}  // namespace sg
