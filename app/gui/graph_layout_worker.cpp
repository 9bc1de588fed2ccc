#include "app/gui/graph_layout_worker.h"

#include <exception>

#include "app/gui/layout_alignment.h"
#include "render/edge_splines.h"
#include "render/online_placement.h"

namespace sg {

using Clock = std::chrono::steady_clock;

std::size_t offline_node_count(const MotionGraph& graph) {
  std::size_t n = 0;
  for (const Node& node : graph.nodes())
    if (node.origin == Origin::Offline) ++n;
  return n;
}

LayoutOptions layout_options_for(std::size_t nodes) {
  LayoutOptions o;
  if (nodes > kVoronoiUpToNodes) {
    // Straight edges: the router needs the nodes apart (no overlap removal here), and at this
    // size a drawing zoomed out to fit shows no curve anyway.
    o.edge_curves = false;
    o.engine = LayoutEngine::Sfdp;
    o.overlap = "false";
  } else {
    o.engine = LayoutEngine::Neato;
    // Edges as Graphviz's splines (render/edge_splines.h), routed by the worker once the
    // positions are out (compute_splines).
    o.edge_curves = false;
    o.route_splines = nodes <= kSplinesUpToNodes;
    o.spline_timeout_s = kSplineTimeoutSeconds;
  }
  return o;
}

GraphLayoutWorker::GraphLayoutWorker(double min_interval_s) : min_interval_s_(min_interval_s) {
  thread_ = std::thread([this] { thread_main(); });
}

GraphLayoutWorker::~GraphLayoutWorker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    pending_.reset();
    splines_unwanted_ = true;
  }
  changed_.notify_all();
  thread_.join();  // a Graphviz layout in progress cannot be interrupted: it finishes first
}

void GraphLayoutWorker::request(LayoutRequest request) {
  if (!request.graph) return;
  {
    std::lock_guard lock(mutex_);
    if (request.graph == last_requested_) return;
    last_requested_ = request.graph;
    pending_ = std::move(request);
    splines_unwanted_ = true;
  }
  changed_.notify_all();
}

std::optional<LayoutResult> GraphLayoutWorker::take() {
  std::lock_guard lock(mutex_);
  std::optional<LayoutResult> r = std::move(finished_);
  finished_.reset();
  return r;
}

bool GraphLayoutWorker::busy() const {
  std::lock_guard lock(mutex_);
  return computing_ || pending_.has_value();
}

bool GraphLayoutWorker::wait_idle(double timeout_s) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                           [&] { return !computing_ && !pending_; });
}

void GraphLayoutWorker::thread_main() {
  for (;;) {
    LayoutRequest request;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      // Throttle: wait out the interval; newer requests replace this one meanwhile.
      const auto next_start = last_start_ + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(min_interval_s_));
      if (Clock::now() < next_start) {
        changed_.wait_until(lock, next_start, [&] { return quit_; });
        if (quit_) return;
        if (!pending_) continue;
      }
      request = std::move(*pending_);
      pending_.reset();
      computing_ = true;
      last_start_ = Clock::now();
    }
    LayoutResult result = compute(request);
    // The positions go out at once; the splines follow in a second result for the same graph,
    // unless a newer graph is waiting (a recording grows faster than its edges are routed).
    const bool route = result.full && result.layout &&
                       layout_options_for(request.graph->node_count()).route_splines;
    bool routing = false;
    {
      std::lock_guard lock(mutex_);
      finished_ = result;
      routing = route && !pending_ && !quit_;
      computing_ = routing;
      splines_unwanted_ = !routing;
    }
    changed_.notify_all();
    if (!routing) continue;
    LayoutResult curved = compute_splines(result);
    {
      std::lock_guard lock(mutex_);
      if (!pending_) finished_ = std::move(curved);  // replaces the positions if not taken yet
      computing_ = false;
    }
    changed_.notify_all();
  }
}

LayoutResult GraphLayoutWorker::compute_splines(const LayoutResult& positions) {
  const auto start = Clock::now();
  GraphLayout layout = *positions.layout;
  const SplineRouting r = route_edge_splines(*positions.graph, layout, kSplineTimeoutSeconds,
                                             [this] { return splines_unwanted_.load(); });
  layout.spline_note = r.problem.empty()
                           ? std::to_string(r.routed) + " of " +
                                 std::to_string(positions.graph->edge_count()) + " edges routed"
                           : r.problem;
  LayoutResult out = positions;
  out.layout = std::make_shared<const GraphLayout>(std::move(layout));
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  out.splines = true;
  // A trace of this graph reuses the curved layout (a cancelled routing left it straight).
  if (r.problem.empty()) {
    if (offline_layout_ == positions.layout) offline_layout_ = out.layout;
    if (last_layout_ == positions.layout) last_layout_ = out.layout;
  }
  return out;
}

LayoutResult GraphLayoutWorker::compute(const LayoutRequest& request) {
  const auto start = Clock::now();
  const MotionGraph& graph = *request.graph;
  LayoutResult result;
  result.graph = request.graph;
  result.base = request.base;
  try {
    const bool reuse = offline_layout_ && request.base == offline_base_ &&
                       offline_node_count(graph) == offline_nodes_ &&
                       offline_nodes_ == offline_layout_->nodes.size();
    if (reuse) {
      if (graph.node_count() == offline_nodes_)
        result.layout = offline_layout_;
      else if (last_layout_ && last_base_ == request.base &&
               last_layout_->nodes.size() == graph.node_count())
        result.layout = last_layout_;  // no new online states since the last request
      else
        result.layout =
            std::make_shared<const GraphLayout>(place_online_nodes(graph, *offline_layout_));
    } else {
      GraphLayout layout = layout_graph(graph, layout_options_for(graph.node_count()));
      if (offline_layout_ && offline_base_ == request.base) align_layout(layout, *offline_layout_);
      layout.bounds = node_bounds(layout);
      auto shared = std::make_shared<const GraphLayout>(std::move(layout));
      offline_layout_ = shared;
      offline_base_ = request.base;
      offline_nodes_ = offline_node_count(graph);
      result.layout = shared;
      result.full = true;
    }
    last_layout_ = result.layout;
    last_base_ = request.base;
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace sg
