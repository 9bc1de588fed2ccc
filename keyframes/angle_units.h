// Degrees in files, radians in memory. Conversions live here so that every reader and writer
// agrees on the exact arithmetic, which the byte-exact save/load round trip depends on.
#pragma once

#include <numbers>

namespace sg {

inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

// The conversion applied to every angle read from a file.
constexpr double degrees_to_radians(double degrees) {
  return degrees * kRadiansPerDegree;
}

// Plain inverse for display; not exact (see degrees_for_file).
constexpr double radians_to_degrees(double radians) {
  return radians / kRadiansPerDegree;
}

// The degree value to write for an angle of `radians`, chosen so that saving and loading
// never drifts:
//  - degrees_to_radians(result) == radians whenever any double maps there; among all such
//    doubles the one with the shortest decimal text is chosen (so 30 degrees stays "30.0",
//    not "29.999999999999996");
//  - otherwise (roughly one radian value in ten has no exact degree preimage) the result maps
//    to the nearest radian value that has one, and is the value this function returns for
//    that radian value, so a second save writes the same bytes as the first.
double degrees_for_file(double radians);

}  // namespace sg
