// The graph view: the displayed graph (recorded, loaded, growing during a recording, or a
// replay's trace) on the last finished layout, drawn with ImDrawList: nodes coloured by time
// (graph_node_style.h), edges by weight as Graphviz routed them (cubic Beziers with an
// arrowhead; straight where the layout has no curve for an edge); pan with a drag, zoom with
// the wheel, click a node to inspect it (node panel) and to see its posture in the viewport.
// Its tools: a search field (node_search.h), a filter of light edges (edge_filter.h), the
// posture of the node under the mouse in a tooltip (node_thumbnails.h), and the heaviest
// route from the selected node (core/graph/heaviest_route.h), highlighted and played.
#include <algorithm>
#include <cmath>

#include "app/gui/canvas_layer.h"
#include "app/gui/graph_node_style.h"
#include "app/gui/node_thumbnails.h"
#include "app/gui/panels.h"
#include "render/time_hue.h"

namespace sg {

namespace {

const ImU32 kPaper = IM_COL32(250, 250, 247, 255);
const ImU32 kRouteColour = IM_COL32(255, 120, 0, 255);  // the route, and its playback's node
const ImU32 kFoundColour = IM_COL32(205, 0, 205, 255);  // the search's matches
constexpr double kArrowPoints = 6;  // arrowhead length in layout points (Graphviz's 0.6 arrowsize)

ImVec2 to_imvec(ScreenPoint p) {
  return ImVec2(static_cast<float>(p.x), static_cast<float>(p.y));
}

// The layout's curve of edge id of the graph shown, or null: the layout may be older than
// the graph (a growing recording) or hold no curves (large graphs, edges met online).
const EdgeCurve* curve_of_edge(const GraphLayout& layout, EdgeId id, const Edge& e) {
  if (id >= layout.edges.size()) return nullptr;
  const EdgeCurve& c = layout.edges[id];
  return c.from == e.from && c.to == e.to && c.bezier.size() >= 4 ? &c : nullptr;
}

// A filled arrowhead of length len (pixels) ending at tip, pointing along dir (any length).
void arrowhead(ImDrawList* dl, ImVec2 tip, ImVec2 dir, float len, ImU32 colour) {
  const float n = std::sqrt(dir.x * dir.x + dir.y * dir.y);
  if (n < 1e-3f || len < 1) return;
  const ImVec2 u(dir.x / n, dir.y / n);
  const ImVec2 base(tip.x - u.x * len, tip.y - u.y * len);
  const float w = 0.4f * len;
  dl->AddTriangleFilled(tip, ImVec2(base.x - u.y * w, base.y + u.x * w),
                        ImVec2(base.x + u.y * w, base.y - u.x * w), colour);
}

// One edge: its Graphviz curve, or a straight line between the circles' rims; an arrowhead
// at the head when arrow_px > 0. Nothing when it lies off the clip rectangle.
void stroke_edge(ImDrawList* dl, const EdgeCurve* curve, const NodePlacement& a,
                 const NodePlacement& b, const GraphViewTransform& view, ImU32 colour, float width,
                 float arrow_px) {
  const ImVec2 clip_min = dl->GetClipRectMin(), clip_max = dl->GetClipRectMax();
  if (curve) {
    std::vector<ImVec2> p;
    p.reserve(curve->bezier.size());
    ImVec2 lo(1e30f, 1e30f), hi(-1e30f, -1e30f);
    for (const LayoutPoint& q : curve->bezier) {
      p.push_back(to_imvec(view.to_screen(q)));
      lo = ImVec2(std::min(lo.x, p.back().x), std::min(lo.y, p.back().y));
      hi = ImVec2(std::max(hi.x, p.back().x), std::max(hi.y, p.back().y));
    }
    const ImVec2 tip = curve->has_arrow_tip ? to_imvec(view.to_screen(curve->arrow_tip)) : p.back();
    if (hi.x < clip_min.x || lo.x > clip_max.x || hi.y < clip_min.y || lo.y > clip_max.y) return;
    dl->PathLineTo(p[0]);
    for (std::size_t k = 1; k + 2 < p.size(); k += 3) {
      const float chord = std::hypot(p[k + 2].x - p[k - 1].x, p[k + 2].y - p[k - 1].y);
      const int segments = std::clamp(static_cast<int>(chord / 10), 2, 12);
      dl->PathBezierCubicCurveTo(p[k], p[k + 1], p[k + 2], segments);
    }
    if (curve->has_arrow_tip) dl->PathLineTo(tip);  // the stem into the arrowhead's base
    dl->PathStroke(colour, 0, width);
    if (arrow_px > 0) {
      const ImVec2 from = curve->has_arrow_tip ? p.back() : p[p.size() - 2];
      arrowhead(dl, tip, ImVec2(tip.x - from.x, tip.y - from.y), arrow_px, colour);
    }
    return;
  }
  const ScreenPoint s = view.to_screen(a.centre), t = view.to_screen(b.centre);
  if (std::max(s.x, t.x) < clip_min.x || std::min(s.x, t.x) > clip_max.x ||
      std::max(s.y, t.y) < clip_min.y || std::min(s.y, t.y) > clip_max.y)
    return;
  const double dx = t.x - s.x, dy = t.y - s.y, len = std::hypot(dx, dy);
  const double ra = a.width / 2 * view.zoom, rb = b.width / 2 * view.zoom;
  if (len <= ra + rb) return;  // touching circles: no line between their rims
  const ImVec2 u(static_cast<float>(dx / len), static_cast<float>(dy / len));
  const ImVec2 p(static_cast<float>(s.x + dx / len * ra), static_cast<float>(s.y + dy / len * ra));
  const ImVec2 q(static_cast<float>(t.x - dx / len * rb), static_cast<float>(t.y - dy / len * rb));
  dl->AddLine(p, ImVec2(q.x - u.x * arrow_px * 0.8f, q.y - u.y * arrow_px * 0.8f), colour, width);
  if (arrow_px > 0) arrowhead(dl, q, u, arrow_px, colour);
}

// Arrowheads are left out while the nodes are dots: they would be a pixel or two, and
// vertices are what a software renderer pays for.
float arrow_pixels(const GraphLayout& layout, const GraphViewTransform& view) {
  if (layout.nodes.empty() || layout.nodes[0].width / 2 * view.zoom < 4) return 0;
  return static_cast<float>(std::min(kArrowPoints * view.zoom, 12.0));
}

// A node's place in the layout, or null for a node made after it. A layout places every node
// of the graph it was made for, in id order, so a node past its end has no place — and asked
// of GraphLayout::find, which scans the whole layout for an id it does not hold at its index,
// each such node and each of its edges cost a scan: during a recording, which grows faster
// than layouts arrive, a frame took (new nodes and edges) x (layout size).
const NodePlacement* placement(const GraphLayout& layout, NodeId id) {
  return id < layout.nodes.size() ? layout.find(id) : nullptr;
}

// The colour key, then the layout's engine and time (or its error) where the row has room.
void legend(GuiApp& app, bool trace) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  auto swatch = [&](const NodeStyle& s, const char* text) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const ImVec2 c(p.x + 7, p.y + 8);
    if (s.filled) dl->AddCircleFilled(c, 6, to_imgui(s.fill));
    dl->AddCircle(c, 6, to_imgui(s.outline), 0, s.outline_px);
    ImGui::Dummy(ImVec2(16, 16));
    ImGui::SameLine();
    ImGui::TextUnformatted(text);
    ImGui::SameLine();
  };
  Node offline, online;
  online.origin = Origin::Online;
  if (trace) {
    offline.visits = 1;
    swatch(node_style(offline, 0.33, true), "visited");
    offline.visits = 0;
    swatch(node_style(offline, 0.33, true), "not visited");
    swatch(node_style(online, 0.33, true), "met only online");
  } else {
    ImGui::TextDisabled("hue = time: 0");
    ImGui::SameLine();
    for (int i = 0; i < 12; ++i) {
      const ImVec2 p = ImGui::GetCursorScreenPos();
      dl->AddRectFilled(ImVec2(p.x, p.y + 3), ImVec2(p.x + 8, p.y + 13),
                        to_imgui(hsv_to_rgb(0.85 * i / 11.0, 1, 1)));
      ImGui::Dummy(ImVec2(8, 16));
      ImGui::SameLine(0, 0);
    }
    ImGui::SameLine();
    ImGui::TextDisabled("period");
    ImGui::SameLine();
  }
  const GraphViewState& g = app.graph_view;
  char note[200];
  std::snprintf(note, sizeof note, "| %s%s", g.layout_note.empty() ? "-" : g.layout_note.c_str(),
                app.layouts.busy() ? " (laying out...)" : "");
  if (ImGui::CalcTextSize(note).x < ImGui::GetContentRegionAvail().x)
    ImGui::TextDisabled("%s", note);
  else
    ImGui::NewLine();
  if (ImGui::IsItemHovered() && g.layout)
    ImGui::SetTooltip("layout: %s; splines: %s", note + 2,
                      g.layout->spline_note.empty() ? "none" : g.layout->spline_note.c_str());
}

