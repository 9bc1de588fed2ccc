// The graph view: the displayed graph (recorded, loaded, growing during a recording, or a
// replay's trace) on the last finished layout, drawn with ImDrawList: nodes coloured by time
// (graph_node_style.h), edges by weight; pan with a drag, zoom with the wheel, click a node to
// inspect it (node panel) and to see its posture in the viewport.
#include <algorithm>
#include <cmath>

#include "app/gui/canvas_layer.h"
#include "app/gui/graph_node_style.h"
#include "app/gui/panels.h"
#include "render/time_hue.h"

namespace sg {

namespace {

const ImU32 kPaper = IM_COL32(250, 250, 247, 255);

// A node's place in the layout, or null for a node made after it. A layout places every node
// of the graph it was made for, in id order, so a node past its end has no place — and asked
// of GraphLayout::find, which scans the whole layout for an id it does not hold at its index,
// each such node and each of its edges cost a scan: during a recording, which grows faster
// than layouts arrive, a frame took (new nodes and edges) x (layout size).
const NodePlacement* placement(const GraphLayout& layout, NodeId id) {
  return id < layout.nodes.size() ? layout.find(id) : nullptr;
}

void legend(bool trace) {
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
    ImGui::TextDisabled("hue = node time: 0");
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
  ImGui::NewLine();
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

void draw_edges(ImDrawList* dl, const MotionGraph& graph, const GraphLayout& layout,
                const GraphViewTransform& view, bool trace) {
  std::int64_t max_weight = 1;
  for (const Edge& e : graph.edges()) max_weight = std::max(max_weight, e.weight);
  const float scale = static_cast<float>(std::clamp(view.zoom, 0.3, 1.5));
  const ImVec2 clip_min = dl->GetClipRectMin(), clip_max = dl->GetClipRectMax();
  for (const Edge& e : graph.edges()) {
    const NodePlacement* a = placement(layout, e.from);
    const NodePlacement* b = placement(layout, e.to);
    if (!a || !b) continue;
    const ScreenPoint p = view.to_screen(a->centre), q = view.to_screen(b->centre);
    if (std::max(p.x, q.x) < clip_min.x || std::min(p.x, q.x) > clip_max.x ||
        std::max(p.y, q.y) < clip_min.y || std::min(p.y, q.y) > clip_max.y)
      continue;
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
    dl->AddLine(ImVec2(static_cast<float>(p.x), static_cast<float>(p.y)),
                ImVec2(static_cast<float>(q.x), static_cast<float>(q.y)), colour, width);
  }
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

}  // namespace

bool GraphCanvasPicture::shows(const GraphCanvasPicture& o) const {
  return graph == o.graph && layout == o.layout && trace == o.trace && centre.x == o.centre.x &&
         centre.y == o.centre.y && zoom == o.zoom && canvas_min.x == o.canvas_min.x &&
         canvas_min.y == o.canvas_min.y && canvas_size.x == o.canvas_size.x &&
         canvas_size.y == o.canvas_size.y && framebuffer_scale.x == o.framebuffer_scale.x &&
         framebuffer_scale.y == o.framebuffer_scale.y;
}

namespace {

// The canvas: paper, edges and nodes on the graph's layer, drawn again only when the graph,
// its layout, the trace or the view changed; then the rings over it.
void draw_canvas(GuiApp& app, ImDrawList* dl, const DisplayedGraph& shown, ImVec2 p0, ImVec2 p1) {
  GraphViewState& g = app.graph_view;
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  GraphCanvasPicture want{shown.graph,        g.layout,           shown.trace,
                          g.view.centre,      g.view.zoom,        g.view.canvas_min,
                          g.view.canvas_size, {scale.x, scale.y}, {}};
  CanvasLayer& layer = app.graph_layer();
  if (!g.canvas_picture || !g.canvas_picture->shows(want)) {
    ImDrawList& canvas = layer.begin(p0, ImVec2(p1.x - p0.x, p1.y - p0.y));
    canvas.AddRectFilled(p0, p1, kPaper);
    draw_edges(&canvas, *shown.graph, *g.layout, g.view, shown.trace);
    want.nodes = draw_nodes(g, &canvas, *shown.graph, *g.layout, shown.trace);
    g.canvas_picture = std::move(want);
    app.frame_info.graph_canvas_drawn = true;
  }
  layer.show(dl);
  dl->PushClipRect(p0, p1, true);
  draw_node_rings(app, dl, g.canvas_picture->nodes, shown.trace);
  dl->PopClipRect();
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
    if (ImGui::Button("Fit")) {
      g.auto_fit = true;
      g.fit_now = true;
    }
    ImGui::SameLine();
    if (shown.graph)
      ImGui::Text("%zu nodes, %zu edges%s", shown.graph->node_count(), shown.graph->edge_count(),
                  shown.trace ? " (replay trace)" : "");
    else
      ImGui::TextDisabled("no graph: record one (Experiment) or open a graph file");
    ImGui::SameLine();
    ImGui::TextDisabled("| layout: %s%s", g.layout_note.empty() ? "-" : g.layout_note.c_str(),
                        app.layouts.busy() ? " (laying out...)" : "");
    if (shown.graph) legend(shown.trace);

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
        draw_canvas(app, dl, shown, p0, p1);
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
