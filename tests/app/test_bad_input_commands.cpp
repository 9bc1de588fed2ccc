// Bad input given to the `sensegraph` executable: whatever the file or option, the program
// prints exactly one line `file:line: reason` (or `file: reason` for the file as a whole) on
// stderr, exits with code 2 and writes no output file. docs/errors.md lists these cases.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/graph/graph_file.h"
#include "tests/core/robot_fixture.h"
#include "tests/render/figure_fixtures.h"

namespace sg {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

struct Outcome {
  int code = -1;
  std::string err;
};

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

Outcome run(const TempDir& dir, const std::string& arguments) {
  std::string command = SG_SENSEGRAPH_EXE;
  command += " " + arguments + " > /dev/null 2> ";
  command += dir / "stderr.txt";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(dir / "stderr.txt")};
}

// Exit code 2 and one line on stderr that starts with `where` ("file:line: ") and contains
// `reason`.
void expect_bad_input(const Outcome& o, const std::string& where, const std::string& reason) {
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << "not one line:\n" << o.err;
  EXPECT_EQ(o.err.rfind(where, 0), 0u) << "expected '" << where << "' at the start of: " << o.err;
  EXPECT_NE(o.err.find(reason), std::string::npos) << o.err;
}

std::string crawl_text() {
  return read(test::asset("assets/motions/crawl.json"));
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in the file";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

int line_of(const std::string& text, const std::string& needle) {
  const std::string before = text.substr(0, text.find(needle));
  return 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
}

// A graph of the built-in robot's sensors with the given joint names: one node, valid in
// itself, so that only the robot it was recorded on is wrong.
void save_graph_with_joints(const std::vector<std::string>& joints, const std::string& path) {
  const RobotModel& robot = test::humanoid();
  GraphMetadata m;
  m.motion_name = "crawl";
  m.robot_name = "other";
  m.joint_names = joints;
  m.fsr_names = robot.fsr_names();
  m.encoder_sigma = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(joints.size()), 0.0175);
  m.fsr_sigma = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(m.fsr_names.size()), 0.5);
  m.period = 2.4;
  MotionGraph g(m);
  g.add_node({Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints.size())),
              Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.fsr_names.size())), 0.0},
             0.0, 0, Origin::Offline);
  save_graph(g, path);
}

// --- motion files (play, record) -------------------------------------------------------------

TEST(BadInputCommands, ATruncatedMotionIsMalformedAtItsLastLine) {
  TempDir dir("bad_motion_cut");
  const std::string whole = crawl_text();
  const std::string part = whole.substr(0, whole.size() / 2);
  const std::string motion = dir / "cut.json";
  write(motion, part);
  const int last = 1 + static_cast<int>(std::count(part.begin(), part.end(), '\n'));
  const std::string out = dir / "out.json";
  expect_bad_input(run(dir, "play --motion " + motion + " --duration 1 --json " + out),
                   motion + ":" + std::to_string(last) + ": ", "malformed JSON");
  EXPECT_FALSE(fs::exists(out));
  const std::string graph = dir / "graph.json";
  expect_bad_input(run(dir, "record --motion " + motion + " --runs 1 --out " + graph),
                   motion + ":" + std::to_string(last) + ": ", "malformed JSON");
  EXPECT_FALSE(fs::exists(graph));
}

TEST(BadInputCommands, AnOversizedMotionIsRefusedBeforeReading) {
  TempDir dir("bad_motion_huge");
  const std::string motion = dir / "huge.json";
  write(motion, crawl_text());
  fs::resize_file(motion, std::uintmax_t{1} << 30);  // sparse: a GiB that takes no disk
  const std::string out = dir / "out.json";
  expect_bad_input(run(dir, "play --motion " + motion + " --json " + out), motion + ": ",
                   "file too large (more than 64 MiB");
  EXPECT_FALSE(fs::exists(out));
}

