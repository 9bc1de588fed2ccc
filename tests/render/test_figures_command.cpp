// `sensegraph figures` end to end, run as a program: the figures it lists exist (the decision
// chart drawn from results.json), and bad inputs end with exit code 2, a "file:line: reason"
// message and no figure written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <fstream>
#include <sstream>

#include "core/graph/graph_file.h"
#include "figure_fixtures.h"
#include "render/decision_figure.h"
#include "render/png_io.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Outcome run_figures(const test::TempDir& dir, const std::string& arguments) {
  // Built with += : GCC 12 reports a false -Wrestrict on long chains of operator+.
  std::string command = "'";
  command += SG_SENSEGRAPH;
  command += "' figures ";
  command += arguments;
  command += " > '" + (dir / "stdout.txt");
  command += "' 2> '" + (dir / "stderr.txt");
  command += "'";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(dir / "stdout.txt"),
          read(dir / "stderr.txt")};
}

class FiguresCommand : public ::testing::Test {
 protected:
  FiguresCommand() : dir_("figures_command") {
    const MotionGraph g = test::ring();
    save_graph(g, dir_ / "graph.json");
    save_graph(test::trace_of_ring(g), dir_ / "trace_flat.json");
  }
  std::string in(const std::string& name) const {
    std::string quoted = "'";
    quoted += dir_ / name;
    quoted += "'";
    return quoted;
  }
  std::vector<fs::path> figures() const {
    std::vector<fs::path> out;
    if (!fs::exists(dir_.path() / "out")) return out;
    for (const auto& e : fs::directory_iterator(dir_.path() / "out"))
      if (e.path().extension() == ".png" || e.path().extension() == ".svg") out.push_back(e.path());
    return out;
  }
  test::TempDir dir_;
};

TEST_F(FiguresCommand, WritesAndListsTheFigures) {
  const Outcome o = run_figures(dir_, "--graph " + in("graph.json") + " --replay " +
                                          in("trace_flat.json") + " --path 1:4 --out " + in("out"));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* name : {"fig2_graph.png", "fig2_graph.svg", "fig3_postures.png",
                           "fig3_postures.svg", "fig4_flat.png", "fig4_flat.svg"}) {
    EXPECT_TRUE(fs::exists(dir_.path() / "out" / name)) << name;
    EXPECT_NE(o.out.find(name), std::string::npos) << name << " not listed";
  }
  EXPECT_NE(read(dir_.path() / "out" / "fig4_flat.svg").find("Fig. 4(a)"), std::string::npos);
}

// A results.json as sensegraph paper writes it, cut to one condition with one graph run whose
// replay decided edge 100 times and reach 300 (reach_count) times.
void write_results(const fs::path& path, const std::string& reach_count) {
  std::ofstream(path) << R"({"conditions": [{"condition": "flat", "label": "identical",
    "paper": {"open_loop_cm_s": 5.25, "graph_cm_s": 7.86}, "open_loop": [],
    "graph": [{"mode": "graph", "seed": 1, "ok": true, "duration_s": 10,
      "mean_velocity_cm_s": 3, "sample_period_s": 0.5, "velocity_cm_s": [3, 3],
      "graph": {"decisions": {
        "per_branch": {"edge": 100, "inside-no-edge": 0, "reach": )"
                      << reach_count << R"(, "hold": 0},
        "per_channel_kind": {"joint": 400, "force": 0, "time": 0}}}}]}]}
)";
}

TEST_F(FiguresCommand, DrawsTheDecisionChartFromTheResults) {
  write_results(dir_.path() / "results.json", "300");
  const Outcome o = run_figures(dir_, "--graph " + in("graph.json") + " --results " +
                                          in("results.json") + " --out " + in("out"));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("decisions.png"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("decisions.svg"), std::string::npos) << o.out;
  const Image im = decode_png(read(dir_.path() / "out" / "decisions.png"), "decisions.png");
  // The branch bar: reach three times as long as edge, along any row through it.
  int reach = 0, edge = 0;
  for (int y = 0; y < im.height; ++y) {
    int r = 0, e = 0;
    for (int x = 0; x < im.width; ++x) {
      r += test::has_colour(im.at(x, y), kBranchColours[2]);
      e += test::has_colour(im.at(x, y), kBranchColours[0]);
    }
    if (r > reach) reach = r, edge = e;
  }
  EXPECT_GT(reach, 300);
  EXPECT_NEAR(reach, 3 * edge, 4);
}

TEST_F(FiguresCommand, ABadDecisionCountIsAnInputError) {
  write_results(dir_.path() / "results.json", "\"many\"");
  const Outcome o = run_figures(dir_, "--graph " + in("graph.json") + " --results " +
                                          in("results.json") + " --out " + in("out"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("results.json:6: "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("\"reach\""), std::string::npos) << o.err;
  EXPECT_TRUE(figures().empty());
}

TEST_F(FiguresCommand, ABrokenTraceFileIsAnInputError) {
  std::ofstream(dir_ / "trace_bad.json") << "{\n  \"format\": \"sensegraph-graph\",\n  oops\n}\n";
  const Outcome o = run_figures(dir_, "--graph " + in("graph.json") + " --replay " +
                                          in("trace_bad.json") + " --out " + in("out"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("trace_bad.json:3: "), std::string::npos) << o.err;
  EXPECT_TRUE(figures().empty());
}

TEST_F(FiguresCommand, ATraceOfAnotherGraphIsAnInputError) {
  MotionGraph other(test::ring_metadata());
  other.add_node(test::state(0, 0, 0), 0, 0, Origin::Offline);
  save_graph(make_trace_graph(other), dir_ / "trace_other.json");
  const Outcome o = run_figures(dir_, "--graph " + in("graph.json") + " --replay " +
                                          in("trace_other.json") + " --out " + in("out"));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("trace_other.json"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("not replayed on this graph"), std::string::npos) << o.err;
  EXPECT_TRUE(figures().empty());
}

TEST_F(FiguresCommand, BadPathsAndResultsAreInputErrors) {
  std::ofstream(dir_ / "results.json") << "{\"conditions\": 3}\n";
  for (const std::string& extra :
       {std::string(" --path 1-4"), std::string(" --path 1:99"), " --results " + in("results.json"),
        " --replay " + in("missing.json")}) {
    const Outcome o =
        run_figures(dir_, "--graph " + in("graph.json") + extra + " --out " + in("out"));
    EXPECT_EQ(o.exit_code, 2) << extra << ": " << o.err;
    EXPECT_NE(o.err.find(": "), std::string::npos);
  }
  EXPECT_TRUE(figures().empty());
}

}  // namespace
}  // namespace sg
