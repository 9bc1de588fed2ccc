// The node inspector: the graph node clicked in the graph view — its time, origin and visits,
// its edges with weights and dwell modes, and the dwell-time histogram of one out-edge
// (Sec. II-A: the time spent on the tail before taking the transition).
#include <algorithm>
#include <vector>

#include "app/gui/panels.h"

namespace sg {

namespace {

void histogram(const Edge& e) {
  if (e.dwell.empty()) {
    ImGui::TextDisabled("no dwell recorded on this edge");
    return;
  }
  const auto& bins = e.dwell.bins();
  const std::int64_t first = bins.begin()->first, last = bins.rbegin()->first;
  const std::int64_t n = std::min<std::int64_t>(last - first + 1, 400);
  std::vector<float> counts(static_cast<std::size_t>(n), 0.0f);
  for (const auto& [bin, count] : bins)
    if (bin - first < n) counts[static_cast<std::size_t>(bin - first)] = static_cast<float>(count);
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%.0f-%.0f ms, mode %.0f ms",
                1000 * first * e.dwell.bin_width(), 1000 * last * e.dwell.bin_width(),
                1000 * e.dwell.mode());
  ImGui::PlotHistogram("##dwell", counts.data(), static_cast<int>(counts.size()), 0, overlay, 0,
                       FLT_MAX, ImVec2(-1, 80));
}

}  // namespace

void draw_node_panel(GuiApp& app) {
  if (begin_panel(app, Panel::Node)) {
    const DisplayedGraph shown = app.experiment.displayed_graph();
    GraphViewState& g = app.graph_view;
    if (!shown.graph || !g.selected || *g.selected >= shown.graph->node_count()) {
      ImGui::TextDisabled("Click a node in the graph view");
    } else {
      const MotionGraph& graph = *shown.graph;
      const Node& n = graph.node(*g.selected);
      ImGui::Text("Node %zu  t = %.3f s  (%s, run %d)", n.id, n.time,
                  n.origin == Origin::Offline ? "offline" : "met only online", n.execution + 1);
      if (shown.trace) ImGui::Text("visits in this replay: %lld", static_cast<long long>(n.visits));
      if (ImGui::SmallButton("Posture in viewport")) {
        app.viewport.source = ViewportSource::GraphNode;
        app.viewport.reframe = true;
      }
      std::size_t in_edges = 0;
      for (const Edge& e : graph.edges()) in_edges += e.to == n.id;
      ImGui::Text("%zu out-edges, %zu in-edges", graph.out_edges(n.id).size(), in_edges);
      if (ImGui::BeginTable(
              "##edges", 4,
              ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV,
              ImVec2(0, 110))) {
        ImGui::TableSetupColumn("to");
        ImGui::TableSetupColumn("weight");
        ImGui::TableSetupColumn("dwell mode");
        ImGui::TableSetupColumn("origin");
        ImGui::TableHeadersRow();
        for (const EdgeId id : graph.out_edges(n.id)) {
          const Edge& e = graph.edge(id);
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          char label[32];
          std::snprintf(label, sizeof label, "%zu", e.to);
          if (ImGui::Selectable(label, g.selected_edge == id, ImGuiSelectableFlags_SpanAllColumns))
            g.selected_edge = id;
          ImGui::TableNextColumn();
          ImGui::Text("%lld", static_cast<long long>(e.weight));
          ImGui::TableNextColumn();
          if (e.dwell.empty())
            ImGui::TextDisabled("-");
          else
            ImGui::Text("%.0f ms", 1000 * e.dwell.mode());
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(e.origin == Origin::Offline ? "offline" : "online");
        }
        ImGui::EndTable();
      }
      if (g.selected_edge && *g.selected_edge < graph.edge_count() &&
          graph.edge(*g.selected_edge).from == n.id) {
        const Edge& e = graph.edge(*g.selected_edge);
        ImGui::Text("dwell on %zu before going to %zu:", e.from, e.to);
        histogram(e);
      }
    }
  }
  ImGui::End();
}

}  // namespace sg