void input(GuiApp& app, const GraphLayout& layout) {
  GraphViewState& g = app.graph_view;
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemHovered() && io.MouseWheel != 0) {
    g.view.zoom_at({io.MousePos.x, io.MousePos.y}, std::pow(1.15, io.MouseWheel));
    g.auto_fit = false;
  }
  if (ImGui::IsItemActive() && (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 3) ||
                                ImGui::IsMouseDragging(ImGuiMouseButton_Right, 3) ||
                                ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 3))) {
    g.view.pan(io.MouseDelta.x, io.MouseDelta.y);
    g.dragging = true;
    g.auto_fit = false;
  }
  if (ImGui::IsItemDeactivated()) {
    if (!g.dragging) {
      // A click, not a drag: pick the node under the pointer (or none).
      if (const NodePlacement* n = node_at(layout, g.view, {io.MousePos.x, io.MousePos.y}))
        app.attempt("select node", [&] { app.select_node(n->id); });
      else
        g.selected.reset();
    }
    g.dragging = false;
  }
}

// Draws the edges the filter shows; returns how many it shows.
std::size_t draw_edges(ImDrawList* dl, const MotionGraph& graph, const GraphLayout& layout,
                       const GraphViewTransform& view, bool trace, const EdgeFilter& filter) {
  std::int64_t max_weight = 1;
  for (const Edge& e : graph.edges()) max_weight = std::max(max_weight, e.weight);
  const float scale = static_cast<float>(std::clamp(view.zoom, 0.3, 1.5));
  const float arrow_px = arrow_pixels(layout, view);
  const std::vector<bool> shown = shown_edges(graph, filter);
  std::size_t count = 0;
  for (EdgeId id = 0; id < graph.edge_count(); ++id) {
    if (!shown[id]) continue;
    ++count;
    const Edge& e = graph.edge(id);
    const NodePlacement* a = placement(layout, e.from);
    const NodePlacement* b = placement(layout, e.to);
    if (!a || !b) continue;
    ImU32 colour;
    float width = 1.0f * scale;
    if (trace) {
      if (e.weight == 0) {
        colour = IM_COL32(0, 0, 0, 18);  // not taken in this replay
      } else if (e.origin == Origin::Online) {
        colour = IM_COL32(120, 120, 120, 160);
      } else {
        colour = IM_COL32(20, 20, 20, 200);
        width = (1.0f + 2.0f * static_cast<float>(e.weight) / max_weight) * scale;
      }
    } else {
      const double w = static_cast<double>(e.weight) / static_cast<double>(max_weight);
      colour = IM_COL32(40, 40, 40, static_cast<int>(50 + 150 * w));
      width = static_cast<float>(0.8 + 2.0 * w) * scale;
    }
    stroke_edge(dl, curve_of_edge(layout, id, e), *a, *b, view, colour, width,
                trace && e.weight == 0 ? 0.0f : arrow_px);
  }
  return count;
}

