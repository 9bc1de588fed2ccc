// sensegraph timestep-study: the convergence study behind the simulation's time step,
// QuickStep iterations and over-relaxation (docs/simulation.md "Time step and iterations").
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "app/study_options.h"
#include "core/experiment/parallel_runs.h"
#include "core/experiment/timestep_study.h"
#include "core/robot/robot_loader.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_file.h"

namespace sg {

namespace {

const char* kCommand = "sensegraph timestep-study";

const std::vector<OptionSpec> kOptions = {
    {"out", true, "DIR", "folder for timestep_study.md and timestep_study.json"},
    {"dt", true, "MS,...", "time steps in milliseconds (default 0.5,1,2,4)"},
    {"iterations", true, "N,...", "QuickStep iterations (default 5,10,15,20,40)"},
    {"w", true, "W,...", "QuickStep over-relaxation factors (default 1.3,1.8; 1.3 is ODE's)"},
    {"settings", true, "MS:N:W,...",
     "an explicit list of settings instead of the --dt x --iterations x --w grid"},
    {"reference", true, "MS:N:W", "the finest setting, compared against (default 0.5:80:1.3)"},
    {"duration", true, "S", "seconds of crawl per open-loop run (default 60)"},
    {"seeds", true, "N", "seeds per condition (default 3)"},
    {"first-seed", true, "S",
     "the first seed (default 101: not the protocol's seeds 1-3, on which it reports)"},
    {"record-seeds", true, "N", "graphs recorded, on the first N seeds (default 3)"},
    study_option::jobs(),
    study_option::robot(),
};

double number(const std::string& text, const std::string& option) {
  double v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || text.empty() || !(v > 0))
    throw InputError(kCommand, 0, "--" + option + ": '" + text + "' is not a positive number");
  return v;
}

std::vector<double> numbers(const CliArgs& args, const std::string& option,
                            const std::string& fallback) {
  std::vector<double> out;
  const std::string list = args.get(option, fallback);
  size_t begin = 0;
  while (true) {
    const size_t comma = list.find(',', begin);
    out.push_back(number(list.substr(begin, comma - begin), option));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return out;
}

int whole(double v, const std::string& option) {
  if (v != static_cast<int>(v) || v > 10000)
    throw InputError(kCommand, 0, "--" + option + ": iterations must be whole numbers");
  return static_cast<int>(v);
}

// "MS:N:W", e.g. "1:20:1.3", as given to `option`.
SolverSetting setting_from_text(const std::string& text, const std::string& option) {
  const size_t a = text.find(':'), b = text.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos)
    throw InputError(kCommand, 0, "--" + option + ": expected MS:N:W, got '" + text + "'");
  SolverSetting s;
  s.dt = 1e-3 * number(text.substr(0, a), option);
  s.iterations = whole(number(text.substr(a + 1, b - a - 1), option), option);
  s.over_relaxation = number(text.substr(b + 1), option);
  if (!(s.over_relaxation < 2))
    throw InputError(kCommand, 0, "--" + option + ": over-relaxation must be below 2 to converge");
  return s;
}

}  // namespace

int cmd_timestep_study(const Arguments& argv) {
  CliArgs args("timestep-study", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph timestep-study [--dt MS,...] [--iterations N,...] [--w W,...] --out DIR",
            "Runs the crawl open-loop on flat ground and rough terrain for every combination\n"
            "of time step, QuickStep iterations and over-relaxation, records its graph on flat\n"
            "ground, and measures the kneeling robot's physical checks (those of the physics\n"
            "tests), all beside the finest setting. Writes DIR/timestep_study.md (the table of\n"
            "docs/simulation.md, the cheapest setting within tolerance in bold) and\n"
            "DIR/timestep_study.json.",
            kOptions)
            .c_str());
    return 0;
  }
  const StudyInputs in = parse_study_options(args, kCommand);
  const RobotModel& robot = in.robot;
  const Motion& motion = in.motion;
  const std::filesystem::path& out = in.out;

  TimestepStudyOptions options;
  options.settings.push_back(setting_from_text(args.get("reference", "0.5:80:1.3"), "reference"));
  if (args.has("settings")) {
    const std::string list = args.get("settings");
    size_t begin = 0;
    while (true) {
      const size_t comma = list.find(',', begin);
      options.settings.push_back(setting_from_text(list.substr(begin, comma - begin), "settings"));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
  } else {
    for (const double dt : numbers(args, "dt", "0.5,1,2,4"))
      for (const double it : numbers(args, "iterations", "5,10,15,20,40"))
        for (const double w : numbers(args, "w", "1.3,1.8")) {
          if (!(w < 2))
            throw InputError(kCommand, 0, "--w: over-relaxation must be below 2 to converge");
          options.settings.push_back({1e-3 * dt, whole(it, "iterations"), w});
        }
  }
  options.duration = args.get_double("duration", 60);
  if (!(options.duration > 8))
    throw InputError(kCommand, 0, "--duration must be over 8 s (v(t) starts at 2T = 8 s)");
  const std::uint64_t seeds = args.get_uint("seeds", 3);
  if (seeds < 1 || seeds > 100) throw InputError(kCommand, 0, "--seeds must be 1 to 100");
  const std::uint64_t first_seed = args.get_uint("first-seed", 101);
  options.seeds.clear();
  for (std::uint64_t s = 0; s < seeds; ++s) options.seeds.push_back(first_seed + s);
  options.record_seeds =
      static_cast<int>(std::min<std::uint64_t>(args.get_uint("record-seeds", 3), 100));
  options.threads = in.jobs;
  create_output_folder(out);

  ProgressBar bar("timestep-study");
  const TimestepStudy study = run_timestep_study(
      robot, motion, options, [&](int done, int total) { bar.update(double(done) / total); });
  bar.finish();
  const StudyTolerance tolerance;
  const std::string md = timestep_study_markdown(study, tolerance);
  write_file_atomically((out / "timestep_study.md").string(), md);
  write_file_atomically((out / "timestep_study.json").string(),
                        timestep_study_json(study, tolerance));
  std::printf("%s\nwritten to %s\n", md.c_str(), out.string().c_str());
  return 0;
}

}  // namespace sg
