#include "render/plot_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sg {

namespace {

double nice_step(double span, int target) {
  const double raw = span / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10.0 * magnitude;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

// "10³", "10⁻²" for exponents 3 and -2 (rounded to whole numbers).
std::string power_of_ten(double exponent) {
  static const char* const digits[] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                       "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
  const long k = std::lround(exponent);
  std::string out = "10";
  if (k < 0) out += "\u207b";
  for (const char c : std::to_string(std::labs(k))) out += digits[c - '0'];
  return out;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1;
  const double step = nice_step(hi - lo, target);
  std::vector<double> out;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    out.push_back(v);
  return out;
}

double nice_ceiling(double hi, int target) {
  if (!(hi > 0)) return 1;
  const double step = nice_step(hi, target);
  return std::ceil(hi / step - 1e-9) * step;
}

void set_colour(cairo_t* cr, unsigned rgb) {
  cairo_set_source_rgb(cr, ((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0,
                       (rgb & 0xff) / 255.0);
}

double text_width(cairo_t* cr, const std::string& text, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

std::string fitted_text(cairo_t* cr, const std::string& text, double size, double max_width,
                        bool bold) {
  if (text_width(cr, text, size, bold) <= max_width) return text;
  const std::string ellipsis = "\u2026";
  std::string s = text;
  while (!s.empty()) {
    while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xc0) == 0x80) s.pop_back();
    if (!s.empty()) s.pop_back();  // the lead byte of the last character, or an ASCII one
    while (!s.empty() && s.back() == ' ') s.pop_back();
    if (text_width(cr, s + ellipsis, size, bold) <= max_width) return s + ellipsis;
  }
  return ellipsis;
}

std::vector<std::string> wrapped_text(cairo_t* cr, const std::string& text, double size,
                                      double max_width, int max_lines,
                                      const std::string& separator) {
  std::vector<std::string> pieces;
  for (std::size_t begin = 0;;) {
    const std::size_t end = separator.empty() ? std::string::npos : text.find(separator, begin);
    pieces.push_back(text.substr(begin, end == std::string::npos ? end : end - begin));
    if (end == std::string::npos) break;
    begin = end + separator.size();
  }
  std::string line_end = separator;
  while (!line_end.empty() && line_end.back() == ' ') line_end.pop_back();
  std::vector<std::string> lines;
  std::string line = pieces[0];
  for (std::size_t i = 1; i < pieces.size(); ++i) {
    const std::string longer = line + separator + pieces[i];
    const std::string after = i + 1 < pieces.size() ? line_end : "";
    if (text_width(cr, longer + after, size) <= max_width ||
        static_cast<int>(lines.size()) + 1 >= max_lines) {
      line = longer;  // fits, or the last line: it takes the rest, shortened below
      continue;
    }
    lines.push_back(fitted_text(cr, line + line_end, size, max_width));
    line = pieces[i];
  }
  lines.push_back(fitted_text(cr, line, size, max_width));
  return lines;
}

void draw_text(cairo_t* cr, double x, double y, const std::string& text, double size, Align align,
               bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  const double dx = align == Align::Left     ? 0
                    : align == Align::Centre ? -e.x_advance / 2
                                             : -e.x_advance;
  cairo_move_to(cr, x + dx, y);
  cairo_show_text(cr, text.c_str());
}

void draw_y_axis(cairo_t* cr, const PlotArea& a, const std::string& title) {
  const std::vector<double> ticks = nice_ticks(a.y_min, a.y_max);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  cairo_set_line_width(cr, 1);
  for (double v : ticks) {
    const double y = std::round(a.y_px(v)) + 0.5;
    set_colour(cr, 0xe0e0e0);
    cairo_move_to(cr, a.left, y);
    cairo_line_to(cr, a.right, y);
    cairo_stroke(cr);
    set_colour(cr, 0x000000);
    cairo_move_to(cr, a.left - 5, y);
    cairo_line_to(cr, a.left, y);
    cairo_stroke(cr);
    draw_text(cr, a.left - 8, y + 4, tick_label(v, step), 12, Align::Right);
  }
  set_colour(cr, 0x000000);
  cairo_move_to(cr, std::round(a.left) + 0.5, a.top);
  cairo_line_to(cr, std::round(a.left) + 0.5, a.bottom);
  cairo_move_to(cr, a.left, std::round(a.bottom) + 0.5);
  cairo_line_to(cr, a.right, std::round(a.bottom) + 0.5);
  cairo_stroke(cr);
  cairo_save(cr);
  cairo_translate(cr, a.left - 52, (a.top + a.bottom) / 2);
  cairo_rotate(cr, -M_PI / 2);
  draw_text(cr, 0, 0, title, 13, Align::Centre);
  cairo_restore(cr);
}

void draw_x_axis(cairo_t* cr, const PlotArea& a, const std::string& title, bool log10_axis) {
  // About ten ticks; on a log axis at whole decades (every one up to ten decades, then every
  // other or fifth), since 10^0.5 is no value anyone reads off an axis.
  const int target =
      log10_axis ? std::clamp(static_cast<int>(std::ceil(a.x_max - a.x_min)), 1, 10) : 10;
  const std::vector<double> ticks = nice_ticks(a.x_min, a.x_max, target);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  auto label = [&](double v) { return log10_axis ? power_of_ten(v) : tick_label(v, step); };
  set_colour(cr, 0x000000);
  cairo_set_line_width(cr, 1);
  for (double v : ticks) {
    const double x = std::round(a.x_px(v)) + 0.5;
    cairo_move_to(cr, x, a.bottom);
    cairo_line_to(cr, x, a.bottom + 5);
    cairo_stroke(cr);
    draw_text(cr, x, a.bottom + 19, label(v), 12, Align::Centre);
  }
  draw_text(cr, (a.left + a.right) / 2, a.bottom + 40, title, 13, Align::Centre);
}

}  // namespace sg
