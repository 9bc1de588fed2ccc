#include "render/figure_legend.h"

#include <algorithm>
#include <cstdio>

#include "render/hsv_color.h"

namespace sg {

namespace {

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, t < 10 ? "%.2f" : "%.1f", t);
  return buf;
}

std::string font(double size, const std::string& text) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", size);
  return std::string("<FONT POINT-SIZE=\"") + buf + "\">" + text + "</FONT>";
}

}  // namespace

std::string html_escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string figure_heading_label(const FigureHeading& heading, const TimeHue& hue, int swatches,
                                 double font_size) {
  swatches = std::max(swatches, 2);
  const std::string span = std::to_string(swatches);
  std::string html = "<TABLE BORDER=\"0\" CELLBORDER=\"0\" CELLSPACING=\"0\" CELLPADDING=\"3\">";
  auto full_row = [&](const std::string& content) {
    html += "<TR><TD COLSPAN=\"" + span + "\">" + content + "</TD></TR>";
  };
  full_row(font(1.6 * font_size, "<B>" + html_escaped(heading.title) + "</B>"));
  for (const std::string& note : heading.notes) full_row(font(font_size, html_escaped(note)));
  const std::string scale =
      hue.periodic() ? "colour (hue) = motion time of the node in the cycle, s (period " +
                           seconds(hue.span()) + " s)"
                     : "colour (hue) = motion time of the node, s";
  full_row(font(font_size, scale));
  const std::string swatch_width = std::to_string(static_cast<int>(4.6 * font_size));
  const std::string swatch_height = std::to_string(static_cast<int>(2.0 * font_size));
  html += "<TR>";
  // Each swatch shows the hue of the time at its middle, and is labelled with that time.
  for (int k = 0; k < swatches; ++k) {
    const double t = (k + 0.5) * hue.span() / swatches;
    const Rgb c = hsv_to_rgb(hue.hue(t), 1.0, 1.0);
    html += "<TD BGCOLOR=\"" + hex_rgb(c) + "\" WIDTH=\"" + swatch_width + "\" HEIGHT=\"" +
            swatch_height + "\">";
    html += "<FONT POINT-SIZE=\"" + std::to_string(static_cast<int>(font_size)) + "\" COLOR=\"" +
            (wants_light_text(c) ? "white" : "black") + "\">" + seconds(t) + "</FONT></TD>";
  }
  html += "</TR></TABLE>";
  return html;
}

double heading_font_size(double drawing_width_pt, double node_font_size) {
  return std::clamp(drawing_width_pt / 100.0, node_font_size, 2.4 * node_font_size);
}

}  // namespace sg
