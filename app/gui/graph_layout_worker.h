// Graph layouts for the graph view, computed on a thread of their own: Graphviz takes from
// a fraction of a second to seconds (STACK.md) and holds a process-wide lock, so it never runs
// on the UI thread. The UI asks for a layout whenever the graph it shows changes; requests
// that arrive while one is computed replace each other (only the newest is laid out), and
// layouts start at most every min_interval seconds, so a growing recording is re-laid out a
// few times a second at most. The UI keeps drawing the last finished layout meanwhile.
//
// What is computed for a request:
//  - a replay's trace (same base as the last full layout, same offline nodes): the offline
//    layout as it is, with the online-only states placed beside their nearest offline node
//    (render/online_placement.h) — no Graphviz, so the offline nodes never move during a replay;
//  - anything else: a full Graphviz layout (layout_options_for: engine and overlap removal by
//    size), turned onto the previous layout of the same base (layout_alignment.h) so that a
//    growing graph stays where it was.
//
// A Graphviz run cannot be interrupted, so its time is bounded by the choice of engine. Measured
// here on ring-like graphs (a chain through the cycle with skips, as periodic motions record):
// neato with Voronoi overlap removal 0.24 s at 300 nodes, 0.65 s at 600, 1.7 s at 1,000; sfdp
// with Voronoi 8 s at 1,000 and minutes at 2,000; sfdp without overlap removal 0.67 s at 1,000
// and 1.5 s at 2,000. Hence neato + Voronoi (the figures' drawing) up to 600 nodes, sfdp with
// overlaps left in above: in a view that zooms, a few touching nodes cost less than a frozen
// graph. Up to kSplinesUpToNodes the edges are then routed as splines around the nodes
// (render/edge_splines.h, in a child process that is killed after kSplineTimeoutSeconds): the
// positions are published first, the curved layout after them unless a newer graph waits, and
// wait_idle() waits for both; a newer request or the worker's end stops the router. Above, and for
// an edge the router gave nothing, the view draws a straight line.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "render/graph_layout.h"

namespace sg {

struct LayoutRequest {
  std::shared_ptr<const MotionGraph> graph;
  std::uint64_t base = 0;  // layout family (see Experiment::displayed_graph)
};

struct LayoutResult {
  std::shared_ptr<const GraphLayout> layout;  // null when it failed
  std::shared_ptr<const MotionGraph> graph;   // the graph it was computed for
  std::uint64_t base = 0;
  double seconds = 0;    // wall time it took
  bool full = false;     // a Graphviz layout (false: reused the offline layout)
  bool splines = false;  // the full layout again, its edges now routed as splines
  std::string error;
};

class GraphLayoutWorker {
 public:
  explicit GraphLayoutWorker(double min_interval_s = 0.5);
  ~GraphLayoutWorker();
  GraphLayoutWorker(const GraphLayoutWorker&) = delete;
  GraphLayoutWorker& operator=(const GraphLayoutWorker&) = delete;

  // Asks for a layout of this graph; a request for the graph already laid out or pending
  // (same pointer) does nothing.
  void request(LayoutRequest request);
  // The newest finished layout not yet taken.
  std::optional<LayoutResult> take();
  bool busy() const;
  // Until nothing is pending or computing; false after timeout_s.
  bool wait_idle(double timeout_s) const;

 private:
  void thread_main();
  LayoutResult compute(const LayoutRequest& request);
  LayoutResult compute_splines(const LayoutResult& positions);

  const double min_interval_s_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<LayoutRequest> pending_;
  std::shared_ptr<const MotionGraph> last_requested_;
  std::optional<LayoutResult> finished_;
  bool computing_ = false;
  bool quit_ = false;
  // Set with pending_ or quit_ (under the mutex) and read by the spline router's wait, which
  // gives up: the curves of a graph already replaced, or of an app closing, are not wanted.
  std::atomic<bool> splines_unwanted_{false};
  // Worker-thread only: the last full layout and the last result, for reuse and alignment.
  std::shared_ptr<const GraphLayout> offline_layout_;
  std::uint64_t offline_base_ = 0;
  std::size_t offline_nodes_ = 0;
  std::shared_ptr<const GraphLayout> last_layout_;
  std::uint64_t last_base_ = 0;
  std::chrono::steady_clock::time_point last_start_{};
  std::thread thread_;
};

// The layout settings the app uses for a graph of this many nodes (see above).
LayoutOptions layout_options_for(std::size_t nodes);
inline constexpr std::size_t kVoronoiUpToNodes = 600;
// Splines up to this size: neato's router costs about a second at 43 nodes and 115 edges
// here, and grows faster than the edges times the nodes. The longest wait for them; past it
// the layout keeps straight edges.
inline constexpr std::size_t kSplinesUpToNodes = 200;
inline constexpr double kSplineTimeoutSeconds = 8;

// Offline nodes of a graph (recorded, not met only online).
std::size_t offline_node_count(const MotionGraph& graph);

}  // namespace sg