// Draws the nodes and returns what it drew (frame_info's nodes, none marked current yet).
std::vector<DrawnNode> draw_nodes(const GraphViewState& g, ImDrawList* dl, const MotionGraph& graph,
                                  const GraphLayout& layout, bool trace) {
  std::vector<DrawnNode> drawn;
  const ImVec2 clip_min = dl->GetClipRectMin(), clip_max = dl->GetClipRectMax();
  const TimeHue hue(graph);
  // Anti-aliased fills triple the triangles of a small circle, and tiny triangles are what a
  // software renderer (llvmpipe, headless) spends its time on: off while the nodes are dots.
  const ImDrawListFlags flags = dl->Flags;
  if (!layout.nodes.empty() && layout.nodes[0].width / 2 * g.view.zoom < 4)
    dl->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  for (const Node& n : graph.nodes()) {
    const NodePlacement* p = placement(layout, n.id);
    if (!p) continue;  // made after this layout: drawn once the next one arrives
    const ScreenPoint s = g.view.to_screen(p->centre);
    const ImVec2 c(static_cast<float>(s.x), static_cast<float>(s.y));
    const float r = std::max(2.0f, static_cast<float>(p->width / 2 * g.view.zoom));
    // Off the canvas: no vertices (a zoomed-in view of a large graph draws only what shows).
    if (c.x + r < clip_min.x || c.y + r < clip_min.y || c.x - r > clip_max.x ||
        c.y - r > clip_max.y)
      continue;
    // Few segments for small circles: a 2,000-node graph zoomed out is mostly dots, and the
    // vertex count is what a software renderer pays for.
    const int segments = r < 4 ? 8 : r < 8 ? 12 : 0;
    const double h = hue.hue(n);
    const NodeStyle style = node_style(n, h, trace);
    if (style.filled)
      dl->AddCircleFilled(c, r, to_imgui(style.fill), segments);
    else
      dl->AddCircleFilled(c, r, kPaper, segments);  // empty, hiding the edges behind it (Fig. 4)
    if (r >= 3 || !style.filled)
      dl->AddCircle(c, r, to_imgui(style.outline), segments, style.outline_px);
    if (r >= 11) {
      char id[24];
      std::snprintf(id, sizeof id, "%zu", n.id);
      const ImVec2 ts = ImGui::CalcTextSize(id);
      const bool light = style.filled && wants_light_text(style.fill);
      dl->AddText(ImVec2(c.x - ts.x / 2, c.y - ts.y / 2),
                  light ? IM_COL32(255, 255, 255, 255) : IM_COL32(20, 20, 20, 255), id);
    }
    drawn.push_back({n.id, c.x, c.y, r, style.state, h, n.time, false});
  }
  dl->Flags = flags;
  return drawn;
}

