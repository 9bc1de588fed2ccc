// `sensegraph gui` end to end: the executable runs scripts headlessly (and once in a real GLFW
// window under Xvfb) and the tests look at what came out — the screenshots' pixels where the
// frame info (--frame-info) says the viewport and the graph nodes were drawn, and the motion
// files the script saved.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/graph/graph_file.h"
#include "keyframes/angle_units.h"
#include "keyframes/motion_file.h"
#include "render/png_io.h"
#include "render/scene_colors.h"
#include "render/time_hue.h"
#include "tests/app/tmpfs_mount.h"
#include "tests/core/robot_fixture.h"
#include "tests/render/figure_fixtures.h"

namespace sg {
namespace {

using test::TempDir;

struct Outcome {
  int code = -1;
  std::string err;
};

// cwd: the folder the app runs in (where an untitled motion's Save as offers a name), or the
// test's own.
Outcome run_gui(const TempDir& dir, const std::string& script_text, const std::string& options,
                const std::string& cwd = "") {
  const std::string script = dir / "script.txt";
  std::ofstream(script) << script_text;
  const std::string err = dir / "stderr.txt";
  const std::string command = (cwd.empty() ? "" : "cd '" + cwd + "' && ") +
                              std::string(SG_SENSEGRAPH_EXE) + " gui " + options + " --script " +
                              script + " > /dev/null 2> " + err;
  const int status = std::system(command.c_str());
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::ostringstream s;
  s << in.rdbuf();
  r.err = s.str();
  return r;
}

Outcome run_headless(const TempDir& dir, const std::string& script_text,
                     const std::string& cwd = "") {
  return run_gui(dir, script_text, "--headless --frame-info --size 1280x800", cwd);
}

nlohmann::json frame_info(const std::string& png) {
  std::ifstream in(png + ".json");
  return nlohmann::json::parse(in);
}

std::string copy_crawl(const TempDir& dir) {
  const std::string path = dir / "crawl.json";
  std::filesystem::copy_file(test::asset("assets/motions/crawl.json"), path,
                             std::filesystem::copy_options::overwrite_existing);
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A save's temporary file ("NAME.tmp-PID-N", keyframes/io/atomic_file.h) left in a folder.
bool has_temporary(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

// Whether one of the messages on screen in a screenshot's frame contains text.
bool message_shown(const nlohmann::json& info, const std::string& text) {
  for (const auto& m : info["messages"])
    if (m.get<std::string>().find(text) != std::string::npos) return true;
  return false;
}

double angle_deg(const Motion& m, std::size_t key, const std::string& joint) {
  return radians_to_degrees(m.keys[key].angles[static_cast<std::size_t>(m.joint_index(joint))]);
}

TEST(GuiHeadless, TheViewportShowsTheRobotInItsLimbColours) {
  TempDir dir("gui_viewport");
  const std::string shot = dir / "robot.png";
  const Outcome r = run_headless(dir, "load " + copy_crawl(dir) + "\nscreenshot " + shot + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const Image im = read_png(shot);
  EXPECT_EQ(im.width, 1280);
  EXPECT_EQ(im.height, 800);
  const auto info = frame_info(shot);
  EXPECT_EQ(info["viewport_source"], "editor");
  const auto& v = info["viewport"];
  const int x0 = v["x"], y0 = v["y"], w = v["w"], h = v["h"];
  ASSERT_GT(w, 100);
  ASSERT_GT(h, 100);
  // Hues of the saturated limb colours (the torso is grey).
  std::vector<double> limb_hues;
  for (const Rgb& c : link_colors(test::humanoid())) {
    const auto px =
        test::hsv_of({static_cast<std::uint8_t>(c.r * 255), static_cast<std::uint8_t>(c.g * 255),
                      static_cast<std::uint8_t>(c.b * 255), 255});
    if (px.s > 0.3) limb_hues.push_back(px.h);
  }
  ASSERT_GE(limb_hues.size(), 3u);
  int robot_pixels = 0;
  std::set<int> limbs_seen;
  for (int y = y0 + 20; y < y0 + h; y += 2)
    for (int x = x0; x < x0 + w; x += 2) {
      const auto px = test::hsv_of(im.at(x, y));
      if (px.s < 0.35 || px.v < 0.2) continue;  // sky, ground, grid, shadow
      for (std::size_t i = 0; i < limb_hues.size(); ++i)
        if (test::hue_distance(px.h, limb_hues[i]) < 0.03) {
          ++robot_pixels;
          limbs_seen.insert(static_cast<int>(std::lround(limb_hues[i] * 100)));
          break;
        }
    }
  EXPECT_GT(robot_pixels, 1000);  // a quarter-sampled robot of some 20,000 pixels
  EXPECT_GE(limbs_seen.size(), 3u);
}

// One recording and one replay, shared by the graph tests (recording is the slow part).
class GuiGraph : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("gui_graph");
    const Outcome r = run_headless(
        *dir_, "load " + copy_crawl(*dir_) + "\nrecord 2\nwait\nscreenshot " + (*dir_ / "rec.png") +
                   "\nreplay 3\nwait\nscreenshot " + (*dir_ / "rep.png") + "\nnode 5\nscreenshot " +
                   (*dir_ / "node.png") + "\n");
    code_ = r.code;
    err_ = r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  void SetUp() override { ASSERT_EQ(code_, 0) << err_; }

  static TempDir* dir_;
  static int code_;
  static std::string err_;
};
TempDir* GuiGraph::dir_ = nullptr;
int GuiGraph::code_ = -1;
std::string GuiGraph::err_;

// A node's colour, away from its id label (drawn only on large nodes).
test::Hsv node_colour(const Image& im, const nlohmann::json& n) {
  const double r = n["radius"];
  const double dy = r >= 11 ? 0.65 * r : 0;
  return test::hsv_of(test::pixel(im, n["x"].get<double>(), n["y"].get<double>() + dy));
}

TEST_F(GuiGraph, AfterRecordingTheGraphViewShowsNodesColouredByTheirTime) {
  const std::string shot = *dir_ / "rec.png";
  const Image im = read_png(shot);
  const auto info = frame_info(shot);
  EXPECT_FALSE(info["graph_trace"].get<bool>());
  const auto& nodes = info["nodes"];
  ASSERT_GT(nodes.size(), 20u);
  EXPECT_EQ(nodes.size(), info["graph_nodes"].get<std::size_t>());
  const TimeHue scale(test::crawl_motion().period, 0);
  std::size_t matching = 0;
  for (const auto& n : nodes) {
    EXPECT_EQ(n["state"], "recorded");
    const double expected = scale.hue(n["time"].get<double>());
    EXPECT_NEAR(n["hue"].get<double>(), expected, 1e-9);
    const test::Hsv c = node_colour(im, n);
    if (c.s > 0.8 && test::hue_distance(c.h, expected) < 0.03) ++matching;
  }
  // Neighbours may overlap a little: nearly every node shows its own hue at its centre.
  EXPECT_GE(matching, nodes.size() * 9 / 10) << matching << " of " << nodes.size();
}

TEST_F(GuiGraph, AfterReplayVisitedNodesAreVividAndUnvisitedOnesFaded) {
  const std::string shot = *dir_ / "rep.png";
  const Image im = read_png(shot);
  const auto info = frame_info(shot);
  EXPECT_TRUE(info["graph_trace"].get<bool>());
  int visited = 0, unvisited = 0, vivid = 0, faded = 0, online = 0, empty = 0, current = 0;
  for (const auto& n : info["nodes"]) {
    const test::Hsv c = node_colour(im, n);
    const bool right_hue = test::hue_distance(c.h, n["hue"].get<double>()) < 0.04;
    if (n["state"] == "visited") {
      ++visited;
      vivid += c.s > 0.8 && right_hue;
    } else if (n["state"] == "unvisited") {
      ++unvisited;
      faded += c.s < 0.35 && c.s > 0.1 && c.v > 0.9 && right_hue;
    } else if (n["state"] == "online_only") {
      ++online;
      empty += c.s < 0.1 && c.v > 0.9;  // the paper-white inside of a ring
    }
    current += n["current"].get<bool>();
  }
  ASSERT_GT(visited, 5);
  ASSERT_GT(unvisited, 5);
  EXPECT_GE(vivid, visited * 9 / 10);
  EXPECT_GE(faded, unvisited * 9 / 10);
  if (online > 0) {
    EXPECT_GE(empty, online * 3 / 4);
  }
  EXPECT_EQ(current, 1);
}

TEST_F(GuiGraph, ClickingANodeShowsItsPostureInTheViewport) {
  const auto info = frame_info(*dir_ / "node.png");
  EXPECT_EQ(info["viewport_source"], "graph_node");
  EXPECT_EQ(info["selected_node"], 5);
}

TEST(GuiHeadless, AnEditIsSavedAndUndoThenSaveRestoresIt) {
  TempDir dir("gui_edit");
  const std::string doc = copy_crawl(dir);
  const Outcome r = run_headless(dir, "load " + doc +
                                          "\nselect l_shoulder_pitch 3\nset l_shoulder_pitch -60\n"
                                          "save\nframes 2\nsave " +
                                          (dir / "edited.json") + "\nundo\nsave " +
                                          (dir / "restored.json") + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto limits = test::humanoid().joint_limits();
  const Motion original = test::crawl_motion();
  const Motion saved = load_motion(doc, limits);  // `save` over the file
  EXPECT_DOUBLE_EQ(angle_deg(saved, 3, "l_shoulder_pitch"), -60);
  EXPECT_DOUBLE_EQ(angle_deg(load_motion(dir / "edited.json", limits), 3, "l_shoulder_pitch"), -60);
  const Motion restored = load_motion(dir / "restored.json", limits);
  EXPECT_EQ(restored, original);
  EXPECT_DOUBLE_EQ(angle_deg(restored, 3, "l_shoulder_pitch"),
                   angle_deg(original, 3, "l_shoulder_pitch"));
  EXPECT_FALSE(std::filesystem::exists(dir / ".crawl.json.autosave.json"));
}

// `keyfromsim`: after a play, the simulated posture replaces the key at the playhead (one
// undo takes it back); before any simulation it fails with the script's line, and the motion
// is kept.
TEST(GuiHeadless, KeyFromSimMakesTheSimulatedPostureTheKeyAtThePlayhead) {
  TempDir dir("gui_key_from_sim");
  const std::string doc = copy_crawl(dir);
  const Outcome r = run_headless(dir, "load " + doc + "\nselect l_elbow_pitch 4\nplay 0.6\nwait\n" +
                                          "keyfromsim\nsave " + (dir / "keyed.json") +
                                          "\nundo\nsave " + (dir / "undone.json") + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto limits = test::humanoid().joint_limits();
  const Motion original = test::crawl_motion();
  const Motion keyed = load_motion(dir / "keyed.json", limits);  // loads: within the limits
  ASSERT_EQ(keyed.keys.size(), original.keys.size());
  double changed = 0;
  for (std::size_t j = 0; j < keyed.joints.size(); ++j)
    changed = std::max(changed, std::abs(keyed.keys[4].angles[j] - original.keys[4].angles[j]));
  EXPECT_GT(changed, 0.01);
  for (std::size_t k = 0; k < keyed.keys.size(); ++k)
    if (k != 4) {
      EXPECT_EQ(keyed.keys[k], original.keys[k]) << "key " << k;
    }
  EXPECT_EQ(load_motion(dir / "undone.json", limits), original);

  const Outcome early =
      run_headless(dir, "load " + doc + "\nkeyfromsim\nsave " + (dir / "kept.json") + "\n");
  EXPECT_EQ(early.code, 2);
  EXPECT_NE(early.err.find(dir / "script.txt" + ":2: no simulated posture yet"), std::string::npos)
      << early.err;
  EXPECT_EQ(load_motion(dir / "kept.json", limits), original);
}

TEST(GuiHeadless, ABadScriptExitsWith2AndFileLineBeforeAnythingRuns) {
  TempDir dir("gui_bad_script");
  const std::string shot = dir / "never.png";
  const Outcome r = run_gui(dir, "frames 1\njump 3\n", "--headless --screenshot " + shot);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(dir / "script.txt" + ":2: unknown action 'jump'"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(shot));
}

TEST(GuiHeadless, ABadMouseLineExitsWith2AndFileLineBeforeAnythingRuns) {
  TempDir dir("gui_bad_mouse");
  const std::string shot = dir / "never.png";
  const std::string saved = dir / "never.json";
  const Outcome r = run_gui(
      dir, "load " + copy_crawl(dir) + "\nsave " + saved + "\nmouse drag key:3:l_hip_pitch\n",
      "--headless --screenshot " + shot);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(dir / "script.txt" + ":3: mouse: drag takes two targets, got 1 word"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(saved));
  EXPECT_FALSE(std::filesystem::exists(shot));
}

// A target that is not on screen fails its line at run time; the rest of the script runs.
TEST(GuiHeadless, AMouseTargetNotOnScreenIsAFailedLineAndTheScriptGoesOn) {
  TempDir dir("gui_mouse_target");
  const std::string shot = dir / "after.png";
  const Outcome r =
      run_headless(dir, "load " + copy_crawl(dir) +
                            "\nmouse click slider:no_such_joint\nscreenshot " + shot + "\n");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(dir / "script.txt" +
                       ":2: mouse: no 'slider:no_such_joint' on screen; there are slider:"),
            std::string::npos)
      << r.err;
  const auto info = frame_info(shot);
  EXPECT_TRUE(message_shown(info, "mouse: no 'slider:no_such_joint' on screen"))
      << info["messages"];
  // The frame info lists the targets: the panels and the widgets they named.
  for (const char* name : {"viewport", "graph", "dope_sheet", "pose", "key_area", "ruler",
                           "key:3:l_hip_pitch", "slider:l_knee_pitch", "button:Insert key"})
    EXPECT_TRUE(info["widgets"].contains(name)) << name;
  EXPECT_GT(info["widgets"]["viewport"]["w"].get<double>(), 100);
}

// File > Open of a Webots motion imports it as a new motion; saving it writes JSON elsewhere.
TEST(GuiHeadless, AWebotsMotionOpensAsANewMotionAndSavesAsJson) {
  TempDir dir("gui_import_webots");
  const std::string webots = dir / "wave.motion";
  const std::string text =
      "#WEBOTS_MOTION,V1.0,l_shoulder_pitch,r_shoulder_pitch\n"
      "00:00:000,Pose1,0,0\n00:00:500,Pose2,1.5,*\n00:01:000,Pose3,0,1.5\n";
  std::ofstream(webots) << text;
  const std::string shot = dir / "imported.png", saved = dir / "wave.json";
  const Outcome r =
      run_headless(dir, "load " + webots + "\nscreenshot " + shot + "\nsave " + saved + "\n");
  EXPECT_EQ(r.code, 0) << r.err;
  const auto info = frame_info(shot);
  EXPECT_EQ(info["document"], "wave (new)*");
  EXPECT_TRUE(message_shown(info, "imported " + webots + " as a new motion")) << info.dump();
  const Motion m = load_motion(saved, test::humanoid().joint_limits());
  ASSERT_EQ(m.keys.size(), 3u);
  EXPECT_NEAR(angle_deg(m, 1, "l_shoulder_pitch"), radians_to_degrees(1.5), 1e-9);
  EXPECT_FALSE(m.keys[1].sets(static_cast<std::size_t>(m.joint_index("r_shoulder_pitch"))));
  EXPECT_EQ(slurp(webots), text);  // the foreign file is never written
}

TEST(GuiHeadless, ABadFileIsAMessageAndTheOpenDocumentIsKept) {
  TempDir dir("gui_bad_file");
  const std::string doc = copy_crawl(dir);
  const std::string bad = dir / "bad.json";
  std::ofstream(bad) << "{\n  \"format\": \"sensegraph-motion\",\n  \"version\": 1,\n  oops\n}\n";
  const std::string shot = dir / "message.png";
  const Outcome r = run_headless(dir, "load " + doc + "\nload " + bad + "\nscreenshot " + shot +
                                          "\nsave " + (dir / "kept.json") + "\n");
  EXPECT_EQ(r.code, 2);  // an action failed
  EXPECT_NE(r.err.find("script.txt:2: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad + ":4:"), std::string::npos) << r.err;
  const auto info = frame_info(shot);
  EXPECT_EQ(info["document"], "crawl.json");
  bool shown = false;
  for (const auto& m : info["messages"])
    shown |= m.get<std::string>().find(bad) != std::string::npos;
  EXPECT_TRUE(shown);
  EXPECT_EQ(load_motion(dir / "kept.json", test::humanoid().joint_limits()), test::crawl_motion());
}

// A graph recorded on another robot (test::ring: two joints) would command the wrong servos:
// the app says so at the line of its joint names and keeps what it had open.
TEST(GuiHeadless, AGraphOfAnotherRobotIsAMessageAndTheOpenDocumentIsKept) {
  TempDir dir("gui_other_robot");
  const std::string doc = copy_crawl(dir);
  const std::string graph = dir / "ring.json";
  save_graph(test::ring(), graph);
  const std::string shot = dir / "message.png";
  const Outcome r = run_headless(dir, "load " + doc + "\nload " + graph + "\nscreenshot " + shot +
                                          "\nsave " + (dir / "kept.json") + "\n");
  EXPECT_EQ(r.code, 2);  // an action failed
  const std::string message = graph + ":7: graph was recorded with 2 joints, this robot has 22";
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  const auto info = frame_info(shot);
  EXPECT_EQ(info["document"], "crawl.json");
  bool shown = false;
  for (const auto& m : info["messages"])
    shown |= m.get<std::string>().find(message) != std::string::npos;
  EXPECT_TRUE(shown);
  EXPECT_EQ(load_motion(dir / "kept.json", test::humanoid().joint_limits()), test::crawl_motion());
}

TEST(GuiHeadless, AFailedSaveIsAMessageAndTheDocumentStaysOpenAndDirty) {
  TempDir dir("gui_failed_save");
  const std::string doc = copy_crawl(dir);
  const std::string before = slurp(doc);
  const std::string missing = dir / "missing/edited.json";
  // A non-empty folder where the file should go: the data is written and synced, then the
  // rename fails, the latest step a save can fail at.
  const std::string occupied = dir / "occupied";
  std::filesystem::create_directory(occupied);
  std::ofstream(occupied + "/inside") << "precious";
  const std::string shot = dir / "failed.png";
  const Outcome r = run_headless(dir, "load " + doc +
                                          "\nselect l_shoulder_pitch 3\nset l_shoulder_pitch -60\n"
                                          "save " +
                                          missing + "\nsave " + occupied + "\nscreenshot " + shot +
                                          "\nsave " + (dir / "kept.json") + "\n");
  EXPECT_EQ(r.code, 2);  // the failed saves; the script went on
  EXPECT_NE(r.err.find("script.txt:4: " + missing + ": cannot save: No such file or directory"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("script.txt:5: " + occupied + ": cannot save: Is a directory"),
            std::string::npos)
      << r.err;
  const auto info = frame_info(shot);
  EXPECT_EQ(info["document"], "crawl.json*");  // still crawl.json's, still unsaved
  EXPECT_TRUE(message_shown(info, missing + ": cannot save: No such file or directory")) << info;
  EXPECT_TRUE(message_shown(info, occupied + ": cannot save: Is a directory")) << info;
  // The edit was still there to save elsewhere; nothing else changed.
  const auto limits = test::humanoid().joint_limits();
  EXPECT_DOUBLE_EQ(angle_deg(load_motion(dir / "kept.json", limits), 3, "l_shoulder_pitch"), -60);
  EXPECT_EQ(slurp(doc), before);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
  EXPECT_EQ(slurp(occupied + "/inside"), "precious");
  EXPECT_FALSE(has_temporary(dir.path()));
}

TEST(GuiHeadless, AnAutosaveThatKeepsFailingIsSaidOnce) {
  // Every 0.2 s for 1.5 s the autosave fails on the read-only disk: one message, not seven.
  TempDir dir("gui_autosave_fails");
  test::TmpfsMount disk(dir.path() / "disk", 64 * 1024);
  if (!disk.ok()) GTEST_SKIP() << disk.error();
  const std::string doc = (disk.folder() / "crawl.json").string();
  std::filesystem::copy_file(test::asset("assets/motions/crawl.json"), doc);
  if (!disk.make_read_only()) GTEST_SKIP() << disk.error();
  const std::string shot = dir / "autosave.png";
  const Outcome r = run_gui(dir,
                            "load " + doc + "\nselect r_elbow_pitch 7\nset r_elbow_pitch -40\n" +
                                "sleep 1.5\nscreenshot " + shot + "\n",
                            "--headless --frame-info --size 1280x800 --autosave-seconds 0.2");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto info = frame_info(shot);
  int failures = 0;
  for (const auto& m : info["messages"])
    failures += m.get<std::string>().find("autosave failed") != std::string::npos;
  EXPECT_EQ(failures, 1) << info;
  EXPECT_TRUE(message_shown(info, "Read-only file system")) << info;
}

TEST(GuiHeadless, SavingOnAReadOnlyDiskIsAMessageAndTheEditCanBeSavedElsewhere) {
  // Ctrl+S over the document's own file, on a file system that refuses writes even to root.
  TempDir dir("gui_readonly_save");
  test::TmpfsMount disk(dir.path() / "disk", 64 * 1024);
  if (!disk.ok()) GTEST_SKIP() << disk.error();
  const std::string doc = (disk.folder() / "crawl.json").string();
  std::filesystem::copy_file(test::asset("assets/motions/crawl.json"), doc);
  const std::string before = slurp(doc);
  if (!disk.make_read_only()) GTEST_SKIP() << disk.error();
  const std::string shot = dir / "readonly.png";
  const Outcome r = run_headless(
      dir, "load " + doc + "\nselect r_elbow_pitch 7\nset r_elbow_pitch -40\nsave\nscreenshot " +
               shot + "\nsave " + (dir / "kept.json") + "\n");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("script.txt:4: " + doc + ": cannot save: Read-only file system"),
            std::string::npos)
      << r.err;
  const auto info = frame_info(shot);
  EXPECT_EQ(info["document"], "crawl.json*");
  EXPECT_TRUE(message_shown(info, "Read-only file system")) << info;
  EXPECT_DOUBLE_EQ(angle_deg(load_motion(dir / "kept.json", test::humanoid().joint_limits()), 7,
                             "r_elbow_pitch"),
                   -40);
  EXPECT_EQ(slurp(doc), before);
  EXPECT_FALSE(has_temporary(disk.folder()));
}

TEST(GuiHeadless, AnAutosaveNewerThanItsFileIsOfferedAndRecovered) {
  TempDir dir("gui_recover");
  const std::string doc = copy_crawl(dir);
  Motion edited = test::crawl_motion();
  edited.keys[2].angles[static_cast<std::size_t>(edited.joint_index("r_elbow_pitch"))] =
      degrees_to_radians(-30);
  save_motion(edited, dir / ".crawl.json.autosave.json");
  const Outcome r = run_headless(dir, "load " + doc + "\nrecover\nsave\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_DOUBLE_EQ(angle_deg(load_motion(doc, test::humanoid().joint_limits()), 2, "r_elbow_pitch"),
                   -30);
  // Without an autosave there is nothing to recover: the action fails.
  EXPECT_EQ(run_headless(dir, "load " + doc + "\nrecover\n").code, 2);
}

// --- the keyboard shortcuts (docs/app.md#keyboard), pressed by the script's `key` ---------

Motion load_saved(const std::string& path) {
  return load_motion(path, test::humanoid().joint_limits());
}

TEST(GuiKeys, CtrlZUndoesAndCtrlYOrCtrlShiftZRedo) {
  TempDir dir("gui_keys_undo");
  const std::string doc = copy_crawl(dir);
  const Outcome r =
      run_headless(dir, "load " + doc +
                            "\nselect l_shoulder_pitch 3\nset l_shoulder_pitch -60\n"
                            "key ctrl+z\nsave " +
                            (dir / "undone.json") + "\nkey ctrl+y\nsave " + (dir / "redone.json") +
                            "\nkey ctrl+z\nkey ctrl+shift+z\n"
                            "save " +
                            (dir / "redone_shift.json") + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(load_saved(dir / "undone.json"), test::crawl_motion());
  EXPECT_DOUBLE_EQ(angle_deg(load_saved(dir / "redone.json"), 3, "l_shoulder_pitch"), -60);
  EXPECT_DOUBLE_EQ(angle_deg(load_saved(dir / "redone_shift.json"), 3, "l_shoulder_pitch"), -60);
}

TEST(GuiKeys, CtrlSSavesOverTheFile) {
  TempDir dir("gui_keys_save");
  const std::string doc = copy_crawl(dir);
  const std::string edited = dir / "edited.png", saved = dir / "saved.png";
  const Outcome r = run_headless(dir, "load " + doc +
                                          "\nselect r_elbow_pitch 2\nset r_elbow_pitch -30\n"
                                          "screenshot " +
                                          edited + "\nkey ctrl+s\nscreenshot " + saved + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(frame_info(edited)["document"], "crawl.json*");
  EXPECT_EQ(frame_info(saved)["document"], "crawl.json");
  EXPECT_DOUBLE_EQ(angle_deg(load_saved(doc), 2, "r_elbow_pitch"), -30);
}

TEST(GuiKeys, DeleteRemovesTheSelectedKey) {
  TempDir dir("gui_keys_delete");
  const std::string doc = copy_crawl(dir);
  const std::string shot = dir / "deleted.png";
  const Outcome r = run_headless(dir, "load " + doc + "\nselect 0 3\nkey delete\nscreenshot " +
                                          shot + "\nsave " + (dir / "deleted.json") + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const Motion original = test::crawl_motion();
  const Motion m = load_saved(dir / "deleted.json");
  ASSERT_EQ(m.keys.size(), original.keys.size() - 1);
  EXPECT_EQ(m.keys[3], original.keys[4]);
  const auto info = frame_info(shot);
  EXPECT_EQ(info["keys"], original.keys.size() - 1);
  EXPECT_EQ(info["selected_key"], 3);  // the key after the deleted one
}

TEST(GuiKeys, AltWithAShortcutsKeyDoesNothing) {
  TempDir dir("gui_keys_alt");
  const std::string doc = copy_crawl(dir);
  const std::string shot = dir / "alt.png";
  const Outcome r = run_headless(dir, "load " + doc + "\nselect 0 3\nkey alt+delete\nkey alt+h\n" +
                                          "screenshot " + shot + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto info = frame_info(shot);
  EXPECT_EQ(info["keys"], test::crawl_motion().keys.size());
  EXPECT_EQ(info["help"], false);
}

// Insert adds a key at the playhead, which End moves off the keys of a new motion (one key at
// 0 s, timeline to 1 s). On a key's time (Home here) it is refused with a message.
TEST(GuiKeys, InsertAddsAKeyAtThePlayheadOrANudgeAfterAKeyThere) {
  TempDir dir("gui_keys_insert");
  const std::string inserted = dir / "inserted.png", nudged = dir / "nudged.png";
  const Outcome r = run_headless(dir, "key end\nkey insert\nscreenshot " + inserted + "\nsave " +
                                          (dir / "inserted.json") + "\nkey home\nkey insert\n" +
                                          "screenshot " + nudged + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const Motion m = load_saved(dir / "inserted.json");
  ASSERT_EQ(m.keys.size(), 2u);
  EXPECT_DOUBLE_EQ(m.keys[1].time, 1.0);
  EXPECT_EQ(m.keys[1].angles, m.keys[0].angles);  // the pose the motion has there
  const auto info = frame_info(inserted);
  EXPECT_EQ(info["keys"], 2);
  EXPECT_EQ(info["selected_key"], 1);
  // Home puts the playhead on key 0: the key goes 10 ms later, and the app says so.
  const auto after = frame_info(nudged);
  EXPECT_EQ(after["keys"], 3);
  EXPECT_EQ(after["selected_key"], 1);
  EXPECT_DOUBLE_EQ(after["playhead"].get<double>(), 0.01);
  bool said = false;
  for (const auto& message : after["messages"])
    said |= message.get<std::string>().find(
                "already at the playhead: inserted key 1 10 ms later") != std::string::npos;
  EXPECT_TRUE(said) << after["messages"];
}

TEST(GuiKeys, LeftAndRightSelectThePreviousAndNextKeyHomeAndEndMoveThePlayhead) {
  TempDir dir("gui_keys_arrows");
  const std::string doc = copy_crawl(dir);
  const std::string right = dir / "right.png", left = dir / "left.png", wrap = dir / "wrap.png",
                    home = dir / "home.png", end = dir / "end.png";
  const Outcome r = run_headless(
      dir, "load " + doc + "\nselect l_shoulder_pitch 3\nkey right\nscreenshot " + right +
               "\nset l_shoulder_pitch -50\nkey left\nkey left\nscreenshot " + left +
               "\nset l_shoulder_pitch -40\nsave " + (dir / "edited.json") +
               "\nselect 0 0\nkey left\nscreenshot " + wrap + "\nkey home\nscreenshot " + home +
               "\nkey end\nscreenshot " + end + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const Motion original = test::crawl_motion();
  const auto after_right = frame_info(right);
  EXPECT_EQ(after_right["selected_key"], 4);
  EXPECT_DOUBLE_EQ(after_right["playhead"].get<double>(), original.keys[4].time);
  EXPECT_EQ(after_right["viewport_source"], "editor");
  EXPECT_EQ(frame_info(left)["selected_key"], 2);
  // The edits landed on the keys the arrows selected, and only there.
  Motion expected = original;
  const auto j = static_cast<std::size_t>(original.joint_index("l_shoulder_pitch"));
  expected.keys[4].angles[j] = degrees_to_radians(-50);
  expected.keys[2].angles[j] = degrees_to_radians(-40);
  const Motion edited = load_saved(dir / "edited.json");
  EXPECT_DOUBLE_EQ(angle_deg(edited, 4, "l_shoulder_pitch"), -50);
  EXPECT_DOUBLE_EQ(angle_deg(edited, 2, "l_shoulder_pitch"), -40);
  EXPECT_EQ(edited.keys, expected.keys);
  // crawl loops: left of the first key is the last.
  EXPECT_EQ(frame_info(wrap)["selected_key"], original.keys.size() - 1);
  EXPECT_DOUBLE_EQ(frame_info(home)["playhead"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(frame_info(end)["playhead"].get<double>(), original.period);
}

TEST(GuiKeys, CtrlCCopiesTheSelectedKeysPoseAndCtrlVPastesItOnAnother) {
  TempDir dir("gui_keys_copy");
  const Outcome r = run_headless(
      dir, "load " + copy_crawl(dir) + "\nselect 0 2\nkey ctrl+c\nselect 0 5\nkey ctrl+v\nsave " +
               (dir / "pasted.json") + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const Motion original = test::crawl_motion();
  ASSERT_NE(original.keys[5].angles, original.keys[2].angles);
  const Motion m = load_saved(dir / "pasted.json");
  EXPECT_EQ(m.keys[5].angles, original.keys[2].angles);
  EXPECT_EQ(m.keys[5].time, original.keys[5].time);
  EXPECT_EQ(m.keys[2], original.keys[2]);
}

TEST(GuiKeys, SpaceStartsThePlayInTheSimulation) {
  TempDir dir("gui_keys_play");
  const std::string before = dir / "before.png", played = dir / "played.png";
  const Outcome r = run_headless(dir, "load " + copy_crawl(dir) + "\nscreenshot " + before +
                                          "\nkey space\nwait\nscreenshot " + played + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto idle = frame_info(before);
  EXPECT_EQ(idle["sim"]["job"], "none");
  EXPECT_EQ(idle["viewport_source"], "editor");
  const auto info = frame_info(played);
  EXPECT_EQ(info["sim"]["job"], "play");
  EXPECT_FALSE(info["sim"]["running"].get<bool>());  // `wait` let it finish
  EXPECT_EQ(info["viewport_source"], "simulation");
}

// Pausing needs a job that is still running when the key comes: an hour of simulated time
// (the script runs jobs as fast as they go), which the app stops when the script ends.
TEST(GuiKeys, SpacePausesARunningPlayAndResumesIt) {
  TempDir dir("gui_keys_pause");
  const std::string running = dir / "running.png", paused = dir / "paused.png",
                    resumed = dir / "resumed.png";
  const Outcome r = run_headless(dir, "load " + copy_crawl(dir) + "\nplay 3600\nscreenshot " +
                                          running + "\nkey space\nscreenshot " + paused +
                                          "\nkey space\nscreenshot " + resumed + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto before = frame_info(running)["sim"];
  ASSERT_TRUE(before["running"].get<bool>()) << before;  // else Space would start a new play
  EXPECT_FALSE(before["paused"].get<bool>());
  const auto during = frame_info(paused)["sim"];
  EXPECT_EQ(during["job"], "play");
  EXPECT_TRUE(during["running"].get<bool>());
  EXPECT_TRUE(during["paused"].get<bool>());
  const auto after = frame_info(resumed)["sim"];
  EXPECT_TRUE(after["running"].get<bool>());
  EXPECT_FALSE(after["paused"].get<bool>());
}

TEST(GuiKeys, HOpensAndClosesTheHelp) {
  TempDir dir("gui_keys_help");
  const std::string closed = dir / "closed.png", open = dir / "open.png", again = dir / "again.png";
  const Outcome r = run_headless(dir, "screenshot " + closed + "\nkey h\nscreenshot " + open +
                                          "\nkey h\nscreenshot " + again + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(frame_info(closed)["help"].get<bool>());
  EXPECT_TRUE(frame_info(open)["help"].get<bool>());
  EXPECT_FALSE(frame_info(again)["help"].get<bool>());
}

// Ctrl+O opens the path dialog with its field focused: the letters typed then are the path,
// not shortcuts (H would open the help), and Enter opens it.
TEST(GuiKeys, KeysGoToAFocusedTextFieldNotToTheShortcuts) {
  TempDir dir("gui_keys_field");
  const std::string typing = dir / "typing.png", after = dir / "after.png";
  const Outcome r = run_headless(
      dir, "load " + copy_crawl(dir) + "\nkey ctrl+o\nframes 2\nkey h\nkey q\n" + "screenshot " +
               typing + "\nkey enter\nkey h\nscreenshot " + after + "\n");
  ASSERT_EQ(r.code, 0) << r.err;  // the failed open is the user's, not the script's
  EXPECT_FALSE(frame_info(typing)["help"].get<bool>());
  const auto info = frame_info(after);
  EXPECT_TRUE(info["help"].get<bool>());  // the dialog closed: H is a shortcut again
  bool opened_hq = false;
  for (const auto& message : info["messages"])
    opened_hq |= message.get<std::string>().find("hq") != std::string::npos;
  EXPECT_TRUE(opened_hq) << info["messages"];
  EXPECT_EQ(info["document"], "crawl.json");
}

// --- the dialogs, through the script's `menu`, `click` and `type` --------------------------

// An edit on key 3 of crawl (l_shoulder_pitch to -60 degrees), as a script's lines.
const char* const kEdit = "select l_shoulder_pitch 3\nset l_shoulder_pitch -60\n";

TEST(GuiDialogs, QuitOnASavedMotionQuitsAtOnce) {
  TempDir dir("gui_quit_clean");
  const std::string never = dir / "never.png";
  const Outcome r =
      run_headless(dir, "load " + copy_crawl(dir) + "\nmenu quit\nscreenshot " + never + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(never));  // the app quit before it
}

TEST(GuiDialogs, QuitWithUnsavedEditsAsksAndCancelKeepsTheEdits) {
  TempDir dir("gui_quit_cancel");
  const std::string asked = dir / "asked.png", after = dir / "after.png";
  const Outcome r =
      run_headless(dir, "load " + copy_crawl(dir) + "\n" + kEdit + "menu quit\nscreenshot " +
                            asked + "\nclick Cancel\nscreenshot " + after + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(frame_info(asked)["modal"], "Unsaved changes");
  const auto info = frame_info(after);
  EXPECT_TRUE(info["modal"].is_null()) << info["modal"];
  EXPECT_EQ(info["document"], "crawl.json*");
}

TEST(GuiDialogs, QuitWithoutSavingQuitsAndLeavesTheFile) {
  TempDir dir("gui_quit_discard");
  const std::string doc = copy_crawl(dir);
  const std::string never = dir / "never.png";
  const Outcome r =
      run_headless(dir, "load " + doc + "\n" + kEdit +
                            "menu quit\nclick Quit without saving\nscreenshot " + never + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(never));
  EXPECT_EQ(load_saved(doc), test::crawl_motion());
}

TEST(GuiDialogs, SaveAndQuitSavesOverTheFileAndQuits) {
  TempDir dir("gui_quit_save");
  const std::string doc = copy_crawl(dir);
  const std::string never = dir / "never.png";
  const Outcome r =
      run_headless(dir, "load " + doc + "\n" + kEdit +
                            "menu quit\nclick Save and quit\nscreenshot " + never + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(never));
  EXPECT_DOUBLE_EQ(angle_deg(load_saved(doc), 3, "l_shoulder_pitch"), -60);
}

TEST(GuiDialogs, ClickingAButtonNoDialogShowsFails) {
  TempDir dir("gui_click_nothing");
  const std::string shot = dir / "shot.png";
  const Outcome r = run_headless(dir, "click OK\nscreenshot " + shot + "\n");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("script.txt:1: click: no button 'OK' on screen"), std::string::npos)
      << r.err;
  EXPECT_TRUE(std::filesystem::exists(shot));  // the script went on
}

TEST(GuiDialogs, TypedPathInTheOpenDialogOpensThatFile) {
  TempDir dir("gui_type_open");
  const std::string other = dir / "other.json";
  std::filesystem::copy_file(copy_crawl(dir), other);
  const std::string shot = dir / "opened.png";
  const Outcome r = run_headless(dir, "menu open\nframes 2\nkey ctrl+a\ntype " + other +
                                          "\nkey enter\nscreenshot " + shot + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto info = frame_info(shot);
  EXPECT_EQ(info["document"], "other.json");
  EXPECT_TRUE(info["modal"].is_null()) << info["modal"];
}

// --- issue 11: Save as offers the right file; "quit after saving" ends with its dialog -----

// Two documents opened in turn: Save as offers the one open now. (It offered the session's
// first document, and Enter wrote the second motion over the first file.)
TEST(GuiDialogs, SaveAsOffersTheOpenDocumentsPathNotTheFirstOnes) {
  TempDir dir("gui_save_as_current");
  const std::string first = copy_crawl(dir), second = dir / "second.json";
  std::filesystem::copy_file(first, second);
  const std::string before = slurp(first);
  const std::string shot = dir / "saved.png";
  const Outcome r =
      run_headless(dir, "load " + first + "\nframes 1\nload " + second + "\n" + kEdit +
                            "menu save_as\nframes 2\nkey enter\nscreenshot " + shot + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(slurp(first) == before) << first << " was overwritten";
  EXPECT_DOUBLE_EQ(angle_deg(load_saved(second), 3, "l_shoulder_pitch"), -60);
  const auto info = frame_info(shot);
  EXPECT_EQ(info["document"], "second.json");
  EXPECT_TRUE(info["modal"].is_null()) << info["modal"];
}

// An untitled motion's Save as offers a name in the current folder that no file has yet.
TEST(GuiDialogs, SaveAsOfAnUntitledMotionOffersANameNoFileHas) {
  TempDir dir("gui_save_as_untitled");
  std::ofstream(dir / "untitled.json") << "someone's file";
  const std::string shot = dir / "saved.png";
  const Outcome r = run_headless(
      dir, "insert 0.5\nmenu save_as\nframes 2\nkey enter\nscreenshot " + shot + "\n", dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "untitled.json"), "someone's file");
  ASSERT_TRUE(std::filesystem::exists(dir / "untitled-2.json"));
  EXPECT_EQ(load_saved(dir / "untitled-2.json").keys.size(), 2u);
  EXPECT_EQ(frame_info(shot)["document"], "untitled-2.json");
}

// Another document opened (a file dropped) while Save as is open: the dialog was the first
// document's, it closes unanswered (Enter wrote the new document over the old one's file).
TEST(GuiDialogs, OpeningAnotherDocumentClosesItsSaveAsDialog) {
  TempDir dir("gui_save_as_replaced");
  const std::string first = copy_crawl(dir), second = dir / "second.json";
  Motion edited = test::crawl_motion();
  edited.keys[3].angles[static_cast<std::size_t>(edited.joint_index("l_shoulder_pitch"))] =
      degrees_to_radians(-60);
  save_motion(edited, second);
  const std::string before = slurp(first);
  const std::string shot = dir / "after.png";
  const Outcome r = run_headless(dir, "load " + first + "\nmenu save_as\nframes 2\nload " + second +
                                          "\nkey enter\nscreenshot " + shot + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(slurp(first) == before) << first << " was overwritten";
  const auto info = frame_info(shot);
  EXPECT_EQ(info["document"], "second.json");
  EXPECT_TRUE(info["modal"].is_null()) << info["modal"];
}

// "Save and quit" on an untitled motion opens Save as; cancelling it cancels the quit, and the
// next close asks again. (The quit stayed decided: the next close quit with new edits unsaved.)
TEST(GuiDialogs, CancellingTheSaveAsOfSaveAndQuitAsksAgainAtTheNextQuit) {
  TempDir dir("gui_quit_cancel_save_as");
  const std::string save_as = dir / "save_as.png", asked = dir / "asked.png";
  const Outcome r =
      run_headless(dir,
                   "insert 0.5\nmenu quit\nclick Save and quit\nscreenshot " + save_as +
                       "\nclick Cancel\ninsert 0.7\nmenu quit\nscreenshot " + asked + "\n",
                   dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(frame_info(save_as)["modal"], "Save motion as");
  ASSERT_TRUE(std::filesystem::exists(asked)) << "quit without asking";
  const auto info = frame_info(asked);
  EXPECT_EQ(info["modal"], "Unsaved changes");
  EXPECT_EQ(info["keys"], 3);
}

// "Save and quit" on an untitled motion: the Save as it opens saves, then the app quits.
TEST(GuiDialogs, SaveAndQuitOfAnUntitledMotionQuitsOnceItsSaveAsSucceeds) {
  TempDir dir("gui_quit_save_as");
  const std::string never = dir / "never.png";
  const Outcome r = run_headless(
      dir,
      "insert 0.5\nmenu quit\nclick Save and quit\nframes 2\nkey enter\nscreenshot " + never + "\n",
      dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(never));
  ASSERT_TRUE(std::filesystem::exists(dir / "untitled.json"));
  EXPECT_EQ(load_saved(dir / "untitled.json").keys.size(), 2u);
}

// The Save as of "Save and quit" fails: no quit, and the next close asks again.
TEST(GuiDialogs, AFailedSaveOfSaveAndQuitAsksAgainAtTheNextQuit) {
  TempDir dir("gui_quit_failed_save_as");
  const std::string missing = dir / "missing/motion.json";
  const std::string asked = dir / "asked.png";
  const Outcome r =
      run_headless(dir,
                   "insert 0.5\nmenu quit\nclick Save and quit\nframes 2\nkey ctrl+a\ntype " +
                       missing + "\nkey enter\ninsert 0.7\nmenu quit\nscreenshot " + asked + "\n",
                   dir.path());
  ASSERT_TRUE(std::filesystem::exists(asked)) << "quit without asking; " << r.err;
  const auto info = frame_info(asked);
  EXPECT_EQ(info["modal"], "Unsaved changes");
  EXPECT_TRUE(message_shown(info, missing + ": cannot save")) << info["messages"];
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
}

// "Save and quit" over the motion's own file fails (a read-only disk): no quit, and the next
// close asks again.
TEST(GuiDialogs, AFailedSaveAndQuitOverTheFileAsksAgainAtTheNextQuit) {
  TempDir dir("gui_quit_failed_save");
  test::TmpfsMount disk(dir.path() / "disk", 64 * 1024);
  if (!disk.ok()) GTEST_SKIP() << disk.error();
  const std::string doc = (disk.folder() / "crawl.json").string();
  std::filesystem::copy_file(test::asset("assets/motions/crawl.json"), doc);
  if (!disk.make_read_only()) GTEST_SKIP() << disk.error();
  const std::string failed = dir / "failed.png", asked = dir / "asked.png";
  const Outcome r = run_headless(
      dir, "load " + doc + "\n" + kEdit + "menu quit\nclick Save and quit\n" + "screenshot " +
               failed + "\nset l_shoulder_pitch -50\nmenu quit\n" + "screenshot " + asked + "\n");
  ASSERT_TRUE(std::filesystem::exists(failed)) << r.err;
  const auto after_failure = frame_info(failed);
  EXPECT_TRUE(after_failure["modal"].is_null()) << after_failure["modal"];
  EXPECT_TRUE(message_shown(after_failure, "Read-only file system")) << after_failure["messages"];
  ASSERT_TRUE(std::filesystem::exists(asked)) << "quit without asking";
  EXPECT_EQ(frame_info(asked)["modal"], "Unsaved changes");
}

// Save graph as offers the file of the graph shown, not the one saved before: a new recording
// is offered a new name. (It offered the path last typed, the previous graph's file.)
TEST(GuiDialogs, SaveGraphAsOffersANewNameForANewRecording) {
  TempDir dir("gui_save_graph_as");
  const std::string first = dir / "first.graph.json";
  const std::string shot = dir / "saved.png";
  const Outcome r = run_headless(
      dir,
      "load " + copy_crawl(dir) + "\nrecord 1\nwait\nmenu save_graph\nframes 2\nkey ctrl+a\ntype " +
          first +
          "\nkey enter\nframes 1\nrecord 1\nwait\nmenu save_graph\nframes 2\nkey enter\n"
          "screenshot " +
          shot + "\n",
      dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(first));
  EXPECT_TRUE(std::filesystem::exists(dir / "graph.json"));
  // The offered name is relative; the dialog takes it in the folder it shows (the working
  // folder here) and saves there, by its absolute path.
  EXPECT_TRUE(message_shown(frame_info(shot), "saved graph " + std::string(dir / "graph.json")))
      << frame_info(shot)["messages"];
}

// File > Open browses: a typed folder is gone into, Down selects its first file, Enter opens it.
// The browser lists folders first and only motions and graphs (app/gui/file_browser.h).
TEST(GuiDialogs, OpenBrowsesIntoAFolderAndOpensAFileFromTheKeyboard) {
  TempDir dir("gui_open_browser");
  const std::filesystem::path motions = dir / "motions";
  std::filesystem::create_directories(motions / "old");
  const std::string crawl = copy_crawl(dir);
  std::filesystem::rename(crawl, motions / "crawl.json");
  std::ofstream(motions / "notes.txt") << "not a motion";
  const std::string browsing = dir / "browsing.png";
  const std::string opened = dir / "opened.png";
  const Outcome r =
      run_headless(dir,
                   "menu open\nframes 2\nkey ctrl+a\ntype motions\nkey enter\n"
                   "frames 2\nkey down\nkey down\nframes 1\nscreenshot " +
                       browsing + "\nkey enter\nframes 2\nscreenshot " + opened + "\n",
                   dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json b = frame_info(browsing);
  EXPECT_EQ(b["modal"], "Open file");
  EXPECT_EQ(b["dialog"]["folder"], motions.string());
  EXPECT_EQ(b["dialog"]["entries"], (nlohmann::json{"..", "[old]", "crawl.json"}));
  EXPECT_EQ(b["dialog"]["selected"], "crawl.json");
  const nlohmann::json o = frame_info(opened);
  EXPECT_TRUE(o["modal"].is_null()) << o["modal"];
  EXPECT_TRUE(message_shown(o, "opened " + (motions / "crawl.json").string())) << o["messages"];
  EXPECT_EQ(o["document"], "crawl.json");
}

// A second close while the question is on screen leaves it there: it does not quit unsaved.
TEST(GuiDialogs, ClosingAgainWhileAskedKeepsAsking) {
  TempDir dir("gui_quit_twice");
  const std::string asked = dir / "asked.png";
  const Outcome r = run_headless(dir, "load " + copy_crawl(dir) + "\n" + kEdit +
                                          "menu quit\nmenu quit\nscreenshot " + asked + "\n");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(asked)) << "quit without saving";
  EXPECT_EQ(frame_info(asked)["modal"], "Unsaved changes");
}

TEST(GuiWindow, TheRealGlfwWindowRunsUnderXvfb) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed";
  TempDir dir("gui_xvfb");
  const std::string shot = dir / "window.png";
  const std::string script = dir / "script.txt";
  // The shortcuts through the GLFW backend's io.KeyMap: an edit undone by Ctrl+Z, the help by H.
  std::ofstream(script) << "load " << copy_crawl(dir)
                        << "\nframes 2\nselect l_shoulder_pitch 3\nset l_shoulder_pitch -60\n"
                        << "key ctrl+z\nsave " << (dir / "undone.json") << "\nkey h\n";
  // detect_leaks=0 for this one process: libGL dlopens Mesa's DRI driver and unloads it at
  // exit, so LeakSanitizer reports its 112 bytes from an "<unknown module>" that no
  // suppression by library name can match. The headless tests keep leak checking.
  const std::string command = "ASAN_OPTIONS=detect_leaks=0 xvfb-run -a " +
                              std::string(SG_SENSEGRAPH_EXE) +
                              " gui --size 960x640 --frame-info --script " + script +
                              " --screenshot " + shot + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  const Image im = read_png(shot);
  EXPECT_EQ(im.width, 960);
  EXPECT_EQ(im.height, 640);
  EXPECT_EQ(frame_info(shot)["document"], "undone.json");
  EXPECT_TRUE(frame_info(shot)["help"].get<bool>());
  EXPECT_EQ(load_saved(dir / "undone.json"), test::crawl_motion());
  std::set<std::array<std::uint8_t, 4>> colours;
  for (int y = 0; y < im.height; y += 4)
    for (int x = 0; x < im.width; x += 4) colours.insert(im.at(x, y));
  EXPECT_GT(colours.size(), 200u);  // panels, text and the rendered robot, not a blank window
}

// The script's mouse replaces the GLFW backend's pointer (written after it each frame): a pose
// slider dragged past its end in a real window sets the joint's limit.
TEST(GuiWindow, TheScriptsMouseDrivesTheWidgetsOfARealWindow) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run is not installed";
  TempDir dir("gui_xvfb_mouse");
  const std::string script = dir / "script.txt";
  std::ofstream(script) << "load " << copy_crawl(dir) << "\nselect l_knee_pitch 3\nframes 2\n"
                        << "mouse drag slider:l_knee_pitch slider:l_knee_pitch@1.5\nsave "
                        << (dir / "dragged.json") << "\n";
  const std::string command = "ASAN_OPTIONS=detect_leaks=0 xvfb-run -a " +
                              std::string(SG_SENSEGRAPH_EXE) + " gui --size 960x640 --script " +
                              script + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  const Motion dragged = load_saved(dir / "dragged.json");
  const std::size_t knee = static_cast<std::size_t>(dragged.joint_index("l_knee_pitch"));
  const double upper = test::humanoid().joint_limits()[knee].upper;
  EXPECT_NEAR(dragged.keys[3].angles[knee], upper, 1e-6);
  EXPECT_NE(test::crawl_motion().keys[3].angles[knee], upper);
}

TEST(GuiHeadless, HelpAndMisuse) {
  const std::string exe = SG_SENSEGRAPH_EXE;
  EXPECT_EQ(std::system((exe + " gui --help > /dev/null").c_str()), 0);
  const int no_script = std::system((exe + " gui --headless > /dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(no_script), 2);
  const int bad_size =
      std::system((exe + " gui --headless --screenshot x.png --size 12 > /dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(bad_size), 2);
}

}  // namespace
}  // namespace sg
