// The label that heads every graph figure: a title, a few lines of notes and the hue legend
// (a bar of colour swatches, each labelled with the motion time it stands for), as one
// Graphviz HTML-like label. Being part of the graph, it is drawn by Graphviz itself in the PNG
// and the SVG alike, and the layout's bounding box includes it.
#pragma once

#include <string>
#include <vector>

#include "render/time_hue.h"

namespace sg {

struct FigureHeading {
  std::string title;
  std::vector<std::string> notes;  // one line each
};

// Text for an HTML-like label: &, <, > and " escaped.
std::string html_escaped(const std::string& text);

// The label's HTML (a <TABLE>, without the outer <> of DOT syntax) for set_html_attribute.
// swatches >= 2; font_size (points) sets the notes, the title is 1.6 times it, the swatches
// scale with it.
std::string figure_heading_label(const FigureHeading& heading, const TimeHue& hue, int swatches,
                                 double font_size);

// A heading size that stays readable when a wide figure is scaled down to fit the PNG: about
// a hundredth of the drawing's width, never below the node font nor above 2.4 times it.
double heading_font_size(double drawing_width_pt, double node_font_size);

}  // namespace sg