// Over the canvas's layer, what changes from frame to frame: the replay's current node as a
// thick black ring, the inspected node as a blue one. Fills frame_info's nodes.
void draw_node_rings(GuiApp& app, ImDrawList* dl, const std::vector<DrawnNode>& drawn, bool trace) {
  const GraphViewState& g = app.graph_view;
  // Plain values rather than an optional: GCC 12 warns falsely (maybe-uninitialized) on it.
  const auto& now = app.experiment.view().current_node;
  const bool has_current = trace && now.has_value();
  const NodeId current = has_current ? *now : 0;
  app.frame_info.nodes = drawn;
  for (DrawnNode& n : app.frame_info.nodes) {
    const ImVec2 c(n.x, n.y);
    n.current = has_current && current == n.id;
    if (n.current) dl->AddCircle(c, n.radius + 4, IM_COL32(0, 0, 0, 255), 0, 3.0f);
    if (g.selected && *g.selected == n.id)
      dl->AddCircle(c, n.radius + 4, IM_COL32(30, 110, 255, 255), 0, 3.0f);
  }
}

// Over the layer too: the route (thick orange edges, ringed nodes, the playback's node ringed
// thicker) and the search's matches (magenta rings). Fills frame_info's route and search.
void draw_route_and_search(GuiApp& app, ImDrawList* dl, const DisplayedGraph& shown) {
  GraphViewState& g = app.graph_view;
  const GraphLayout& layout = *g.layout;
  const float zoom_scale = static_cast<float>(std::clamp(g.view.zoom, 0.5, 1.5));
  auto ring = [&](NodeId id, float extra, ImU32 colour, float width) {
    const NodePlacement* p = placement(layout, id);
    if (!p) return;
    const float r = std::max(2.0f, static_cast<float>(p->width / 2 * g.view.zoom));
    dl->AddCircle(to_imvec(g.view.to_screen(p->centre)), r + extra, colour, 0, width);
  };
  if (const HeaviestRoute* route = app.current_route()) {
    const MotionGraph& rg = *g.route.graph;
    const float arrow_px = std::max(arrow_pixels(layout, g.view), 5.0f);
    for (const EdgeId id : route->all_edges()) {
      const Edge& e = rg.edge(id);
      const NodePlacement* a = placement(layout, e.from);
      const NodePlacement* b = placement(layout, e.to);
      // The route's graph is the recorded one during a replay, whose offline edges the trace
      // lists first, in the same order: the same ids, the same curves.
      const EdgeCurve* curve =
          id < shown.graph->edge_count() ? curve_of_edge(layout, id, e) : nullptr;
      if (a && b) stroke_edge(dl, curve, *a, *b, g.view, kRouteColour, 3.5f * zoom_scale, arrow_px);
    }
    for (const NodeId n : route->nodes) ring(n, 2, kRouteColour, 2.0f);
    app.frame_info.route_nodes = route->nodes;
    if (g.route.played_s) {
      const RoutePoint p = route_point(rg, *route, *g.route.played_s);
      ring(p.current, 6, kRouteColour, 4.0f);
      app.frame_info.route_current = p.current;
    }
    app.frame_info.route_playing = g.route.playing;
  }
  for (const NodeId n : g.search.found) ring(n, 8, kFoundColour, 2.5f);  // outside the blue
  app.frame_info.search_found = g.search.found;
}