TEST(BadInputCommands, WrongTypesDuplicateJointsAndNonFiniteNumbersInAMotion) {
  TempDir dir("bad_motion_values");
  const std::string good = crawl_text();
  const std::string motion = dir / "bad.json";
  const std::string out = dir / "out.json";
  const auto expect_refused = [&](const std::string& text, int line, const std::string& reason) {
    write(motion, text);
    expect_bad_input(run(dir, "play --motion " + motion + " --duration 1 --json " + out),
                     motion + ":" + std::to_string(line) + ": ", reason);
    EXPECT_FALSE(fs::exists(out));
  };
  const int period_line = line_of(good, "\"period\"");
  expect_refused(replaced(good, "\"period\": 1.529", "\"period\": \"2.4\""), period_line,
                 "\"period\" must be a number, not a string");
  expect_refused(replaced(good, "\"period\": 1.529", "\"period\": 1e400"), period_line,
                 "number 1e400 is out of range for a double");
  expect_refused(replaced(good, "\"period\": 1.529", "\"period\": NaN"), period_line,
                 "malformed JSON: invalid literal");
  const int joint_line = line_of(good, "\"waist_yaw\"");  // the second of the two
  expect_refused(replaced(good, "\"neck_yaw\"", "\"waist_yaw\""), joint_line,
                 "duplicate key \"waist_yaw\"");
  expect_refused(replaced(good, "\"version\": 1", "\"version\": 3"), 3,
                 "format version 3 is newer than this sensegraph reads (version 2)");
}

// --- robot files (inspect --robot, --side) ---------------------------------------------------

// The two-link arm every robot-file test starts from (tests/core/data/two_links.urdf, also a
// seed of the URDF fuzz corpus): the line numbers below are its lines.
const std::string kArm = test::two_links_urdf();

