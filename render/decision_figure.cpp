// decision_shares_chart (decision_figure.h).
#include "render/decision_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <span>
#include <string>

#include "render/cairo_output.h"
#include "render/plot_axes.h"

namespace sg {

namespace {

constexpr int kWidth = 1200;
constexpr double kTitleBand = 100;  // title and the two legend lines
constexpr double kBarHeight = 24, kBarGap = 6;
constexpr double kBlock = 2 * kBarHeight + kBarGap + 22;  // one condition
constexpr double kScaleBand = 44;                         // the 0-100 % scale under the last block
constexpr double kLabelSize = 13, kCaptionSize = 12, kPercentSize = 12;
constexpr double kMaxLabelWidth = 330;  // longer labels are shortened with an ellipsis

const char* const kBranchNames[] = {"edge", "inside \u0394, no later edge", "reach", "hold"};
const char* const kChannelKindNames[] = {"joints", "forces", "time"};
const char* const kBranchCaption = "branch";
const char* const kChannelCaption = "distance set by";
// The legend has the room to say it in full.
const char* const kBranchLegend = "branch taken (Sec. II-B)";
const char* const kChannelLegend = "distance to the nearest node set by";

int height_for(std::size_t rows) {
  return static_cast<int>(kTitleBand + std::max<std::size_t>(rows, 1) * kBlock + kScaleBand);
}

// White text on dark segments, black on light ones (Rec. 601 luma).
unsigned text_colour_on(unsigned rgb) {
  const double luma =
      0.299 * ((rgb >> 16) & 0xff) + 0.587 * ((rgb >> 8) & 0xff) + 0.114 * (rgb & 0xff);
  return luma < 140 ? 0xffffff : 0x000000;
}

std::string percent(double share) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f %%", 100 * share);
  return buf;
}

std::string count_text(double n) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.0f decision%s", n, n == 1 ? "" : "s");
  return buf;
}

// A 100 % bar from x0 to x1 with its top at y: one segment per count, edges on whole pixels
// (tests find the segments by their exact colour), each labelled with its share when the
// label fits inside.
void stacked_bar(cairo_t* cr, double x0, double x1, double y, std::span<const double> counts,
                 std::span<const unsigned> colours) {
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  if (!(total > 0)) {
    set_colour(cr, 0xa0a0a0);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, x0 + 0.5, y + 0.5, x1 - x0 - 1, kBarHeight - 1);
    cairo_stroke(cr);
    set_colour(cr, 0x707070);
    draw_text(cr, (x0 + x1) / 2, y + kBarHeight / 2 + 4, "no decisions", kPercentSize,
              Align::Centre);
    return;
  }
  double sum = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double left = std::round(x0 + (x1 - x0) * sum / total);
    sum += counts[i];
    const double right = std::round(x0 + (x1 - x0) * sum / total);
    if (right <= left) continue;
    set_colour(cr, colours[i]);
    cairo_rectangle(cr, left, y, right - left, kBarHeight);
    cairo_fill(cr);
    const std::string label = percent(counts[i] / total);
    if (text_width(cr, label, kPercentSize) + 8 > right - left) continue;
    set_colour(cr, text_colour_on(colours[i]));
    draw_text(cr, (left + right) / 2, y + kBarHeight / 2 + 4, label, kPercentSize, Align::Centre);
  }
}

// One legend line: the caption right-aligned before bar_left, then swatch and name per colour.
void legend_line(cairo_t* cr, double bar_left, double y, const char* caption,
                 std::span<const char* const> names, std::span<const unsigned> colours) {
  set_colour(cr, 0x505050);
  draw_text(cr, bar_left - 10, y, caption, kCaptionSize, Align::Right);
  double x = bar_left;
  for (std::size_t i = 0; i < names.size(); ++i) {
    set_colour(cr, colours[i]);
    cairo_rectangle(cr, x, y - 11, 22, 14);
    cairo_fill(cr);
    set_colour(cr, 0x000000);
    draw_text(cr, x + 28, y, names[i], 13);
    x += 28 + text_width(cr, names[i], 13) + 28;
  }
}

// Light lines at 0, 25, ... 100 % behind the bars and their labels under the last block.
void percent_scale(cairo_t* cr, double x0, double x1, double top, double bottom) {
  cairo_set_line_width(cr, 1);
  for (int p = 0; p <= 100; p += 25) {
    const double x = std::round(x0 + (x1 - x0) * p / 100.0) + 0.5;
    set_colour(cr, 0xe0e0e0);
    cairo_move_to(cr, x, top);
    cairo_line_to(cr, x, bottom);
    cairo_stroke(cr);
    set_colour(cr, 0x505050);
    draw_text(cr, x, bottom + 16, std::to_string(p) + " %", 12, Align::Centre);
  }
}

void draw_chart(cairo_t* cr, double w, double h, const std::vector<DecisionShares>& rows) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  set_colour(cr, 0x000000);
  draw_text(cr, w / 2, 30, "Replay decisions per condition", 18, Align::Centre, true);

  double label_width = 0;
  for (const DecisionShares& r : rows)
    label_width = std::max(label_width, text_width(cr, r.label, kLabelSize, true));
  label_width = std::clamp(label_width, 120.0, kMaxLabelWidth);
  const double caption_width = std::max(text_width(cr, kBranchCaption, kCaptionSize),
                                        text_width(cr, kChannelCaption, kCaptionSize));
  const double bar_left = std::round(20 + label_width + 20 + caption_width + 10);
  const double bar_right = std::round(w - 30);

  legend_line(cr, bar_left, 64, kBranchLegend, kBranchNames, kBranchColours);
  legend_line(cr, bar_left, 88, kChannelLegend, kChannelKindNames, kChannelKindColours);

  const double rows_bottom = h - kScaleBand;
  percent_scale(cr, bar_left, bar_right, kTitleBand, rows_bottom);
  if (rows.empty()) {
    set_colour(cr, 0x707070);
    draw_text(cr, (bar_left + bar_right) / 2, kTitleBand + kBlock / 2, "no conditions", 13,
              Align::Centre);
    return;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DecisionShares& r = rows[i];
    const double top = kTitleBand + i * kBlock + 11;  // of the branch bar
    const double channel_top = top + kBarHeight + kBarGap;
    const double middle = top + kBarHeight + kBarGap / 2;
    set_colour(cr, 0x000000);
    draw_text(cr, 20, middle - 2, fitted_text(cr, r.label, kLabelSize, label_width, true),
              kLabelSize, Align::Left, true);
    set_colour(cr, 0x707070);
    draw_text(cr, 20, middle + 15,
              count_text(std::accumulate(r.branch.begin(), r.branch.end(), 0.0)), 11);
    set_colour(cr, 0x505050);
    draw_text(cr, bar_left - 10, top + kBarHeight / 2 + 4, kBranchCaption, kCaptionSize,
              Align::Right);
    draw_text(cr, bar_left - 10, channel_top + kBarHeight / 2 + 4, kChannelCaption, kCaptionSize,
              Align::Right);
    stacked_bar(cr, bar_left, bar_right, top, r.branch, kBranchColours);
    stacked_bar(cr, bar_left, bar_right, channel_top, r.channel_kind, kChannelKindColours);
  }
}

}  // namespace

PlotImage decision_shares_chart(const std::vector<DecisionShares>& rows) {
  const int height = height_for(rows.size());
  const CairoDrawing draw = [&](cairo_t* cr, double w, double h) { draw_chart(cr, w, h, rows); };
  return {cairo_png(kWidth, height, draw), cairo_svg(kWidth, height, draw), kWidth, height};
}

}  // namespace sg
