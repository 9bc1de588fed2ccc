// The node inspector: the graph node clicked in the graph view — its time and origin, its
// recorded out-edges with weights and dwell modes, and the dwell-time histogram of one of them
// (Sec. II-A: the time spent on the tail before taking the transition). During a replay the
// edges are still the recorded graph's (the trace only counts what the replay did), plus the
// node's visits and the transitions the replay took from it.
#include <algorithm>
#include <cfloat>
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
                1000 * static_cast<double>(first) * e.dwell.bin_width(),
                1000 * static_cast<double>(last) * e.dwell.bin_width(), 1000 * e.dwell.mode());
  // PlotHistogram takes no negative ("fill") width in ImGui 1.86: give it the pixels.
  ImGui::PlotHistogram("##dwell", counts.data(), static_cast<int>(counts.size()), 0, overlay, 0,
                       FLT_MAX, ImVec2(ImGui::GetContentRegionAvail().x, 80));
}

void edge_table(const char* id, const MotionGraph& graph, NodeId node,
                std::optional<EdgeId>& selected) {
  if (!ImGui::BeginTable(
          id, 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV,
          ImVec2(0, 100)))
    return;
  ImGui::TableSetupColumn("to");
  ImGui::TableSetupColumn("weight");
  ImGui::TableSetupColumn("dwell mode");
  ImGui::TableSetupColumn("origin");
  ImGui::TableHeadersRow();
  for (const EdgeId eid : graph.out_edges(node)) {
    const Edge& e = graph.edge(eid);
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    char label[32];
    std::snprintf(label, sizeof label, "%zu", e.to);
    ImGui::PushID(static_cast<int>(eid));
    if (ImGui::Selectable(label, selected == eid, ImGuiSelectableFlags_SpanAllColumns))
      selected = eid;
    ImGui::PopID();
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

}  // namespace

void draw_node_panel(GuiApp& app) {
  if (begin_panel(app, Panel::Node)) {
    const DisplayedGraph shown = app.experiment.displayed_graph();
    GraphViewState& g = app.graph_view;
    if (!shown.graph || !g.selected || *g.selected >= shown.graph->node_count()) {
      ImGui::TextDisabled("Click a node in the graph view");
    } else {
      const Node& n = shown.graph->node(*g.selected);
      ImGui::Text("Node %zu   t = %.3f s", n.id, n.time);
      ImGui::Text("%s, made in run %d",
                  n.origin == Origin::Offline ? "recorded" : "met only online", n.execution + 1);
      if (ImGui::SmallButton("Posture in viewport")) {
        app.viewport.source = ViewportSource::GraphNode;
        app.viewport.reframe = true;
      }
      // The recorded edges: from the graph itself, or, for a trace, the graph it replays.
      const MotionGraph* recorded = shown.graph.get();
      if (shown.trace) {
        ImGui::Text("visits in this replay: %lld", static_cast<long long>(n.visits));
        std::string taken;
        for (const EdgeId eid : shown.graph->out_edges(n.id)) {
          const Edge& e = shown.graph->edge(eid);
          if (e.weight > 0)
            taken += (taken.empty() ? "" : ", ") + std::to_string(e.to) + " x" +
                     std::to_string(e.weight);
        }
        ImGui::TextWrapped("taken in this replay: %s", taken.empty() ? "-" : taken.c_str());
        const auto& offline = app.experiment.graph();
        recorded = offline && n.origin == Origin::Offline && n.id < offline->node_count()
                       ? offline.get()
                       : nullptr;
      }
      if (recorded) {
        std::size_t in_edges = 0;
        for (const Edge& e : recorded->edges()) in_edges += e.to == n.id;
        ImGui::Text("recorded: %zu out-edges, %zu in-edges", recorded->out_edges(n.id).size(),
                    in_edges);
        if (g.selected_edge && (*g.selected_edge >= recorded->edge_count() ||
                                recorded->edge(*g.selected_edge).from != n.id))
          g.selected_edge.reset();
        if (!g.selected_edge) g.selected_edge = recorded->heaviest_out_edge(n.id);
        edge_table("##edges", *recorded, n.id, g.selected_edge);
        if (g.selected_edge) {
          const Edge& e = recorded->edge(*g.selected_edge);
          ImGui::Text("time on %zu before going to %zu:", e.from, e.to);
          histogram(e);
        }
      }
    }
  }
  ImGui::End();
}

}  // namespace sg
