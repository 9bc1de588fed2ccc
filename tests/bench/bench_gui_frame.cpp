// The desktop app's frame on the headless path (OSMesa, llvmpipe): the whole UI — menus, dope
// sheet, pose panel, experiment panel, the 3D viewport and the graph view — built and drawn at
// 1280x800, with a 2,000-node graph in the graph view. The layout is computed before timing
// (by the app's own layout thread, sfdp at this size); what is timed is one frame as the app
// runs it: ImGui frame, panels, viewport render into its texture, ImGui draw, glFinish. The
// robot moves every frame (the playhead advances) unless the benchmark's name says Still.
//
// The graph is ring-like with local cross-links, the shape a periodic motion records (a chain
// through the cycle, skips where a transition jumped a node). Repeated, minimum reported beside
// the mean: llvmpipe draws on the CPU and a shared machine only ever adds time. The CPU
// column is the UI thread's; llvmpipe rasterises on threads of its own, so real time is the
// frame time. Measured figures: docs/app.md.
#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <imgui.h>

#include <cmath>
#include <memory>

#include "keyframes/motion_file.h"
#include "tests/app/headless_app.h"

namespace {

constexpr int kWidth = 1280, kHeight = 800;

void repeated(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MinTime(1.0)
      ->Repetitions(3)
      ->ComputeStatistics(
          "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); })
      ->ReportAggregatesOnly(true);
}

std::shared_ptr<const sg::MotionGraph> ring_graph(std::size_t nodes) {
  sg::GraphMetadata m;
  m.motion_name = "bench";
  m.joint_names = {"a", "b"};
  m.encoder_sigma = Eigen::VectorXd::Constant(2, 1.0 / 3.0);
  m.fsr_sigma = Eigen::VectorXd(0);
  m.time_scale = 1.0;
  m.period = 1.5;
  m.sample_period = 0.002;
  m.dwell_bin_width = 0.002;
  m.executions = 100;
  auto g = std::make_shared<sg::MotionGraph>(m);
  for (std::size_t i = 0; i < nodes; ++i) {
    const double phase = 2 * M_PI * static_cast<double>(i) / static_cast<double>(nodes);
    const double wobble = 3 * std::sin(37.0 * static_cast<double>(i));
    g->add_node(
        {Eigen::Vector2d((100 + wobble) * std::cos(phase), (100 + wobble) * std::sin(phase)),
         Eigen::VectorXd(0), m.period * static_cast<double>(i) / static_cast<double>(nodes)},
        0.0, 0, sg::Origin::Offline);
  }
  for (std::size_t i = 0; i < nodes; ++i) {
    const sg::EdgeId e = g->add_edge(i, (i + 1) % nodes, sg::Origin::Offline);
    g->edge(e).weight = 5;
    g->edge(e).dwell.add(4, 5);
    if (i % 3 == 0) {
      const sg::EdgeId skip = g->add_edge(i, (i + 3) % nodes, sg::Origin::Offline);
      g->edge(skip).weight = 1;
      g->edge(skip).dwell.add(6, 1);
    }
  }
  return g;
}

// The app with the motion's fourth key selected and, when given, a laid-out graph.
struct App : sg::test::HeadlessApp {
  explicit App(std::shared_ptr<const sg::MotionGraph> graph, sg::ViewMode mode)
      : HeadlessApp(kWidth, kHeight) {
    app.editor.select_key(3);
    app.set_view_mode(mode);
    if (graph) app.experiment.set_graph(std::move(graph), "bench");
    frame();  // asks for the layout
    app.wait_layout(600);
    frame();  // takes it
    frame();
  }
};

// still: nothing changes between frames (an editor pose being looked at), so the viewport's
// picture is shown again without drawing it (render/scene_picture.h). Otherwise the playhead
// moves by a frame of 60 Hz before each frame: the robot moves, as while a motion plays or a
// simulation runs, and the viewport is drawn every frame.
// pan: the graph view moves by a pixel before each frame, so its canvas is drawn every frame
// (a drag; the canvas is otherwise drawn again only when the graph changes, at most 10 times a
// second during a recording or a replay).
void run(benchmark::State& state, std::shared_ptr<const sg::MotionGraph> graph, sg::ViewMode mode,
         bool still, bool pan = false) {
  App a(std::move(graph), mode);
  std::size_t drawn = 0, frames = 0;
  for (auto _ : state) {
    if (!still) a.app.editor.set_playhead(std::fmod(a.app.editor.playhead() + 1.0 / 60, 1.5));
    if (pan) a.app.graph_view.view.pan(frames % 2 ? 1 : -1, 0);
    a.frame();
    drawn += a.app.frame_info.viewport_drawn ? 1 : 0;
    ++frames;
  }
  state.counters["nodes_drawn"] = static_cast<double>(a.app.frame_info.nodes.size());
  state.counters["vertices"] = static_cast<double>(ImGui::GetDrawData()->TotalVtxCount);
  state.counters["viewport_drawn"] = static_cast<double>(drawn) / static_cast<double>(frames);
}

void BM_GuiFrameNoGraph(benchmark::State& state) {
  run(state, nullptr, sg::ViewMode::Both, false);
}
BENCHMARK(BM_GuiFrameNoGraph)->Apply(repeated);

void BM_GuiFrame2000NodeGraph(benchmark::State& state) {
  run(state, ring_graph(2000), sg::ViewMode::Both, false);
}
BENCHMARK(BM_GuiFrame2000NodeGraph)->Apply(repeated);

void BM_GuiFrame2000NodeGraphStill(benchmark::State& state) {
  run(state, ring_graph(2000), sg::ViewMode::Both, true);
}
BENCHMARK(BM_GuiFrame2000NodeGraphStill)->Apply(repeated);

void BM_GuiFrame2000NodeGraphPanning(benchmark::State& state) {
  run(state, ring_graph(2000), sg::ViewMode::Both, false, true);
}
BENCHMARK(BM_GuiFrame2000NodeGraphPanning)->Apply(repeated);

void BM_GuiFrame2000NodeGraphLarge(benchmark::State& state) {
  run(state, ring_graph(2000), sg::ViewMode::Graph, false);
}
BENCHMARK(BM_GuiFrame2000NodeGraphLarge)->Apply(repeated);

}  // namespace
