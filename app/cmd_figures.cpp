// sensegraph figures: the paper's Figs. 2-4, the velocity plots and the decision chart from
// files written by `sensegraph paper` (or record / replay --trace).
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "app/cli_args.h"
#include "app/commands.h"
#include "core/graph/graph_file.h"
#include "core/robot/robot_loader.h"
#include "keyframes/io/input_error.h"
#include "render/decision_shares.h"
#include "render/paper_figures.h"
#include "render/posture_thumbnails.h"
#include "render/velocity_results.h"

namespace sg {

namespace {

const char* kCommand = "sensegraph figures";

const std::vector<OptionSpec> kOptions = {
    {"graph", true, "GRAPH", "the offline graph (graph.json of sensegraph paper, or record's)"},
    {"replay", true, "TRACE",
     "a replay trace (trace_<condition>.json, or replay --trace); repeat for panels a-e", true},
    {"results", true, "JSON",
     "results.json of sensegraph paper, for the velocity plots and the decision chart"},
    {"path", true, "FROM:TO", "Fig. 3 shows the transition between these two nodes"},
    {"path-start", true, "N", "Fig. 3 follows the heaviest edges from node N (default 0)"},
    {"path-length", true, "K", "... for K steps (default 8)"},
    {"robot", true, "URDF",
     "robot for the posture sketches of Fig. 3 (default: the built-in humanoid22)"},
    {"out", true, "DIR", "folder for the figures (created if needed)"},
};

NodeId node_number(const std::string& text, const std::string& option) {
  NodeId v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || text.empty())
    throw InputError(kCommand, 0, "--" + option + ": '" + text + "' is not a node number");
  return v;
}

Fig3Choice fig3_choice(const CliArgs& args) {
  Fig3Choice c;
  if (args.has("path")) {
    if (args.has("path-start") || args.has("path-length"))
      throw InputError(kCommand, 0, "--path and --path-start/--path-length exclude each other");
    const std::string s = args.get("path");
    const std::size_t colon = s.find(':');
    if (colon == std::string::npos)
      throw InputError(kCommand, 0, "--path: expected FROM:TO, got '" + s + "'");
    c.between = {node_number(s.substr(0, colon), "path"), node_number(s.substr(colon + 1), "path")};
    return c;
  }
  c.start = node_number(args.get("path-start", "0"), "path-start");
  const std::uint64_t k = args.get_uint("path-length", 8);
  if (k < 1 || k > 200) throw InputError(kCommand, 0, "--path-length must be 1 to 200");
  c.steps = static_cast<int>(k);
  return c;
}

// "trace_friction_0.1.json" -> "friction_0.1"; any other name: its stem.
std::string condition_of_trace_file(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string();
  if (stem.rfind("trace_", 0) == 0) stem = stem.substr(6);
  return stem;
}

}  // namespace

int cmd_figures(const Arguments& argv) {
  CliArgs args("figures", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph figures --graph GRAPH [--replay TRACE ...] [--results JSON] "
            "[--path FROM:TO | --path-start N --path-length K] --out DIR",
            "Draws the paper's figures: Fig. 2 (the graph, hue = motion time), Fig. 3 (part of\n"
            "the graph with posture sketches), Fig. 4 (one panel per replay trace, on the\n"
            "graph's layout), the velocity plots (bars per condition, v(t) per condition) and\n"
            "the replay's decision shares per condition, each as PNG and SVG. Inputs are\n"
            "checked before anything is written.",
            kOptions)
            .c_str());
    return 0;
  }
  const std::string graph_path = args.require("graph");
  const std::filesystem::path out = args.require("out");
  const RobotModel robot = load_robot(args.get("robot", builtin_robot_path()));
  // A graph of a robot we do not have still gets its figures (Fig. 3 then draws joint-angle
  // bars), but a robot asked for by name must be the graph's: its postures are the point.
  const MotionGraph graph =
      args.has("robot") ? load_graph_for_robot(graph_path, robot.joint_names(), robot.fsr_names())
                        : load_graph(graph_path);
  std::vector<MotionGraph> trace_graphs;
  std::vector<std::string> trace_paths = args.all("replay");
  for (const std::string& path : trace_paths) {
    trace_graphs.push_back(load_graph(path));
    try {
      check_trace_matches(graph, trace_graphs.back());
    } catch (const std::invalid_argument& e) {
      throw InputError(path, 0, e.what());
    }
  }
  std::optional<VelocityResults> results;
  std::optional<std::vector<DecisionShares>> decisions;
  if (args.has("results")) {
    const JsonDocument document = JsonDocument::load_file(args.get("results"));
    results = velocity_results_from_json(document);
    decisions = decision_shares_from_results(document);
  }
  const Fig3Choice fig3 = fig3_choice(args);
  try {
    fig3_region(graph, fig3);
  } catch (const std::invalid_argument& e) {
    throw InputError(kCommand, 0, std::string("Fig. 3: ") + e.what());
  }

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw InputError(out.string(), 0, "cannot create the output folder: " + ec.message());
  std::vector<ConditionTrace> traces;
  for (std::size_t i = 0; i < trace_graphs.size(); ++i)
    traces.push_back({condition_of_trace_file(trace_paths[i]), &trace_graphs[i]});
  const std::vector<std::string> written = write_paper_figures(
      out.string(), graph, traces, results ? &*results : nullptr, decisions ? &*decisions : nullptr,
      fig3, rendered_postures(graph, robot, posture_folder(out.string())));
  for (const std::string& f : written) std::printf("%s\n", f.c_str());
  return 0;
}

}  // namespace sg
