// GuiApp's actions of the graph view beyond picking a node: the search field, the heaviest
// route and its playback, the posture thumbnails (gui_app.h).
#include <stdexcept>

#include "app/gui/gui_app.h"
#include "app/gui/node_search.h"
#include "app/gui/node_thumbnails.h"

namespace sg {

void GuiApp::search_graph(const std::string& query) {
  GraphSearchState& s = graph_view.search;
  const DisplayedGraph shown = experiment.displayed_graph();
  if (!shown.graph) throw std::invalid_argument("no graph to search");
  const bool again = query == s.query && !s.found.empty();
  if (query != s.text.data()) {  // asked by a script or a test: the field shows it too
    s.text.fill('\0');
    query.copy(s.text.data(), s.text.size() - 1);
  }
  const NodeSearch found = search_nodes(*shown.graph, query);
  s.query = query;
  s.found = found.nodes;
  s.message = found.message;
  s.failed = found.nodes.empty();
  if (found.nodes.empty()) {
    s.next = 0;
    if (found.message.empty()) return;  // an empty field: nothing asked
    throw std::invalid_argument(found.message);
  }
  if (!again) s.next = 0;
  const NodeId id = found.nodes[s.next % found.nodes.size()];
  s.next = (s.next + 1) % found.nodes.size();
  select_node(id);
  if (graph_view.layout && graph_view.layout_base == shown.base)
    if (const NodePlacement* p =
            id < graph_view.layout->nodes.size() ? graph_view.layout->find(id) : nullptr) {
      graph_view.view.centre = p->centre;
      graph_view.auto_fit = false;
    }
}

const HeaviestRoute* GuiApp::current_route() {
  GraphRouteState& r = graph_view.route;
  if (r.playing) return r.route ? &*r.route : nullptr;
  if ((!r.shown && !r.played_s) || !graph_view.selected) {
    r.route.reset();
    return nullptr;
  }
  const DisplayedGraph shown = experiment.displayed_graph();
  if (!shown.graph || *graph_view.selected >= shown.graph->node_count()) return nullptr;
  // A trace's weights count this replay only: the route follows the recorded graph's.
  std::shared_ptr<const MotionGraph> graph = shown.graph;
  const NodeId start = *graph_view.selected;
  if (shown.trace) {
    const auto& recorded = experiment.graph();
    if (recorded && start < recorded->node_count() &&
        shown.graph->node(start).origin == Origin::Offline)
      graph = recorded;
  }
  if (!r.route || r.graph != graph || r.route->nodes.front() != start) {
    r.graph = graph;
    r.route = heaviest_route(*graph, start, kRouteMaxEdges);
    r.played_s.reset();
  }
  return &*r.route;
}

void GuiApp::play_route() {
  if (!graph_view.selected) throw std::invalid_argument("pick a node to play its route from");
  GraphRouteState& r = graph_view.route;
  r.playing = false;
  r.played_s = 0.0;  // current_route keeps the route while a playback is on
  if (!current_route()) throw std::invalid_argument("no route from this node");
  r.played_s = 0.0;
  r.playing = true;
  viewport.source = ViewportSource::GraphNode;
  viewport.reframe = true;
}

void GuiApp::stop_route() {
  graph_view.route.playing = false;
  graph_view.route.played_s.reset();
}

NodeThumbnails& GuiApp::node_thumbnails() {
  if (!thumbnails_) thumbnails_ = std::make_unique<NodeThumbnails>();
  return *thumbnails_;
}

}  // namespace sg