// The tooltip of the node under the mouse (or the one hover_node asked for): its id, time and
// posture, rendered once and kept (node_thumbnails.h). Asked-for tooltips sit beside the node.
void node_tooltip(GuiApp& app, const DisplayedGraph& shown, bool mouse_over_canvas) {
  GraphViewState& g = app.graph_view;
  const ImGuiIO& io = ImGui::GetIO();
  g.hovered.reset();
  if (mouse_over_canvas && !g.dragging)
    if (const NodePlacement* n = node_at(*g.layout, g.view, {io.MousePos.x, io.MousePos.y}))
      g.hovered = n->id;
  const bool asked = !g.hovered && g.hover_asked;
  const std::optional<NodeId> id = g.hovered ? g.hovered : g.hover_asked;
  if (!id || *id >= shown.graph->node_count()) return;
  const Node& node = shown.graph->node(*id);
  const bool ours = shown.graph->metadata().joint_names == app.robot->joint_names();
  const std::uintptr_t texture =
      ours ? app.node_thumbnails().find(node, shown.graph->metadata().start_rpy) : 0;
  if (asked)
    if (const NodePlacement* p = placement(*g.layout, *id)) {
      const ScreenPoint s = g.view.to_screen(p->centre);
      ImGui::SetNextWindowPos(ImVec2(static_cast<float>(s.x) + 14, static_cast<float>(s.y) + 14));
    }
  ImGui::BeginTooltip();
  ImGui::Text("node %zu   t = %.3f s%s", node.id, node.time,
              node.origin == Origin::Online ? "   (met only online)" : "");
  const ImVec2 size(kNodeThumbnailPixels, kNodeThumbnailPixels);
  if (texture) {
    ImGui::Image(reinterpret_cast<ImTextureID>(texture), size, ImVec2(0, 1), ImVec2(1, 0));
  } else if (ours) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::Dummy(size);  // the picture's place, so the tooltip does not grow when it comes
    ImGui::GetWindowDrawList()->AddText(ImVec2(p.x + 8, p.y + 8), IM_COL32(150, 150, 150, 255),
                                        "rendering...");
  } else {
    ImGui::TextDisabled("(the graph's joints are not this robot's)");
  }
  app.frame_info.tooltip_node = *id;
  app.frame_info.tooltip_thumbnail = texture != 0;
  const ImVec2 at = ImGui::GetWindowPos(), extent = ImGui::GetWindowSize();
  app.frame_info.tooltip = {at.x, at.y, extent.x, extent.y};
  ImGui::EndTooltip();
}

