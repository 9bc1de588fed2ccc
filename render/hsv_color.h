// Colours of the paper's graph figures: node hue from the node's motion time on the HSV scale
// (Fig. 2), saturation telling visited from unvisited nodes (Fig. 4).
#pragma once

#include <array>
#include <string>

namespace sg {

struct Rgb {
  double r = 0, g = 0, b = 0;  // [0, 1]
};

// h, s, v in [0, 1]; h wraps.
Rgb hsv_to_rgb(double h, double s, double v);

// Hue of a motion time: 0 at t = 0 around to just below 1 at the end of the period. The hue
// is scaled to [0, 0.85] so the start (red) and the end (magenta) stay distinguishable.
double hue_of_time(double t, double period);

// Graphviz colour string "H S V" with values in [0, 1].
std::string graphviz_hsv(double h, double s, double v);

// "#rrggbb", for places that take no HSV (HTML-like labels, SVG).
std::string hex_rgb(Rgb c);

// True when white text reads better than black on this background (WCAG relative luminance
// below 0.18: saturated blues and purples, dark colours).
bool wants_light_text(Rgb background);

}  // namespace sg
