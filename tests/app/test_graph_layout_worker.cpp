// The layout thread: a layout arrives without the caller waiting on Graphviz, a replay's trace
// is drawn on the offline layout (offline nodes exactly where they were, online-only states
// beside them), and a new family gets a layout of its own.
#include <gtest/gtest.h>

#include "app/gui/graph_layout_worker.h"
#include "tests/render/figure_fixtures.h"

namespace sg {
namespace {

LayoutResult next_result(GraphLayoutWorker& w) {
  EXPECT_TRUE(w.wait_idle(60));
  std::optional<LayoutResult> r = w.take();
  EXPECT_TRUE(r.has_value());
  return r ? *r : LayoutResult{};
}

TEST(GraphLayoutWorker, LaysOutOffTheCallersThreadAndReusesTheOfflineLayoutForATrace) {
  GraphLayoutWorker worker(0.0);
  auto ring = std::make_shared<const MotionGraph>(test::ring());
  worker.request({ring, 1});
  const LayoutResult offline = next_result(worker);
  ASSERT_TRUE(offline.layout) << offline.error;
  EXPECT_TRUE(offline.full);
  EXPECT_EQ(offline.layout->nodes.size(), 6u);
  EXPECT_EQ(offline.graph, ring);
  // The splines follow in a second result, the same places with every edge curved (or came
  // in the first, when it was taken after they were routed).
  EXPECT_TRUE(worker.wait_idle(60));
  const std::optional<LayoutResult> curved = worker.take();
  const LayoutResult& routed = curved ? *curved : offline;
  EXPECT_TRUE(routed.splines);
  EXPECT_EQ(routed.graph, ring);
  ASSERT_EQ(routed.layout->edges.size(), ring->edge_count()) << routed.layout->spline_note;
  for (const EdgeCurve& c : routed.layout->edges) EXPECT_GE(c.bezier.size(), 4u);
  for (NodeId i = 0; i < 6; ++i)
    EXPECT_DOUBLE_EQ(routed.layout->nodes[i].centre.x, offline.layout->nodes[i].centre.x);

  // The same request again does nothing.
  worker.request({ring, 1});
  EXPECT_TRUE(worker.wait_idle(10));
  EXPECT_FALSE(worker.take().has_value());

  auto trace = std::make_shared<const MotionGraph>(test::trace_of_ring(*ring));
  worker.request({trace, 1});
  const LayoutResult traced = next_result(worker);
  ASSERT_TRUE(traced.layout) << traced.error;
  EXPECT_FALSE(traced.full);  // no Graphviz: placed on the offline layout
  ASSERT_EQ(traced.layout->nodes.size(), 8u);
  for (NodeId i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(traced.layout->find(i)->centre.x, offline.layout->find(i)->centre.x);
    EXPECT_DOUBLE_EQ(traced.layout->find(i)->centre.y, offline.layout->find(i)->centre.y);
  }

  // Another family (another graph opened or recorded) is laid out afresh.
  auto again = std::make_shared<const MotionGraph>(test::ring());
  worker.request({again, 2});
  EXPECT_TRUE(next_result(worker).full);
  // A trace keeps the offline edges' curves.
  EXPECT_GE(traced.layout->edges.size(), 6u);
}

TEST(GraphLayoutWorker, NewerRequestsReplaceOlderOnesWhileThrottled) {
  GraphLayoutWorker worker(0.3);
  std::vector<std::shared_ptr<const MotionGraph>> graphs;
  for (int i = 0; i < 5; ++i) graphs.push_back(std::make_shared<const MotionGraph>(test::ring()));
  worker.request({graphs[0], 1});
  EXPECT_TRUE(worker.wait_idle(60));
  worker.take();
  for (int i = 1; i < 5; ++i) worker.request({graphs[static_cast<std::size_t>(i)], 1});
  const LayoutResult r = next_result(worker);
  EXPECT_EQ(r.graph, graphs[4]);  // only the newest was laid out
}

TEST(GraphLayoutWorker, LargeGraphsGetTheFastEngineWithoutOverlapRemovalOrSplines) {
  EXPECT_EQ(layout_options_for(100).engine, LayoutEngine::Neato);
  EXPECT_EQ(layout_options_for(100).overlap, "voronoi");
  EXPECT_EQ(layout_options_for(kVoronoiUpToNodes + 1).engine, LayoutEngine::Sfdp);
  EXPECT_EQ(layout_options_for(2000).overlap, "false");
  // Splines for small graphs, routed by the worker after the positions are out (so not by
  // layout_graph itself: no curves read back there); straight edges above.
  EXPECT_FALSE(layout_options_for(10).edge_curves);
  EXPECT_TRUE(layout_options_for(10).route_splines);
  EXPECT_FALSE(layout_options_for(kSplinesUpToNodes + 1).route_splines);
}

}  // namespace
}  // namespace sg
