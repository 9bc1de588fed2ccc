#include "render/hsv_color.h"

#include <cmath>
#include <cstdio>

namespace sg {

Rgb hsv_to_rgb(double h, double s, double v) {
  h = h - std::floor(h);
  const double c = v * s;
  const double hp = h * 6.0;
  const double x = c * (1.0 - std::abs(std::fmod(hp, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hp) % 6) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  const double m = v - c;
  return {r + m, g + m, b + m};
}

double hue_of_time(double t, double period) {
  if (!(period > 0)) return 0.0;
  double f = std::fmod(t, period) / period;
  if (f < 0) f += 1.0;
  return 0.85 * f;
}

std::string graphviz_hsv(double h, double s, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f %.4f %.4f", h - std::floor(h), s, v);
  return buf;
}

}  // namespace sg
