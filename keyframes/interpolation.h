// The one-dimensional curve pieces that Motion::sample() strings together per joint. Kept
// apart from Motion so the numerical properties (exact ends, no overshoot) can be read and
// tested on their own.
#pragma once

namespace sg {

// Slope at a key for shape-preserving cubic Hermite interpolation (Fritsch-Carlson monotone
// cubic, with the weighted harmonic mean of Fritsch and Butland as used by MATLAB's pchip):
//   h_before, slope_before: time from the previous key and secant slope of that interval;
//   h_after, slope_after:   the same for the interval to the next key.
// Zero where the secants differ in sign or either is zero (a local extremum or a plateau), so
// the curve turns exactly at the key. Otherwise it has the secants' sign and magnitude at most
// three times the smaller one, the Fritsch-Carlson condition under which the cubic on each
// interval is monotone and stays between its two keys.
double monotone_tangent(double h_before, double slope_before, double h_after, double slope_after);

// Cubic Hermite curve on one interval of length h, at fraction s in [0, 1], from value y0 with
// slope m0 to value y1 with slope m1. The result is clamped to the range of y0 and y1: with
// tangents from monotone_tangent() the exact curve already lies there, and the clamp removes
// the last-bit rounding excursions that could otherwise step a joint past a limit it was keyed at.
double monotone_hermite(double y0, double y1, double m0, double m1, double h, double s);

// Straight line from y0 (s = 0) to y1 (s = 1), clamped to their range for the same reason.
double lerp(double y0, double y1, double s);

}  // namespace sg
