#include "keyframes/interpolation.h"

#include <algorithm>

namespace sg {

double monotone_tangent(double h_before, double slope_before, double h_after, double slope_after) {
  if (slope_before == 0 || slope_after == 0 || (slope_before > 0) != (slope_after > 0)) return 0;
  // Weights favour the secant of the shorter interval, which is what handles uneven key
  // spacing; the weighted harmonic mean is bounded by 3 * min(|slope_before|, |slope_after|).
  const double w_before = 2 * h_after + h_before;
  const double w_after = h_after + 2 * h_before;
  return (w_before + w_after) / (w_before / slope_before + w_after / slope_after);
}

double monotone_hermite(double y0, double y1, double m0, double m1, double h, double s) {
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1;
  const double h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2;
  const double h11 = s3 - s2;
  const double y = h00 * y0 + h10 * h * m0 + h01 * y1 + h11 * h * m1;
  return std::clamp(y, std::min(y0, y1), std::max(y0, y1));
}

double lerp(double y0, double y1, double s) {
  return std::clamp(y0 + (y1 - y0) * s, std::min(y0, y1), std::max(y0, y1));
}

}  // namespace sg