// Fit | search field | Route | Play route (Stop while it plays), then the edge filter and the
// counts (or what the search found).
void toolbar(GuiApp& app, const DisplayedGraph& shown) {
  GraphViewState& g = app.graph_view;
  if (ImGui::Button("Fit")) {
    g.auto_fit = true;
    g.fit_now = true;
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(112);
  if (ImGui::InputTextWithHint("##search", "node or t=0.8", g.search.text.data(),
                               g.search.text.size(), ImGuiInputTextFlags_EnterReturnsTrue) &&
      shown.graph)
    app.attempt("search", [&] { app.search_graph(g.search.text.data()); });
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("a node id (12), or a time: t=0.8, 0.8s, 800ms (Enter again: next match)");
  ImGui::SameLine();
  ImGui::Checkbox("Route", &g.route.shown);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the heaviest out-edge from the selected node, then from the next, ...\n"
        "until a node repeats (as the paper's Fig. 3 and a pruned replay)");
  ImGui::SameLine();
  if (g.route.playing) {
    if (ImGui::Button("Stop route")) app.stop_route();
  } else {
    ImGui::BeginDisabled(!g.selected || !shown.graph);
    if (ImGui::Button("Play route")) app.attempt("play route", [&] { app.play_route(); });
    ImGui::EndDisabled();
  }

  ImGui::SetNextItemWidth(64);
  int by = static_cast<int>(g.filter.by);
  if (ImGui::Combo("##filter_by", &by, "weight\0share\0")) {
    g.filter.by = static_cast<EdgeFilter::By>(by);
    g.filter.minimum = 0;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "hide edges lighter than a weight (times taken), or than a share of\n"
        "their tail node's outgoing weight");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(104);
  if (g.filter.by == EdgeFilter::By::Weight) {
    std::int64_t max_weight = 1;
    if (shown.graph)
      for (const Edge& e : shown.graph->edges()) max_weight = std::max(max_weight, e.weight);
    int minimum = static_cast<int>(g.filter.minimum);
    if (ImGui::SliderInt("##min_weight", &minimum, 0, static_cast<int>(max_weight),
                         minimum == 0 ? "all edges" : "weight >= %d"))
      g.filter.minimum = minimum;
  } else {
    float percent = static_cast<float>(100 * g.filter.minimum);
    if (ImGui::SliderFloat("##min_share", &percent, 0, 100,
                           percent <= 0 ? "all edges" : "share >= %.0f%%"))
      g.filter.minimum = percent / 100.0;
  }
  ImGui::SameLine();
  if (!g.search.message.empty()) {
    if (g.search.failed)
      ImGui::TextColored(ImVec4(0.9f, 0.3f, 0.3f, 1), "%s", g.search.message.c_str());
    else
      ImGui::TextUnformatted(g.search.message.c_str());
  } else if (shown.graph) {
    const std::size_t drawn = g.canvas_picture ? g.canvas_picture->edges_shown : 0;
    if (g.filter.hides_nothing() || !g.canvas_picture)
      ImGui::Text("%zu nodes, %zu edges%s", shown.graph->node_count(), shown.graph->edge_count(),
                  shown.trace ? " (trace)" : "");
    else
      ImGui::Text("%zu nodes, %zu of %zu edges", shown.graph->node_count(), drawn,
                  shown.graph->edge_count());
  } else {
    ImGui::TextDisabled("no graph: record one (Experiment) or open a graph file");
  }
}

}  // namespace

bool GraphCanvasPicture::shows(const GraphCanvasPicture& o) const {
  return graph == o.graph && layout == o.layout && trace == o.trace && filter == o.filter &&
         centre.x == o.centre.x && centre.y == o.centre.y && zoom == o.zoom &&
         canvas_min.x == o.canvas_min.x && canvas_min.y == o.canvas_min.y &&
         canvas_size.x == o.canvas_size.x && canvas_size.y == o.canvas_size.y &&
         framebuffer_scale.x == o.framebuffer_scale.x &&
         framebuffer_scale.y == o.framebuffer_scale.y;
}

