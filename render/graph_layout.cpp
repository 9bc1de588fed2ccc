#include "render/graph_layout.h"

#include <cstdio>
#include <stdexcept>

#include "render/edge_splines.h"
#include "render/graphviz_readback.h"
#include "render/graphviz_session.h"

namespace sg {

namespace {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// Engine settings that keep layout time bounded and the drawing free of overlaps.
void set_engine_attributes(Agraph_t* g, LayoutEngine engine, const LayoutOptions& options) {
  switch (engine) {
    case LayoutEngine::Dot:
      // Network simplex is what made dot take minutes on tangled graphs: cap its iterations
      // at 2 x nodes (both passes), and shorten the crossing-minimisation search.
      set_attribute(g, "nslimit", "2");
      set_attribute(g, "nslimit1", "2");
      set_attribute(g, "mclimit", "0.5");
      set_attribute(g, "searchsize", "30");
      set_attribute(g, "nodesep", number(options.separation_pt / 72.0 + 0.1));
      break;
    case LayoutEngine::Neato:
    case LayoutEngine::Sfdp:
    case LayoutEngine::Automatic:
      set_attribute(g, "overlap", options.overlap);
      // "+N": an additive margin in points (written without operator+ on a literal, which
      // trips GCC 12's false -Wrestrict positive).
      set_attribute(g, "sep", std::string(1, '+').append(number(options.separation_pt)));
      set_attribute(g, "splines", "false");  // straight edges: spline routing of ~10^3 edges
                                             // around obstacles costs seconds
      break;
  }
}

}  // namespace

const NodePlacement* GraphLayout::find(NodeId id) const {
  if (id < nodes.size() && nodes[id].id == id) return &nodes[id];
  for (const NodePlacement& p : nodes)
    if (p.id == id) return &p;
  return nullptr;
}

LayoutEngine choose_engine(std::size_t node_count, const LayoutOptions& options) {
  if (options.engine != LayoutEngine::Automatic) return options.engine;
  return node_count > options.sfdp_above_nodes ? LayoutEngine::Sfdp : LayoutEngine::Neato;
}

std::string engine_name(LayoutEngine engine) {
  switch (engine) {
    case LayoutEngine::Dot:
      return "dot";
    case LayoutEngine::Sfdp:
      return "sfdp";
    case LayoutEngine::Neato:
    case LayoutEngine::Automatic:
      break;
  }
  return "neato";
}

GraphLayout layout_graph(const MotionGraph& graph, const LayoutOptions& options) {
  const LayoutEngine engine = choose_engine(graph.node_count(), options);
  GraphLayout out;
  {
    GraphvizSession gv("layout");
    Agraph_t* g = gv.graph();
    set_engine_attributes(g, engine, options);
    const std::string diameter = number(options.node_diameter_in);
    set_default_attribute(g, AGNODE, "shape", "circle");
    set_default_attribute(g, AGNODE, "fixedsize", "true");
    set_default_attribute(g, AGNODE, "width", diameter);
    set_default_attribute(g, AGNODE, "height", diameter);
    set_default_attribute(g, AGNODE, "fontsize", number(options.font_size));

    std::vector<Agnode_t*> nodes;
    nodes.reserve(graph.node_count());
    for (const Node& n : graph.nodes()) nodes.push_back(gv.node(std::to_string(n.id)));
    std::vector<Agedge_t*> edges;
    edges.reserve(graph.edge_count());
    for (const Edge& e : graph.edges()) edges.push_back(gv.edge(nodes[e.from], nodes[e.to]));

    gv.layout(engine_name(engine));
    out.engine = engine_name(engine);
    out.bounds = bounds_of(g);
    out.nodes.reserve(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) out.nodes.push_back(placement_of(nodes[i], i));
    if (options.edge_curves && !options.route_splines) {
      out.edges.reserve(edges.size());
      for (std::size_t i = 0; i < edges.size(); ++i)
        out.edges.push_back(curve_of(edges[i], graph.edge(i).from, graph.edge(i).to));
    }
  }  // the session's lock goes before the router's output is read (under the same lock)
  if (options.edge_curves && options.route_splines) {
    const SplineRouting r = route_edge_splines(graph, out, options.spline_timeout_s);
    out.spline_note = r.problem.empty() ? std::to_string(r.routed) + " of " +
                                              std::to_string(graph.edge_count()) + " edges routed"
                                        : r.problem;
  }
  return out;
}

}  // namespace sg