// A mesh collision whose package is not beside the robot file: refused at the <mesh> element's
// line, found through --package-path (docs/robot.md, "Loading any URDF").
TEST(BadInputCommands, AMeshPackageIsFoundThroughPackagePath) {
  TempDir dir("mesh_package");
  const std::string urdf = dir / "arm.urdf";
  write(urdf, replaced(kArm, R"(<cylinder radius="0.02" length="0.2"/>)",
                       R"(<mesh filename="package://parts/tip.stl"/>)"));
  std::filesystem::create_directories(dir / "elsewhere/parts");
  write(dir / "elsewhere/parts/tip.stl",
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\n"
        "vertex 0 0.1 0\nendloop\nendfacet\nendsolid t\n");
  expect_bad_input(run(dir, "inspect --robot " + urdf),
                   urdf + ":9: ", "link 'tip': package 'parts' not found (searched: ");
  const Outcome found =
      run(dir, "inspect --robot " + urdf + " --package-path " + (dir / "elsewhere"));
  EXPECT_EQ(found.code, 0) << found.err;
}

// --iterations is refused outside 1..1000 (BadOptionsAndConditionsAreOneLine) and, inside,
// reaches the solver: the same run with fewer iterations ends elsewhere.
TEST(BadInputCommands, IterationsInRangeReachTheSolver) {
  TempDir dir("iterations");
  const std::string motion = test::asset("assets/motions/crawl.json");
  const std::string play = "play --motion " + motion + " --duration 0.5 --json ";
  ASSERT_EQ(run(dir, play + (dir / "default.json")).code, 0);
  ASSERT_EQ(run(dir, play + (dir / "twenty.json") + " --iterations 20").code, 0);
  ASSERT_EQ(run(dir, play + (dir / "five.json") + " --iterations 5").code, 0);
  const auto end = [&](const std::string& name) {
    const std::string json = read(dir / name);
    const std::size_t at = json.find("\"com_end_m\"");
    EXPECT_NE(at, std::string::npos) << json;
    return json.substr(at, json.find(']', at) - at);
  };
  EXPECT_EQ(end("default.json"), end("twenty.json"));  // 20 is the default
  EXPECT_NE(end("default.json"), end("five.json"));
}

TEST(BadInputCommands, BadRobotFilesNameTheirLine) {
  TempDir dir("bad_robot");
  const std::string urdf = dir / "arm.urdf";
  const auto expect_refused = [&](const std::string& text, int line, const std::string& reason) {
    write(urdf, text);
    expect_bad_input(run(dir, "inspect --robot " + urdf), urdf + ":" + std::to_string(line) + ": ",
                     reason);
  };
  write(urdf, kArm);
  ASSERT_EQ(run(dir, "inspect --robot " + urdf).code, 0) << read(dir / "stderr.txt");
  const std::string arm = kArm;
  const std::string cut = arm.substr(0, arm.find("<joint"));
  expect_refused(cut, 1 + static_cast<int>(std::count(cut.begin(), cut.end(), '\n')),
                 "malformed XML: the file ends before </robot> (truncated?)");
  expect_refused(replaced(arm, "<link name=\"tip\">", "<link name=\"base\">"), 7,
                 "duplicate link 'base'");
  expect_refused(
      replaced(arm, "</robot>",
               R"(<joint name="j1" type="fixed"><parent link="tip"/><child link="base"/></joint>
</robot>)"),
      21, "duplicate joint 'j1' (first at line 12)");
  expect_refused(
      replaced(arm, "</robot>",
               R"(<joint name="back" type="fixed"><parent link="tip"/><child link="base"/></joint>
</robot>)"),
      3, "the joints form a cycle");
  expect_refused(replaced(arm, "</robot>", "<link name=\"stray\"/>\n</robot>"), 21,
                 "the robot is not one tree: links 'base' and 'stray' both have no parent joint");
  expect_refused(replaced(arm, "lower=\"-1\"", "lower=\"nan\""), 15,
                 "'nan' is not a finite number");
  expect_refused(replaced(arm, "xyz=\"0 1 0\"", "xyz=\"0 inf 0\""), 14,
                 "'inf' is not a finite number");
}

TEST(BadInputCommands, BadSideFilesNameTheirLine) {
  TempDir dir("bad_side");
  const std::string urdf = dir / "arm.urdf";
  write(urdf, kArm);
  const std::string side = dir / "arm.json";
  write(side,
        "{\"format\": \"sensegraph-robot-side\", \"version\": 1,\n \"servos\": {\"j1\": {},\n"
        " \"j1\": {}}}\n");
  expect_bad_input(run(dir, "inspect --robot " + urdf), side + ":3: ", "duplicate key \"j1\"");
  write(side,
        "{\"format\": \"sensegraph-robot-side\", \"version\": 1,\n \"servo_defaults\": "
        "{\"kp\": \"30\"}}\n");
  expect_bad_input(run(dir, "inspect --robot " + urdf + " --side " + side),
                   side + ":2: ", "\"kp\" must be a number, not a string (\"30\")");
}

// --- graph files (replay, figures) -----------------------------------------------------------

TEST(BadInputCommands, BadGraphFilesNameTheirLineAndWriteNothing) {
  TempDir dir("bad_graph");
  const std::string graph = dir / "graph.json";
  save_graph_with_joints(test::humanoid().joint_names(), graph);
  const std::string good = read(graph);
  const std::string out = dir / "result.json";
  const auto expect_refused = [&](const std::string& text, int line, const std::string& reason) {
    write(graph, text);
    expect_bad_input(run(dir, "replay --graph " + graph + " --duration 1 --json " + out),
                     graph + ":" + std::to_string(line) + ": ", reason);
    EXPECT_FALSE(fs::exists(out));
  };
  const std::string part = good.substr(0, good.size() / 2);
  expect_refused(part, 1 + static_cast<int>(std::count(part.begin(), part.end(), '\n')),
                 "malformed JSON");
  expect_refused(replaced(good, "\"version\": 5", "\"version\": 7"), 3,
                 "format version 7 is newer than this sensegraph reads (version 5)");
  expect_refused(replaced(good, "\"delta\": 2.0", "\"delta\": [2.0]"), line_of(good, "\"delta\""),
                 "\"delta\" must be a number");
  expect_refused(replaced(good, "\"delta\": 2.0", "\"delta\": 1e400"), line_of(good, "\"delta\""),
                 "out of range for a double");
  expect_refused(replaced(good, "\"neck_yaw\"", "\"waist_yaw\""), line_of(good, "\"joint_names\""),
                 "duplicate name \"waist_yaw\" in \"joint_names\"");
}

// Online learning (replay --learn, learn-study): bad options are one line, exit 2, and no
// graph or folder is written.
TEST(BadInputCommands, BadLearningOptionsWriteNoGraph) {
  TempDir dir("bad_learning");
  const std::string graph = dir / "graph.json";
  save_graph_with_joints(test::humanoid().joint_names(), graph);
  const std::string out = dir / "learnt.json";
  const std::string replay = "replay --graph " + graph + " --duration 1 ";
  const std::string where = "sensegraph replay: ";
  expect_bad_input(run(dir, replay + "--learn"), where, "--learn needs --out GRAPH2");
  expect_bad_input(run(dir, replay + "--out " + out), where, "--out needs --learn");
  expect_bad_input(run(dir, replay + "--episodes 3"), where, "--episodes needs --learn");
  expect_bad_input(run(dir, replay + "--learn --out " + out + " --episodes 0"), where,
                   "--episodes must be 1 to 1000");
  expect_bad_input(run(dir, replay + "--learn --out " + out + " --online-cap -1"), where,
                   "--online-cap must be a number >= 0 or none");
  expect_bad_input(run(dir, replay + "--learn --out " + out + " --learn-rule reward"), where,
                   "--learn-rule must be count or progress, got 'reward'");
  expect_bad_input(run(dir, replay + "--learn-rule progress"), where, "--learn-rule needs --learn");
  expect_bad_input(run(dir, replay + "--learn --out " + out + " --trace " + (dir / "t.json")),
                   where, "--trace is not kept by --learn");
  EXPECT_FALSE(fs::exists(out));
  const std::string study_out = dir / "study";
  const std::string study = "learn-study --out " + study_out + " ";
  expect_bad_input(run(dir, study), "sensegraph learn-study: ", "--graph GRAPH is required");
  expect_bad_input(run(dir, study + "--graph " + graph + " --online-cap -0.5"),
                   "sensegraph learn-study: ", "--online-cap must be a number >= 0 or none");
  expect_bad_input(run(dir, study + "--graph " + graph + " --learn-rule reward"),
                   "sensegraph learn-study: ", "--learn-rule must be count or progress");
  expect_bad_input(run(dir, study + "--graph " + graph + " --episodes 0"),
                   "sensegraph learn-study: ", "--episodes must be 1 to 1000");
  expect_bad_input(run(dir, study + "--graph " + graph + " --condition foo=1"),
                   "--condition: ", "unknown condition 'foo'");
  EXPECT_FALSE(fs::exists(study_out));
}

// run-job (what an engine runs on each task): a bad spec, or a file it names that does not
// load, is one line with its file and line, exit 2, and no result, so the engine reports the
// job as failed with that line as its log.
TEST(BadInputCommands, RunJobNamesTheLineOfABadSpecOrFileAndWritesNoResult) {
  TempDir dir("bad_job");
  const std::string spec = dir / "job.json";
  const std::string out = dir / "result.json";
  const std::string good =
      "{\"format\": \"sensegraph-job\", \"version\": 1, \"id\": \"j\",\n"
      "\"kind\": \"open-loop\", \"robot\": \"" +
      test::asset("assets/robot/humanoid22.urdf") + "\",\n\"motion\": \"" +
      test::asset("assets/motions/crawl.json") +
      "\",\n\"condition\": \"flat\", \"seed\": 1, \"duration\": 1,\n"
      "\"parameters\": {\"servo.kp\": 30}}\n";
  write(spec, good);
  ASSERT_EQ(run(dir, "run-job " + spec + " --out " + out).code, 0) << read(dir / "stderr.txt");
  ASSERT_TRUE(fs::exists(out));
  fs::remove(out);
  write(spec, replaced(good, "\"servo.kp\": 30", "\"servo.kp\": -1"));
  expect_bad_input(run(dir, "run-job " + spec + " --out " + out), spec + ":5: ", "\"servo.kp\"");
  EXPECT_FALSE(fs::exists(out));
  write(spec, replaced(good, "\"open-loop\"", "\"openloop\""));
  expect_bad_input(run(dir, "run-job " + spec + " --out " + out), spec + ":2: ", "\"kind\"");
  const std::string motion = dir / "motion.json";
  write(motion, crawl_text().substr(0, 300));
  write(spec, replaced(good, test::asset("assets/motions/crawl.json"), motion));
  expect_bad_input(run(dir, "run-job " + spec + " --out " + out), motion + ":", "malformed JSON");
  EXPECT_FALSE(fs::exists(out));
  expect_bad_input(run(dir, "run-job --out " + out), "sensegraph run-job: ", "one SPEC file");
}

// A graph recorded on another robot would command the wrong servos: refused at the line of
// its joint names, whether a name or the number of joints differs.
TEST(BadInputCommands, AGraphOfAnotherRobotIsRefusedForReplay) {
  TempDir dir("bad_graph_robot");
  std::vector<std::string> joints = test::humanoid().joint_names();
  const std::string out = dir / "result.json";
  const std::string trace = dir / "trace.json";
  joints[3] = "knee";
  const std::string renamed = dir / "renamed.json";
  save_graph_with_joints(joints, renamed);
  const int line = line_of(read(renamed), "\"joint_names\"");
  expect_bad_input(
      run(dir, "replay --graph " + renamed + " --duration 1 --json " + out + " --trace " + trace),
      renamed + ":" + std::to_string(line) + ": ",
      "graph was recorded on robot 'other': its joint 3 is 'knee', this robot's is '" +
          test::humanoid().joint_names()[3] + "'");
  joints.pop_back();
  const std::string fewer = dir / "fewer.json";
  save_graph_with_joints(joints, fewer);
  expect_bad_input(run(dir, "replay --graph " + fewer + " --duration 1 --json " + out),
                   fewer + ":" + std::to_string(line) + ": ",
                   "graph was recorded on robot 'other' with 21 joints, this robot has 22");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(trace));
  // figures draws any graph, but not with the postures of a robot it was not recorded on.
  expect_bad_input(
      run(dir, "figures --graph " + fewer + " --robot " +
                   test::asset("assets/robot/humanoid22.urdf") + " --out " + (dir / "figs")),
      fewer + ":" + std::to_string(line) + ": ", "with 21 joints");
  EXPECT_FALSE(fs::exists(dir / "figs"));
}

// --- command-line options and conditions -----------------------------------------------------

TEST(BadInputCommands, BadOptionsAndConditionsAreOneLine) {
  TempDir dir("bad_options");
  const std::string motion = test::asset("assets/motions/crawl.json");
  const std::string out = dir / "out.json";
  const std::string play = "play --motion " + motion + " --json " + out + " ";
  expect_bad_input(run(dir, play + "--condition foo=1"), "--condition: ",
                   "unknown condition 'foo' (known: flat, friction=F, mass=M, slope=DEG, "
                   "rough[:SEED], roughness=S, noise, sensor_noise=S, "
                   "push=F@T[:back|left|right], obstacle=H@X)");
  // The engine options of paper (and sweep): checked before anything is written.
  const std::string paper_out = dir / "paper";
  expect_bad_input(run(dir, "paper --quick --engine pbs --out " + paper_out),
                   "sensegraph paper: ", "--engine: 'pbs' is not local, slurm or parallel");
  expect_bad_input(run(dir, "paper --quick --partition gpu --out " + paper_out),
                   "sensegraph paper: ", "--partition is for --engine slurm");
  expect_bad_input(run(dir, "paper --quick --engine slurm --sshloginfile x --out " + paper_out),
                   "sensegraph paper: ", "--sshloginfile is for --engine parallel");
  EXPECT_FALSE(fs::exists(paper_out));
  expect_bad_input(run(dir, play + "--condition friction=nan"),
                   "--condition: ", "'friction' needs a number, got 'nan'");
  expect_bad_input(run(dir, play + "--condition slope=1e400"),
                   "--condition: ", "'slope' needs a number");
  expect_bad_input(run(dir, play + "--condition friction=0.5,friction=0.1"),
                   "--condition: ", "'friction' is given twice");
  expect_bad_input(run(dir, play + "--condition mass=20"),
                   "--condition: ", "mass scale must be in (0, 10], got 20");
  expect_bad_input(run(dir, play + "--duration nan"),
                   "sensegraph play: ", "option '--duration' needs a number, got 'nan'");
  expect_bad_input(run(dir, play + "--duration 1e400"),
                   "sensegraph play: ", "option '--duration' needs a number");
  expect_bad_input(run(dir, play + "--seed -1"),
                   "sensegraph play: ", "option '--seed' needs a non-negative integer, got '-1'");
  expect_bad_input(run(dir, play + "--iterations 0"),
                   "--iterations: ", "must be from 1 to 1000, got 0");
  expect_bad_input(run(dir, play + "--iterations many"),
                   "sensegraph play: ", "option '--iterations' needs a non-negative integer");
  expect_bad_input(run(dir, play + "--durration 3"),
                   "sensegraph play: ", "unknown option '--durration'");
  expect_bad_input(run(dir, "play --json " + out),
                   "sensegraph play: ", "missing required option '--motion'");
  expect_bad_input(run(dir, play + "--seed 1 --seed 2"),
                   "sensegraph play: ", "option '--seed' given twice");
  expect_bad_input(run(dir, play + "--duration"),
                   "sensegraph play: ", "option '--duration' needs a value");
  expect_bad_input(run(dir, play + "--tempo 0"),
                   "sensegraph play: ", "option '--tempo' must be > 0, got '0'");
  expect_bad_input(run(dir, play + "--tempo fast"),
                   "sensegraph play: ", "option '--tempo' needs a number, got 'fast'");
  expect_bad_input(run(dir, play + "--condition noise"),
                   "--condition: ", "'noise' applies to graph replay");
  expect_bad_input(run(dir, play + "--condition sensor_noise=11"), "--condition: ",
                   "sensor_noise must be in [0, 10] (times the robot's stated sigmas), got 11");
  const std::string noise_out = dir / "noise_study";
  expect_bad_input(
      run(dir, "noise-study --levels exact,0.5,x --out " + noise_out),
      "sensegraph noise-study: ", "--levels: 'x' is neither 'exact' nor a number in [0, 10]");
  expect_bad_input(run(dir, "noise-study --conditions \"flat;sensor_noise=1\" --out " + noise_out),
                   "--conditions: ", "'sensor_noise=1' has its own sensor_noise: --levels sets it");
  EXPECT_FALSE(fs::exists(noise_out));
  expect_bad_input(
      run(dir, "frobnicate --json " + out), "sensegraph: ",
      "unknown command 'frobnicate' (commands: play, record, replay, paper, figures, "
      "snapshot, gui, inspect, timestep-study, sweep, tune-noise, noise-study, run-job, convert, "
      "disturbance-study, learn-study)");
  EXPECT_FALSE(fs::exists(out));
  const std::string study = "timestep-study --out " + (dir / "study") + " ";
  expect_bad_input(run(dir, study + "--settings 1:20"),
                   "sensegraph timestep-study: ", "--settings: expected MS:N:W, got '1:20'");
  expect_bad_input(run(dir, study + "--w 2.5"),
                   "sensegraph timestep-study: ", "over-relaxation must be below 2");
  expect_bad_input(run(dir, study + "--iterations 10.5"),
                   "sensegraph timestep-study: ", "iterations must be whole numbers");
  expect_bad_input(run(dir, study + "--dt 0,1"),
                   "sensegraph timestep-study: ", "--dt: '0' is not a positive number");
  expect_bad_input(run(dir, study + "--duration 5"),
                   "sensegraph timestep-study: ", "--duration must be over 8 s");
  EXPECT_FALSE(fs::exists(dir / "study"));
  const std::string sweep = "sweep --out " + (dir / "sweep") + " ";
  expect_bad_input(run(dir, sweep + "--param servo.kq=1"), "sensegraph sweep: ",
                   "--param: no parameter 'servo.kq' (sensegraph sweep --list)");
  expect_bad_input(run(dir, sweep + "--param reflex.roll_kp=1"), "sensegraph sweep: ",
                   "--param reflex.roll_kp: a gain of the reflex baseline, which a sweep does not "
                   "run");
  expect_bad_input(run(dir, sweep + "--param servo.ki=-1"),
                   "sensegraph sweep: ", "--param servo.ki: -1 is outside its range");
  expect_bad_input(run(dir, sweep + "--param player.pruned=0.5"), "sensegraph sweep: ",
                   "--param player.pruned: 0.5 is outside its range (whole numbers)");
  expect_bad_input(run(dir, sweep + "--param servo.ki=1,x"),
                   "sensegraph sweep: ", "--param servo.ki: 'x' is not a number");
  expect_bad_input(run(dir, sweep + "--param servo.ki"),
                   "sensegraph sweep: ", "--param: expected NAME=V1,V2,..., got 'servo.ki'");
  expect_bad_input(run(dir, sweep + "--param servo.ki=1 --param servo.ki=2"),
                   "sensegraph sweep: ", "--param servo.ki given twice");
  expect_bad_input(run(dir, sweep + "--seeds 5..1"),
                   "sensegraph sweep: ", "--seeds: '5..1' is not a range A..B with A <= B");
  expect_bad_input(run(dir, sweep + "--conditions \"flat;slope=x\""), "--conditions: ", "slope");
  expect_bad_input(run(dir, sweep + "--duration 3"),
                   "sensegraph sweep: ", "--duration must be over 8 s");
  EXPECT_FALSE(fs::exists(dir / "sweep"));
}

TEST(BadInputCommands, ConvertNamesTheBadLineAndLeavesTheOutputAlone) {
  const TempDir dir("bad_convert");
  const std::string out = dir / "out.json";
  write(out, "old");  // a failed conversion must not touch it
  const std::string webots = dir / "bad.motion";
  write(webots, "#WEBOTS_MOTION,V1.0,l_knee_pich\n00:00:000,P,0\n");
  expect_bad_input(run(dir, "convert " + webots + " " + out), webots + ":1: ",
                   "unknown joint \"l_knee_pich\" (did you mean \"l_knee_pitch\"?)");
  write(webots, "#WEBOTS_MOTION,V1.0,l_knee_pitch\n00:01:000,P,0\n00:00:500,Q,0\n");
  expect_bad_input(run(dir, "convert " + webots + " " + out),
                   webots + ":3: ", "time 00:00:500 is not after the previous pose's 00:01:000");
  const std::string csv = dir / "bad.csv";
  write(csv, "time_s,l_knee_pitch\n0,10\n1,400\n");
  expect_bad_input(run(dir, "convert " + csv + " " + out),
                   csv + ":3: ", "\"l_knee_pitch\" is 400 deg, outside its limits");
  // Keys 0.4 ms apart: Webots times are whole milliseconds.
  const std::string close = dir / "close.json";
  write(close, replaced(crawl_text(), "\"time\": 0.0,", "\"time\": 0.0004,"));
  expect_bad_input(run(dir, "convert " + close + " " + (dir / "close.motion")), close + ": ",
                   "cannot be written as Webots motion: poses at 0 s and 0.0004 s would both fall "
                   "on 00:00:000");
  EXPECT_FALSE(fs::exists(dir / "close.motion"));
  const std::string good = test::asset("assets/motions/crawl.json");
  expect_bad_input(run(dir, "convert " + good + " " + (dir / "out.txt")), dir / "out.txt: ",
                   "unknown motion file extension; expected .json, .motion or .csv");
  expect_bad_input(run(dir, "convert " + good + " " + out + " --rate 0"),
                   "sensegraph convert: ", "option '--rate' must be > 0, got '0'");
  expect_bad_input(run(dir, "convert " + good + " " + out + " --tolerance -1"),
                   "sensegraph convert: ", "option '--tolerance' must be >= 0, got '-1'");
  expect_bad_input(run(dir, "convert " + good),
                   "sensegraph convert: ", "expected IN and OUT files, got 1 arguments");
  expect_bad_input(run(dir, "convert " + (dir / "none.motion") + " " + out),
                   dir / "none.motion: ", "cannot open");
  EXPECT_EQ(read(out), "old");
  EXPECT_FALSE(fs::exists(dir / "out.txt"));
}

}  // namespace
}  // namespace sg
