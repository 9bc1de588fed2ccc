#include "render/paper_figures.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/experiment/paper_protocol.h"
#include "keyframes/io/atomic_file.h"
#include "render/decision_figure.h"
#include "render/figure_region.h"
#include "render/graph_layout.h"
#include "render/path_figure.h"
#include "render/plots.h"

namespace sg {

namespace {

namespace fs = std::filesystem;

// Panel letters follow the paper: (a) identical conditions ... (e) rough terrain.
std::string fig4_title(const std::string& condition) {
  const std::vector<PaperReference>& refs = paper_references();
  for (std::size_t i = 0; i < refs.size(); ++i) {
    if (figure_file_stem(refs[i].condition) != figure_file_stem(condition)) continue;
    return std::string("Fig. 4(") + static_cast<char>('a' + i) + "): states visited replaying " +
           "through the graph, " + refs[i].label + " (" + refs[i].condition + ")";
  }
  return "Fig. 4: states visited replaying through the graph, condition " + condition;
}

std::string fig3_title(const Fig3Choice& choice, const GraphRegion& region) {
  if (choice.between)
    return "Fig. 3: part of the graph, the transition from node " +
           std::to_string(choice.between->first) + " to node " +
           std::to_string(choice.between->second);
  return "Fig. 3: part of the graph, the heaviest-edge route from node " +
         std::to_string(choice.start) + " (" + std::to_string(region.nodes.size() - 1) + " steps)";
}

struct PendingFile {
  std::string path;
  std::string bytes;
};

void add_pair(std::vector<PendingFile>& files, const fs::path& dir, const std::string& stem,
              std::string png, std::string svg) {
  files.push_back({(dir / (stem + ".png")).string(), std::move(png)});
  files.push_back({(dir / (stem + ".svg")).string(), std::move(svg)});
}

}  // namespace

std::string posture_folder(const std::string& out_dir) {
  return (fs::path(out_dir) / "postures").string();
}

std::string figure_file_stem(const std::string& condition) {
  std::string s = condition;
  for (char& c : s)
    if (c == '=' || c == ':' || c == ',' || c == '/' || c == ' ') c = '_';
  return s;
}

void check_trace_matches(const MotionGraph& graph, const MotionGraph& trace) {
  std::size_t offline = 0;
  for (const Node& n : trace.nodes()) {
    if (n.origin != Origin::Offline) continue;
    if (n.id != offline)
      throw std::invalid_argument("offline node " + std::to_string(n.id) +
                                  " comes after an online one: not a replay trace");
    ++offline;
  }
  if (offline != graph.node_count())
    throw std::invalid_argument("the trace holds " + std::to_string(offline) +
                                " offline nodes, the graph " + std::to_string(graph.node_count()) +
                                ": it was not replayed on this graph");
  for (NodeId id = 0; id < offline; ++id) {
    if (std::abs(trace.node(id).time - graph.node(id).time) > 1e-9 ||
        trace.node(id).angles.size() != graph.node(id).angles.size())
      throw std::invalid_argument("node " + std::to_string(id) +
                                  " differs from the graph's: the trace was not replayed on it");
  }
}

GraphRegion fig3_region(const MotionGraph& graph, const Fig3Choice& choice) {
  if (graph.node_count() == 0) throw std::invalid_argument("the graph has no nodes");
  auto check = [&](NodeId id) {
    if (id >= graph.node_count())
      throw std::invalid_argument("node " + std::to_string(id) + " is not in the graph (nodes 0-" +
                                  std::to_string(graph.node_count() - 1) + ")");
  };
  if (choice.between) {
    check(choice.between->first);
    check(choice.between->second);
    GraphRegion region = transition_region(graph, choice.between->first, choice.between->second);
    if (region.nodes.empty())
      throw std::invalid_argument("node " + std::to_string(choice.between->second) +
                                  " cannot be reached from node " +
                                  std::to_string(choice.between->first));
    return region;
  }
  check(choice.start);
  if (choice.steps < 1) throw std::invalid_argument("the route needs at least one step");
  return heaviest_walk(graph, choice.start, choice.steps);
}

std::vector<std::string> write_paper_figures(
    const std::string& out_dir, const MotionGraph& graph, const std::vector<ConditionTrace>& traces,
    const VelocityResults* results, const std::vector<DecisionShares>* decisions,
    const Fig3Choice& fig3, const PostureProvider& postures, const FigureStyle& style) {
  const fs::path dir(out_dir);
  for (const ConditionTrace& t : traces) check_trace_matches(graph, *t.trace);
  const GraphRegion fig3_part = fig3_region(graph, fig3);

  std::vector<PendingFile> files;
  const GraphLayout layout = layout_graph(graph);
  {
    GraphFigure f = draw_graph_figure(graph, layout, style);
    add_pair(files, dir, "fig2_graph", std::move(f.png), std::move(f.svg));
  }
  // The posture pictures must exist on disk before Graphviz draws Fig. 3 from them.
  if (postures) fs::create_directories(posture_folder(out_dir));
  {
    GraphFigure f =
        draw_path_figure(graph, fig3_part, postures, out_dir, fig3_title(fig3, fig3_part), style);
    add_pair(files, dir, "fig3_postures", std::move(f.png), std::move(f.svg));
  }
  for (const ConditionTrace& t : traces) {
    GraphFigure f = draw_trace_figure(*t.trace, layout, fig4_title(t.condition), style);
    add_pair(files, dir, "fig4_" + figure_file_stem(t.condition), std::move(f.png),
             std::move(f.svg));
  }
  if (results) {
    PlotImage bars = velocity_bar_chart(*results);
    add_pair(files, dir, "velocity_bars", std::move(bars.png), std::move(bars.svg));
    for (const ConditionVelocities& c : results->conditions) {
      PlotImage p = velocity_time_plot(c);
      add_pair(files, dir, "velocity_" + figure_file_stem(c.condition), std::move(p.png),
               std::move(p.svg));
    }
  }
  if (decisions) {
    PlotImage chart = decision_shares_chart(*decisions);
    add_pair(files, dir, "decisions", std::move(chart.png), std::move(chart.svg));
  }
  std::vector<std::string> written;
  for (const PendingFile& f : files) {
    write_file_atomically(f.path, f.bytes);
    written.push_back(f.path);
  }
  return written;
}

}  // namespace sg
