// The offscreen renderer on llvmpipe (OSMesa): one 1280x720 frame of the robot on the rough
// terrain with the grid and a trail (draw + glFinish), with and without 4x multisampling; and
// what it costs to get that frame into a file: glReadPixels (+ row flip) and PNG encoding at
// zlib level 1. Target: a frame well under 100 ms.
//
// llvmpipe renders on the CPU, so other processes on the machine slow it down: each benchmark
// is repeated and the minimum over the repetitions is reported beside the mean (noise on a
// shared machine only ever adds time).
#include <benchmark/benchmark.h>

#include <glad/gl.h>

#include <memory>

#include "core/experiment/open_loop_run.h"
#include "core/robot/robot_loader.h"
#include "core/sim/simulation.h"
#include "keyframes/motion_file.h"
#include "render/osmesa_context.h"
#include "render/png_io.h"
#include "render/robot_camera.h"
#include "render/robot_renderer.h"
#include "render/simulation_scene.h"

namespace {

constexpr int kWidth = 1280, kHeight = 720;

// Wall time (llvmpipe draws on worker threads), 5 repetitions of at least a second, and their
// minimum.
void repeated(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MinTime(1.0)
      ->Repetitions(5)
      ->ComputeStatistics(
          "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); })
      ->ReportAggregatesOnly(true);
}

// The crawl's start posture settled on rough terrain, with a short trail: a typical snapshot.
struct Setup {
  sg::RobotModel robot =
      sg::load_robot(std::string(SG_SOURCE_DIR) + "/assets/robot/humanoid22.urdf");
  sg::Motion motion = sg::load_motion(std::string(SG_SOURCE_DIR) + "/assets/motions/crawl.json",
                                      robot.joint_limits());
  sg::Simulation sim{robot, sg::Condition::parse("rough:1"), sg::SimConfig{},
                     sg::start_posture(motion), sg::start_rpy(motion)};
  sg::OsMesaContext context{kWidth, kHeight};
  sg::Scene scene;
  sg::OrbitCamera camera;

  Setup() {
    sim.settle(0.5);
    std::vector<Eigen::Vector3d> trail;
    for (int i = 0; i < 100; ++i)
      trail.push_back(sim.center_of_mass() +
                      Eigen::Vector3d(-0.002 * i, 0.01 * std::sin(0.2 * i), 0));
    scene = sg::simulation_scene(sim, {}, trail);
    camera = sg::camera_on_robot(sg::CameraPreset::ThreeQuarter, robot, scene.link_poses,
                                 sim.center_of_mass(), kWidth, kHeight);
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

void render_frames(benchmark::State& state, int msaa_samples) {
  Setup& s = setup();
  s.context.make_current();
  sg::RendererOptions options;
  options.msaa_samples = msaa_samples;
  sg::RobotRenderer renderer(options);
  renderer.draw(s.scene, s.camera, kWidth, kHeight);  // first frame: shader compilation
  glFinish();
  for (auto _ : state) {
    renderer.draw(s.scene, s.camera, kWidth, kHeight);
    glFinish();
  }
  state.counters["samples"] = renderer.msaa_samples();
  state.counters["tiles"] =
      s.scene.terrain ? static_cast<double>(s.scene.terrain->tiles.size()) : 0;
}

// The renderer's default: no multisampling (what an interactive view on llvmpipe uses).
void BM_FrameRoughTerrain(benchmark::State& state) {
  render_frames(state, 0);
}
BENCHMARK(BM_FrameRoughTerrain)->Apply(repeated);

// With the 4x multisampling of still images (snapshot, thumbnails).
void BM_FrameRoughTerrainMsaa4(benchmark::State& state) {
  render_frames(state, sg::kStillImageSamples);
}
BENCHMARK(BM_FrameRoughTerrainMsaa4)->Apply(repeated);

// The same frames on flat ground: what the 800-odd tiles cost.
void flat_frames(benchmark::State& state, int msaa_samples) {
  Setup& s = setup();
  const sg::Terrain flat;
  const sg::Terrain* rough = s.scene.terrain;
  s.scene.terrain = &flat;
  render_frames(state, msaa_samples);
  s.scene.terrain = rough;
}
void BM_FrameFlat(benchmark::State& state) {
  flat_frames(state, 0);
}
BENCHMARK(BM_FrameFlat)->Apply(repeated);
void BM_FrameFlatMsaa4(benchmark::State& state) {
  flat_frames(state, sg::kStillImageSamples);
}
BENCHMARK(BM_FrameFlatMsaa4)->Apply(repeated);

// Where the default frame's time goes: the same rough frame without the robot's shadow (no
// caster pass, no lookups), and a frame with nothing in it (clear, resolve, glFinish: what
// any frame costs on llvmpipe at this size).
void BM_FrameRoughNoShadow(benchmark::State& state) {
  Setup& s = setup();
  s.scene.draw_shadow = false;
  render_frames(state, 0);
  s.scene.draw_shadow = true;
}
BENCHMARK(BM_FrameRoughNoShadow)->Apply(repeated);
void BM_FrameEmpty(benchmark::State& state) {
  Setup& s = setup();
  const sg::Scene full = s.scene;
  s.scene = sg::Scene{};
  render_frames(state, 0);
  s.scene = full;
}
BENCHMARK(BM_FrameEmpty)->Apply(repeated);

// The first frame of a new renderer: shaders compiled and meshes uploaded, then one frame.
void BM_FirstFrame(benchmark::State& state) {
  Setup& s = setup();
  s.context.make_current();
  for (auto _ : state) {
    sg::RobotRenderer renderer;
    renderer.draw(s.scene, s.camera, kWidth, kHeight);
    glFinish();
  }
}
BENCHMARK(BM_FirstFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_ReadPixels(benchmark::State& state) {
  Setup& s = setup();
  s.context.make_current();
  sg::RobotRenderer renderer;
  renderer.draw(s.scene, s.camera, kWidth, kHeight);
  for (auto _ : state) benchmark::DoNotOptimize(s.context.read_pixels());
}
BENCHMARK(BM_ReadPixels)->Apply(repeated);

void BM_ReadbackAndPngLevel1(benchmark::State& state) {
  Setup& s = setup();
  s.context.make_current();
  sg::RobotRenderer renderer;
  renderer.draw(s.scene, s.camera, kWidth, kHeight);
  size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = sg::encode_png(s.context.read_pixels(), 1);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1024.0;
}
BENCHMARK(BM_ReadbackAndPngLevel1)->Apply(repeated);

}  // namespace
