#include "render/hsv_color.h"

#include <algorithm>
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

std::string hex_rgb(Rgb c) {
  auto byte = [](double x) {
    return static_cast<int>(std::lround(255.0 * std::clamp(x, 0.0, 1.0)));
  };
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

bool wants_light_text(Rgb c) {
  auto linear = [](double x) {
    return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
  };
  const double luminance = 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
  return luminance < 0.18;
}

}  // namespace sg
