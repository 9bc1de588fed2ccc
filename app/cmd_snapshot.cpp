// sensegraph snapshot --motion M --out PNG: the robot at one moment of an open-loop run,
// rendered offscreen (OSMesa) with its terrain, the ground grid and the centre-of-mass trail.
#include <cmath>
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "app/sim_options.h"
#include "core/experiment/com_trail.h"
#include "core/experiment/keyframe_source.h"
#include "core/experiment/open_loop_run.h"
#include "core/experiment/run_loop.h"
#include "keyframes/io/input_error.h"
#include "render/osmesa_context.h"
#include "render/png_io.h"
#include "render/robot_camera.h"
#include "render/robot_renderer.h"
#include "render/simulation_scene.h"

namespace sg {

namespace {

const std::vector<OptionSpec> kOptions = {
    sim_option::motion(),
    sim_option::condition(),
    {"time", true, "T",
     "seconds of motion before the picture (default 0: the start posture after settling)"},
    sim_option::seed("random seed: ODE constraint order, rough terrain (default 1)"),
    {"camera", true, "PRESET", "three_quarter (default), side, front or top"},
    {"width", true, "W", "image width in pixels (default 1280)"},
    {"height", true, "H", "image height in pixels (default 720)"},
    {"color", true, "MODE",
     "links (a colour per limb, default) or fsr (grey to red by touch-sensor force)"},
    {"fsr-max", true, "N", "force in newtons drawn fully red with --color fsr (default 10)"},
    sim_option::robot(),
    sim_option::package_path(),
    {"out", true, "PNG", "the image to write (written atomically)"},
};

const SimOptionRules kRules = {"snapshot", /*graph=*/false, /*duration=*/false,
                               "'noise' applies to graph replay (sensegraph paper); a snapshot "
                               "of an open-loop run has no servo noise"};

int image_size(const CliArgs& args, const char* name, int fallback) {
  const std::uint64_t v = args.get_uint(name, static_cast<std::uint64_t>(fallback));
  if (v < 16 || v > 8192)
    throw InputError("sensegraph snapshot", 0,
                     std::string("--") + name + " must be between 16 and 8192 pixels");
  return static_cast<int>(v);
}

CameraPreset camera_preset(const CliArgs& args) {
  const std::string name = args.get("camera", "three_quarter");
  if (const auto preset = camera_preset_from_name(name)) return *preset;
  std::string known;
  for (const std::string& n : camera_preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("sensegraph snapshot", 0,
                   "unknown --camera '" + name + "' (known: " + known + ")");
}

ShapeColoring coloring(const CliArgs& args) {
  const std::string mode = args.get("color", "links");
  if (mode == "links") return ShapeColoring::Links;
  if (mode == "fsr") return ShapeColoring::FsrForce;
  throw InputError("sensegraph snapshot", 0,
                   "--color must be 'links' or 'fsr', got '" + mode + "'");
}

}  // namespace

int cmd_snapshot(const Arguments& argv) {
  CliArgs args("snapshot", argv, kOptions);
  if (args.help_requested()) {
    std::printf("%s", format_help("sensegraph snapshot --motion M [--condition C] [--time T] "
                                  "[--seed N] [--camera PRESET]\n"
                                  "                   [--width W] [--height H] [--color "
                                  "links|fsr] [--robot URDF] --out PNG",
                                  "Plays a motion open-loop in the simulation up to time T and "
                                  "renders the robot, terrain,\nground grid and centre-of-mass "
                                  "trail at that moment, headlessly (OSMesa).",
                                  kOptions)
                          .c_str());
    return 0;
  }
  // Every option is checked before the (possibly long) simulation starts.
  const std::string out = args.require("out");
  const SimInputs in = parse_sim_options(args, kRules);
  const RobotModel& robot = in.robot;
  const Motion& motion = *in.motion;
  const Condition& condition = in.condition;
  const SimConfig& config = in.config;
  const double time = args.get_double("time", 0);
  if (time < 0) throw InputError("sensegraph snapshot", 0, "--time must not be negative");
  const int width = image_size(args, "width", 1280), height = image_size(args, "height", 720);
  const CameraPreset preset = camera_preset(args);
  SimulationSceneOptions scene_options;
  scene_options.coloring = coloring(args);
  scene_options.max_fsr_force = args.get_double("fsr-max", 10);
  if (!(scene_options.max_fsr_force > 0))
    throw InputError("sensegraph snapshot", 0, "--fsr-max must be positive");

  // The run, as run_open_loop plays it (the run loop on a simulation kept for the picture):
  // settle in the start posture, then q(t) to the servos, the trail as an observer.
  Simulation sim(robot, condition, config, start_posture(motion), start_rpy(motion));
  sim.settle(kSettleTime);
  KeyFrameSource source(motion, config.dt);
  ComTrail trail(config.dt);
  RunObserver* const observers[] = {&trail};
  RunStepper run(sim, source, observers);
  run.begin();
  const long steps = steps_in(time, config);
  ProgressBar bar("snapshot " + motion.name);
  while (run.steps_done() < steps) {
    run.step();
    if (run.steps_done() % 1000 == 0) bar.update(static_cast<double>(run.steps_done()) / steps);
  }
  run.finish();
  bar.finish();

  const Scene scene = simulation_scene(sim, scene_options, trail.take());
  const OrbitCamera camera =
      camera_on_robot(preset, robot, scene.link_poses, sim.center_of_mass(), width, height);
  OsMesaContext context(width, height);
  RobotRenderer renderer(still_image_options());
  renderer.draw(scene, camera, width, height);
  write_png(context.read_pixels(), out, 6);
  std::printf("wrote %s (%dx%d, %s, %s, t = %g s)\n", out.c_str(), width, height,
              motion.name.c_str(), condition.to_string().c_str(), time);
  return 0;
}

}  // namespace sg