namespace {

// The canvas: paper, edges and nodes on the graph's layer, drawn again only when the graph,
// its layout, the trace or the view changed; then the rings over it.
void draw_canvas(GuiApp& app, ImDrawList* dl, const DisplayedGraph& shown, ImVec2 p0, ImVec2 p1) {
  GraphViewState& g = app.graph_view;
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  GraphCanvasPicture want{shown.graph,
                          g.layout,
                          shown.trace,
                          g.filter,
                          g.view.centre,
                          g.view.zoom,
                          g.view.canvas_min,
                          g.view.canvas_size,
                          {scale.x, scale.y},
                          {},
                          0};
  CanvasLayer& layer = app.graph_layer();
  if (!g.canvas_picture || !g.canvas_picture->shows(want)) {
    ImDrawList& canvas = layer.begin(p0, ImVec2(p1.x - p0.x, p1.y - p0.y));
    canvas.AddRectFilled(p0, p1, kPaper);
    want.edges_shown = draw_edges(&canvas, *shown.graph, *g.layout, g.view, shown.trace, g.filter);
    want.nodes = draw_nodes(g, &canvas, *shown.graph, *g.layout, shown.trace);
    g.canvas_picture = std::move(want);
    app.frame_info.graph_canvas_drawn = true;
  }
  layer.show(dl);
  dl->PushClipRect(p0, p1, true);
  draw_route_and_search(app, dl, shown);
  draw_node_rings(app, dl, g.canvas_picture->nodes, shown.trace);
  dl->PopClipRect();
  app.frame_info.graph_edges_shown = g.canvas_picture->edges_shown;
}

}  // namespace

void draw_graph_panel(GuiApp& app) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
  const bool open = begin_panel(app, Panel::Graph);
  ImGui::PopStyleVar();
  if (open) {
    GraphViewState& g = app.graph_view;
    const DisplayedGraph shown = app.experiment.displayed_graph();
    const bool layout_fits = g.layout && shown.graph && g.layout_base == shown.base;
    toolbar(app, shown);
    if (shown.graph) legend(app, shown.trace);

    const ImVec2 size = ImGui::GetContentRegionAvail();
    if (size.x >= 8 && size.y >= 8) {
      const ImVec2 p0 = ImGui::GetCursorScreenPos();
      const ImVec2 p1(p0.x + size.x, p0.y + size.y);
      ImGui::InvisibleButton("##graph", size,
                             ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                 ImGuiButtonFlags_MouseButtonMiddle);
      name_widget(app, "graph");
      g.view.canvas_min = {p0.x, p0.y};
      // A resized canvas (window, or the View choice) is fitted again unless the user zoomed.
      if (g.view.canvas_size.x != size.x || g.view.canvas_size.y != size.y) g.fit_now |= g.auto_fit;
      g.view.canvas_size = {size.x, size.y};
      app.frame_info.graph = {p0.x, p0.y, size.x, size.y};
      ImDrawList* dl = ImGui::GetWindowDrawList();
      if (layout_fits) {
        if (g.fit_now) {
          g.view.fit(g.layout->bounds);
          g.fit_now = false;
        }
        input(app, *g.layout);
        const bool over_canvas = ImGui::IsItemHovered();
        draw_canvas(app, dl, shown, p0, p1);
        node_tooltip(app, shown, over_canvas);
        app.frame_info.graph_nodes = shown.graph->node_count();
        app.frame_info.graph_edges = shown.graph->edge_count();
        app.frame_info.graph_trace = shown.trace;
      } else {
        dl->AddRectFilled(p0, p1, kPaper);
        if (shown.graph)
          dl->AddText(ImVec2(p0.x + 8, p0.y + 8), IM_COL32(90, 90, 90, 255), "laying out...");
      }
    }
  }
  ImGui::End();
}

}  // namespace sg
