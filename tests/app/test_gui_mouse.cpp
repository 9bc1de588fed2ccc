// The script's mouse (`mouse`, docs/gui_script.md) through Dear ImGui's input, in the app run
// in-process: each test drives the panels' own widgets — the dope sheet's keys and box, a pose
// slider, the viewport's camera, the graph view's nodes, the path dialog's list — and checks the
// state they changed and, where it shows, the pixels. SG_TEST_IMAGE_DIR keeps the pictures.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "app/gui/mouse_gesture.h"
#include "app/gui/script_runner.h"
#include "app/gui/ui_script.h"
#include "keyframes/angle_units.h"
#include "keyframes/motion_file.h"
#include "render/png_io.h"
#include "tests/app/headless_app.h"
#include "tests/render/figure_fixtures.h"

namespace sg {
namespace {

using test::TempDir;

struct App : test::HeadlessApp {
  App() : HeadlessApp(1280, 800) {}

  // Runs a script to its end in the order gui_main's loop runs one; returns its failures.
  int run(const std::string& script) {
    ScriptRunner runner(parse_ui_script(script, "mouse.txt"), "mouse.txt", false);
    for (;;) {
      runner.before_frame(app);
      if (runner.done()) break;
      imgui.begin_frame(&runner.mouse());
      app.frame(platform);
      imgui.end_frame();
      app.render_offscreen();
      imgui.draw_frame();
      runner.after_frame(app, platform.context());
      platform.present();
    }
    return runner.failures();
  }

  // The frame drawn last, kept as NAME.png in SG_TEST_IMAGE_DIR when that is set.
  Image picture(const std::string& name) {
    Image im = platform.context().read_pixels();
    if (const char* dir = std::getenv("SG_TEST_IMAGE_DIR"))
      write_png(im, std::string(dir) + "/mouse_" + name + ".png");
    return im;
  }

  const PanelRect& widget(const std::string& name) const {
    const auto it = app.frame_info.widgets.find(name);
    if (it == app.frame_info.widgets.end()) throw std::runtime_error("no widget " + name);
    return it->second;
  }
  MousePoint centre(const std::string& name) const {
    const PanelRect& r = widget(name);
    return {r.x + r.w / 2, r.y + r.h / 2};
  }
  std::size_t joint(const std::string& name) const { return app.editor.joint_index(name); }
  double angle_deg(std::size_t key, const std::string& name) const {
    return radians_to_degrees(app.editor.motion().keys[key].angles[joint(name)]);
  }
};

// Pixels of a rectangle that differ by more than a few levels in some channel.
std::size_t differing_pixels(const Image& a, const Image& b, const PanelRect& r) {
  std::size_t n = 0;
  for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h); ++y)
    for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w); ++x) {
      const auto p = a.at(x, y), q = b.at(x, y);
      for (int c = 0; c < 3; ++c)
        if (std::abs(p[c] - q[c]) > 8) {
          ++n;
          break;
        }
    }
  return n;
}

bool orange(const std::array<std::uint8_t, 4>& p) {  // the primary key, IM_COL32(255, 170, 40)
  return p[0] > 230 && p[1] > 140 && p[1] < 200 && p[2] < 80;
}

// A key's diamond, beside its centre: the playhead's line runs down the selected key's.
std::array<std::uint8_t, 4> diamond_pixel(const Image& im, MousePoint centre) {
  return im.at(static_cast<int>(centre.x) + 3, static_cast<int>(centre.y));
}

std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The dope sheet's time axis in pixels per second, from two keys' diamonds.
double pixels_per_second(const App& a, std::size_t k0, std::size_t k1, const std::string& row) {
  const Motion& m = a.app.editor.motion();
  const std::string p = "key:" + std::to_string(k0) + ":" + row;
  const std::string q = "key:" + std::to_string(k1) + ":" + row;
  return (a.centre(q).x - a.centre(p).x) / (m.keys[k1].time - m.keys[k0].time);
}

TEST(GuiMouse, DraggingAKeyInTheDopeSheetMovesItInTimeAndOneUndoPutsItBack) {
  App a;
  ASSERT_EQ(a.run("select l_hip_pitch 3\nframes 2\n"), 0);
  const Motion before = a.app.editor.motion();
  const double px_per_s = pixels_per_second(a, 3, 4, "l_hip_pitch");
  ASSERT_GT(px_per_s, 50);
  const MousePoint from = a.centre("key:3:l_hip_pitch");
  const Image still = a.picture("key_before");
  ASSERT_TRUE(orange(diamond_pixel(still, from)));

  ASSERT_EQ(a.run("mouse drag key:3:l_hip_pitch key:3:l_hip_pitch+12,0\nframes 1\n"), 0);
  const Motion& after = a.app.editor.motion();
  ASSERT_EQ(after.keys.size(), before.keys.size());
  // 12 px at the axis's scale, snapped to 10 ms as a drag without Shift is: within a pixel's
  // worth and half the snap.
  const double want = before.keys[3].time + 12 / px_per_s;
  EXPECT_NEAR(after.keys[3].time, want, 1 / px_per_s + 0.005);
  EXPECT_NEAR(after.keys[3].time * 100, std::round(after.keys[3].time * 100), 1e-9);
  for (std::size_t k = 0; k < after.keys.size(); ++k) {
    EXPECT_EQ(after.keys[k].angles, before.keys[k].angles) << k;
    if (k != 3) {
      EXPECT_EQ(after.keys[k].time, before.keys[k].time) << k;
    }
  }
  EXPECT_EQ(a.app.editor.selected_key(), 3u);
  // The diamond is drawn where the key went, and no longer where it was.
  const Image moved = a.picture("key_moved");
  const MousePoint to = a.centre("key:3:l_hip_pitch");
  EXPECT_NEAR(to.x - from.x, (after.keys[3].time - before.keys[3].time) * px_per_s, 0.5);
  EXPECT_TRUE(orange(diamond_pixel(moved, to)));
  EXPECT_FALSE(orange(diamond_pixel(moved, from)));

  ASSERT_EQ(a.run("undo\nframes 1\n"), 0);
  EXPECT_EQ(a.app.editor.motion(), before);  // the drag was one edit
}

// Keys are targets wherever they are on screen, in every visible row: the last key too, and
// a drag to the left.
TEST(GuiMouse, AnyKeyOnScreenIsATarget) {
  App a;
  ASSERT_EQ(a.run("frames 2\n"), 0);
  const Motion& m = a.app.editor.motion();
  const std::size_t last = m.keys.size() - 1;
  for (const char* row : {"neck_yaw", "l_hip_pitch", "r_hip_yaw"})
    for (std::size_t k = 0; k < m.keys.size(); ++k) {
      const std::string name = "key:" + std::to_string(k) + ":" + row;
      EXPECT_EQ(a.app.frame_info.widgets.count(name), 1u) << name;
    }
  const double t = m.keys[last].time;
  const double px_per_s = pixels_per_second(a, last - 1, last, "r_hip_yaw");
  ASSERT_EQ(a.run("mouse drag key:" + std::to_string(last) +
                  ":r_hip_yaw key:" + std::to_string(last) + ":r_hip_yaw-12,3\n"),
            0);
  EXPECT_NEAR(a.app.editor.motion().keys[last].time, t - 12 / px_per_s, 1 / px_per_s + 0.005);
}

// Ctrl held with a click adds the key to the selection, and is let go after the gesture (rows
// low in the sheet, r_hip_roll and below, are scrolled out of view at 1280x800).
TEST(GuiMouse, ACtrlClickAddsAKeyToTheSelection) {
  App a;
  const Motion before = a.app.editor.motion();
  ASSERT_EQ(a.run("mouse click key:2:l_knee_pitch\nmouse click key:5:r_hip_yaw ctrl\n"), 0);
  EXPECT_EQ(a.app.editor.selected_keys(), (std::set<std::size_t>{2, 5}));
  EXPECT_EQ(a.app.editor.selected_key(), 5u);
  EXPECT_EQ(a.app.editor.selected_joint(), static_cast<int>(a.joint("r_hip_yaw")));
  EXPECT_FALSE(ImGui::GetIO().KeyCtrl);
  ASSERT_EQ(a.run("mouse click key:7:r_hip_yaw\n"), 0);
  EXPECT_EQ(a.app.editor.selected_keys(), (std::set<std::size_t>{7}));
  EXPECT_EQ(a.app.editor.motion(), before);  // clicks select, they move nothing
}

TEST(GuiMouse, ABoxDraggedInTheDopeSheetSelectsTheKeysInsideIt) {
  App a;
  ASSERT_EQ(a.run("frames 2\n"), 0);
  // From half-way between keys 1 and 2 to half-way between keys 4 and 5, down a few rows.
  const double gap = a.centre("key:2:l_hip_pitch").x - a.centre("key:1:l_hip_pitch").x;
  const std::string half = str(std::round(gap / 2));
  const float x0 = a.centre("key:1:l_hip_pitch").x + static_cast<float>(std::round(gap / 2));
  const float x1 = a.centre("key:4:r_hip_yaw").x + static_cast<float>(std::round(gap / 2));
  std::set<std::size_t> inside;
  for (std::size_t k = 0; k < a.app.editor.motion().keys.size(); ++k) {
    const float x = a.centre("key:" + std::to_string(k) + ":l_hip_pitch").x;
    if (x >= x0 && x <= x1) inside.insert(k);
  }
  ASSERT_EQ(inside, (std::set<std::size_t>{2, 3, 4}));
  ASSERT_EQ(a.run("mouse drag key:1:l_hip_pitch+" + half + ",0 key:4:r_hip_yaw+" + half +
                  ",4\nframes 1\n"),
            0);
  EXPECT_EQ(a.app.editor.selected_keys(), inside);
  EXPECT_EQ(a.app.editor.selected_key(), 2u);  // the first becomes primary
  // Drawn so: the primary key orange, the others of the box light yellow, the rest grey.
  const Image im = a.picture("box");
  const auto at = [&](std::size_t k) {
    return diamond_pixel(im, a.centre("key:" + std::to_string(k) + ":l_hip_pitch"));
  };
  EXPECT_TRUE(orange(at(2)));
  for (std::size_t k : {3, 4}) {
    const auto p = at(k);  // IM_COL32(255, 220, 110)
    EXPECT_TRUE(p[0] > 230 && p[1] > 200 && p[2] > 80 && p[2] < 140) << k;
  }
  for (std::size_t k : {1, 5}) {
    const auto p = at(k);  // IM_COL32(200, 200, 210)
    EXPECT_TRUE(std::abs(p[0] - p[2]) < 20 && p[0] > 170) << k;
  }
}

// Where ImGui's slider puts a value for a pointer at x: the grab's centre travels the frame
// less its padding (2 px a side) and the grab (style.GrabMinSize).
double slider_value(const PanelRect& r, float x, double lo, double hi) {
  const float grab = ImGui::GetStyle().GrabMinSize;
  const double t = std::clamp((x - (r.x + 2 + grab / 2)) / (r.w - 4 - grab), 0.0f, 1.0f);
  return lo + t * (hi - lo);
}

TEST(GuiMouse, DraggingAPoseSliderSetsTheKeysAngleClampedToTheJointsLimitOneUndoEach) {
  App a;
  ASSERT_EQ(a.run("select l_knee_pitch 3\nframes 2\n"), 0);
  const Motion start = a.app.editor.motion();
  const double original = a.angle_deg(3, "l_knee_pitch");
  const JointLimit limit = a.app.editor.limits()[a.joint("l_knee_pitch")];
  const double lo = radians_to_degrees(limit.lower), hi = radians_to_degrees(limit.upper);
  const PanelRect slider = a.widget("slider:l_knee_pitch");
  const Image before = a.picture("slider_before");

  ASSERT_EQ(a.run("mouse drag slider:l_knee_pitch slider:l_knee_pitch@0.25\nframes 1\n"), 0);
  const double quarter = a.angle_deg(3, "l_knee_pitch");
  const double want = slider_value(slider, slider.x + 0.25f * slider.w, lo, hi);
  const double one_pixel = (hi - lo) / (slider.w - 4 - ImGui::GetStyle().GrabMinSize);
  EXPECT_NEAR(quarter, want, one_pixel + 0.05);  // and rounded to the slider's 0.1 deg
  EXPECT_GT(std::abs(quarter - original), 10);
  // The viewport shows the key's pose at the playhead: the knee moved there.
  const Image bent = a.picture("slider_quarter");
  EXPECT_GT(differing_pixels(before, bent, a.app.frame_info.viewport), 500u);

  // Past the slider's end: the joint's upper limit, not beyond.
  ASSERT_EQ(a.run("mouse drag slider:l_knee_pitch slider:l_knee_pitch@1.5\nframes 1\n"), 0);
  EXPECT_NEAR(a.angle_deg(3, "l_knee_pitch"), hi, 1e-4);
  a.picture("slider_limit");
  // The other joints and keys are as they were.
  for (std::size_t k = 0; k < start.keys.size(); ++k)
    for (std::size_t j = 0; j < start.joints.size(); ++j)
      if (k != 3 || j != a.joint("l_knee_pitch")) {
        EXPECT_EQ(a.app.editor.motion().keys[k].angles[j], start.keys[k].angles[j]) << k << j;
      }

  // Each drag was one edit, whatever frames it took.
  ASSERT_EQ(a.run("undo\n"), 0);
  EXPECT_DOUBLE_EQ(a.angle_deg(3, "l_knee_pitch"), quarter);
  ASSERT_EQ(a.run("undo\n"), 0);
  EXPECT_DOUBLE_EQ(a.angle_deg(3, "l_knee_pitch"), original);
  EXPECT_EQ(a.run("undo\n"), 1);  // nothing more to undo
}

TEST(GuiMouse, DraggingInTheViewportOrbitsTheCameraAndTheWheelZooms) {
  App a;
  ASSERT_EQ(a.run("frames 2\n"), 0);
  const OrbitCamera start = a.app.viewport.camera;
  const Image first = a.picture("camera_before");

  ASSERT_EQ(a.run("mouse drag viewport viewport+60,20\nframes 1\n"), 0);
  const OrbitCamera& c = a.app.viewport.camera;
  // 0.4 degrees a pixel (viewport_panel.cpp): left 60 px turns the yaw by -24, down 20 the
  // pitch by +8.
  EXPECT_NEAR(c.yaw_deg, start.yaw_deg - 24, 1e-4);
  EXPECT_NEAR(c.pitch_deg, std::clamp(start.pitch_deg + 8, -85.0, 85.0), 1e-4);
  EXPECT_DOUBLE_EQ(c.distance, start.distance);
  const Image orbited = a.picture("camera_orbited");
  EXPECT_GT(differing_pixels(first, orbited, a.app.frame_info.viewport), 5000u);

  ASSERT_EQ(a.run("mouse wheel viewport 2\nframes 1\n"), 0);
  EXPECT_NEAR(a.app.viewport.camera.distance, start.distance * std::pow(0.88, 2), 1e-9);
  const Image closer = a.picture("camera_closer");
  EXPECT_GT(differing_pixels(orbited, closer, a.app.frame_info.viewport), 5000u);
  ASSERT_EQ(a.run("mouse wheel viewport@0.2,0.8 -3\nframes 1\n"), 0);
  EXPECT_NEAR(a.app.viewport.camera.distance, start.distance * std::pow(0.88, -1), 1e-9);
  EXPECT_EQ(a.app.viewport.camera.yaw_deg, c.yaw_deg);  // the wheel does not turn it

  // The right button pans: the target moves and the camera stops following the robot.
  const Eigen::Vector3d target = a.app.viewport.camera.target;
  ASSERT_EQ(a.run("mouse drag viewport viewport+40,0 right\nframes 1\n"), 0);
  EXPECT_GT((a.app.viewport.camera.target - target).norm(), 0.01);
  EXPECT_FALSE(a.app.viewport.follow);
}

TEST(GuiMouse, ClickingAGraphNodeSelectsItAndTheNodePanelShowsIt) {
  App a;
  ASSERT_EQ(a.run("record 2\nwait\nframes 1\n"), 0);
  ASSERT_GT(a.app.frame_info.nodes.size(), 10u);
  const Image before = a.picture("graph_before");
  // A node on the canvas away from its neighbours' circles, half-way through the recording.
  const std::vector<DrawnNode>& nodes = a.app.frame_info.nodes;
  std::optional<DrawnNode> pick;
  for (const DrawnNode& n : nodes) {
    bool alone = n.radius >= 3;
    for (const DrawnNode& o : nodes)
      if (o.id != n.id && std::hypot(o.x - n.x, o.y - n.y) < o.radius + n.radius + 2) alone = false;
    const std::size_t middle = nodes.size() / 2;
    const auto off_middle = [&](NodeId id) { return id > middle ? id - middle : middle - id; };
    if (alone && (!pick || off_middle(n.id) < off_middle(pick->id))) pick = n;
  }
  ASSERT_TRUE(pick);
  ASSERT_GT(pick->id, 0u);
  ASSERT_EQ(a.run("mouse click node:" + std::to_string(pick->id) + "\nframes 1\n"), 0);
  EXPECT_EQ(a.app.graph_view.selected, pick->id);
  EXPECT_EQ(a.app.viewport.source, ViewportSource::GraphNode);
  const Image selected = a.picture("graph_node");
  // The blue ring around it (graph_panel.cpp), and the node panel filled in.
  // (Looked for 2 to 7 px outside the node's circle: the ring's width is the panel's choice.)
  bool ring_found = false;
  for (int dx = 2; dx <= 7 && !ring_found; ++dx) {
    const auto ring =
        test::pixel(selected, pick->x + pick->radius + static_cast<float>(dx), pick->y);
    ring_found = ring[2] > 200 && ring[0] < 90;
  }
  EXPECT_TRUE(ring_found);
  EXPECT_GT(differing_pixels(before, selected, a.widget("node")), 300u);

  // A click on empty paper deselects.
  ASSERT_EQ(a.run("mouse click graph@0.01,0.99\nframes 1\n"), 0);
  EXPECT_FALSE(a.app.graph_view.selected);
}

TEST(GuiMouse, TheOpenDialogBrowsesAndOpensByTheMouse) {
  TempDir dir("gui_mouse_dialog");
  const std::filesystem::path sub = dir.path() / "sub";
  std::filesystem::create_directories(sub / "deeper");
  std::filesystem::copy_file(test::HeadlessApp::source_file("assets/motions/crawl.json"),
                             sub / "walk.json");
  std::filesystem::copy_file(test::HeadlessApp::source_file("assets/motions/sit_down.json"),
                             sub / "amble.json");
  App a;
  ASSERT_EQ(a.run("menu open\nframes 2\nkey ctrl+a\ntype " + dir.path().string() +
                  "\nkey enter\nframes 2\n"),
            0);
  ASSERT_EQ(a.app.frame_info.dialog_folder, dir.path().string());
  // Double-click a folder: the dialog goes into it.
  ASSERT_EQ(a.run("mouse double dialog_entry:[sub]\nframes 2\n"), 0);
  EXPECT_EQ(a.app.frame_info.dialog_folder, sub.string());
  EXPECT_EQ(a.app.frame_info.dialog_entries,
            (std::vector<std::string>{"..", "[deeper]", "amble.json", "walk.json"}));
  // One click selects an entry; nothing opens.
  ASSERT_EQ(a.run("mouse click dialog_entry:walk.json\nframes 2\n"), 0);
  EXPECT_EQ(a.app.frame_info.dialog_selected, "walk.json");
  EXPECT_EQ(a.app.frame_info.modal, "Open file");
  EXPECT_EQ(a.app.editor.document().title(), "crawl.json");
  a.picture("dialog_selected");
  // A double-click on a file opens it (after a pause: two clicks at one place within 0.3 s
  // are a double-click already).
  ASSERT_EQ(a.run("frames 30\nmouse double dialog_entry:amble.json\nframes 2\n"), 0);
  EXPECT_EQ(a.app.editor.document().path(), (sub / "amble.json").string());
  EXPECT_EQ(a.app.editor.motion(),
            load_motion((sub / "amble.json").string(), a.app.editor.limits()));
  EXPECT_NE(a.app.editor.motion(),
            load_motion((sub / "walk.json").string(), a.app.editor.limits()));
  EXPECT_TRUE(a.app.frame_info.modal.empty()) << a.app.frame_info.modal;
  a.picture("dialog_opened");
}

TEST(GuiMouse, ADialogsButtonIsClickedByTheMouse) {
  App a;
  ASSERT_EQ(a.run("menu open\nframes 2\n"), 0);
  ASSERT_EQ(a.app.frame_info.modal, "Open file");
  ASSERT_EQ(a.run("mouse click \"button:Cancel\"\nframes 1\n"), 0);
  EXPECT_TRUE(a.app.frame_info.modal.empty()) << a.app.frame_info.modal;
}

// A target not on screen fails the action (script:line: reason, naming some that are); the
// script goes on.
TEST(GuiMouse, AnUnknownTargetFailsAndTheScriptGoesOn) {
  App a;
  testing::internal::CaptureStderr();
  EXPECT_EQ(a.run("frames 1\nmouse click key:3:no_such_joint\nselect l_hip_pitch 2\n"), 1);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("mouse.txt:2: mouse: no 'key:3:no_such_joint' on screen; there are key:"),
            std::string::npos)
      << err;
  EXPECT_EQ(a.app.editor.selected_key(), 2u);
}

// The gestures, frame by frame: a click moves, presses and releases; a drag presses, moves in
// kMouseMoveFrames steps and releases at the end; the wheel turns for one frame.
TEST(MouseGesture, PlansTheFramesARealMouseWouldGive) {
  MouseAction click;
  click.verb = MouseVerb::Click;
  click.button = MouseButton::Right;
  click.ctrl = true;
  const std::vector<MouseState> c = plan_mouse_frames(click, {{10, 20}}, MouseState{});
  ASSERT_EQ(c.size(), 3u);
  EXPECT_TRUE(c[0].active && c[0].on_screen);
  EXPECT_FALSE(c[0].down[1]);
  EXPECT_TRUE(c[1].down[1]);
  EXPECT_FALSE(c[1].down[0]);
  EXPECT_FALSE(c[2].down[1]);
  for (const MouseState& s : c) {
    EXPECT_EQ(s.at.x, 10);
    EXPECT_EQ(s.at.y, 20);
    EXPECT_TRUE(s.ctrl);
  }

  MouseAction drag;
  drag.verb = MouseVerb::Drag;
  const std::vector<MouseState> d = plan_mouse_frames(drag, {{0, 0}, {80, -16}}, c.back());
  ASSERT_EQ(d.size(), 3u + kMouseMoveFrames);
  EXPECT_TRUE(d[1].down[0]);
  EXPECT_EQ(d[1].at.x, 0);
  EXPECT_FALSE(d[1].ctrl);
  for (int i = 1; i <= kMouseMoveFrames; ++i) {
    EXPECT_TRUE(d[1 + i].down[0]);
    EXPECT_FLOAT_EQ(d[1 + i].at.x, 80.0f * i / kMouseMoveFrames);
  }
  EXPECT_FALSE(d.back().down[0]);
  EXPECT_EQ(d.back().at.x, 80);
  EXPECT_EQ(d.back().at.y, -16);

  MouseAction wheel;
  wheel.verb = MouseVerb::Wheel;
  wheel.steps = -2;
  const std::vector<MouseState> w = plan_mouse_frames(wheel, {{5, 5}}, d.back());
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].wheel, 0);
  EXPECT_EQ(w[1].wheel, -2);

  MouseAction move;  // from off the window: one frame; from on it: in steps
  EXPECT_EQ(plan_mouse_frames(move, {{1, 1}}, MouseState{}).size(), 1u);
  EXPECT_EQ(plan_mouse_frames(move, {{1, 1}}, w.back()).size(),
            static_cast<std::size_t>(kMouseMoveFrames));
  MouseAction leave;
  leave.verb = MouseVerb::Leave;
  EXPECT_FALSE(plan_mouse_frames(leave, {}, w.back()).at(0).on_screen);
}

TEST(MouseGesture, FindsATargetsPointInTheFrame) {
  FrameInfo f;
  f.widgets["viewport"] = {100, 50, 400, 200};
  f.graph = {600, 50, 300, 300};
  f.nodes.push_back({7, 700, 100, 5, NodeState::Recorded, 0, 0, false});
  f.nodes.push_back({8, 950, 100, 5, NodeState::Recorded, 0, 0, false});  // off the canvas
  const auto at = [&](const std::string& t) { return find_mouse_target(parse_mouse_target(t), f); };
  EXPECT_EQ(at("viewport").x, 300);
  EXPECT_EQ(at("viewport").y, 150);
  EXPECT_EQ(at("viewport@0.25,1").x, 200);
  EXPECT_EQ(at("viewport@0.25,1").y, 250);
  EXPECT_EQ(at("viewport@0").y, 150);  // FY defaults to the middle
  EXPECT_EQ(at("viewport+40,-20").x, 340);
  EXPECT_EQ(at("viewport+40,-20").y, 130);
  EXPECT_EQ(at("viewport@1,0-10,5").x, 490);
  EXPECT_EQ(at("node:7").x, 700);
  EXPECT_EQ(at("node:7@1,0.5").x, 705);
  try {
    at("node:8");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "no 'node:8' on screen; there are node:7");
  }
  EXPECT_THROW(at("viewpor"), std::invalid_argument);
  EXPECT_THROW(find_mouse_target(parse_mouse_target("viewport"), FrameInfo{}),
               std::invalid_argument);
}

// Issue 15 item 2: a press on a key of a selection drags the whole selection, one undo step.
TEST(GuiMouse, DraggingAKeyOfASelectionMovesEveryKeyOfIt) {
  App a;
  ASSERT_EQ(a.run("mouse click key:2:l_hip_pitch\nmouse click key:3:l_hip_pitch ctrl\n"
                  "mouse click key:4:l_hip_pitch ctrl\nframes 1\n"),
            0);
  ASSERT_EQ(a.app.editor.selected_keys(), (std::set<std::size_t>{2, 3, 4}));
  const Motion before = a.app.editor.motion();
  const double px_per_s = pixels_per_second(a, 3, 4, "l_hip_pitch");
  ASSERT_EQ(a.run("mouse drag key:3:l_hip_pitch key:3:l_hip_pitch+10,0\nframes 1\n"), 0);
  const Motion& after = a.app.editor.motion();
  const double shift = after.keys[3].time - before.keys[3].time;
  EXPECT_NEAR(shift, 10 / px_per_s, 1 / px_per_s + 0.005);
  EXPECT_GT(shift, 0);
  for (std::size_t k = 0; k < after.keys.size(); ++k) {
    const bool moved = k >= 2 && k <= 4;
    EXPECT_NEAR(after.keys[k].time, before.keys[k].time + (moved ? shift : 0.0), 1e-12) << k;
    EXPECT_EQ(after.keys[k].angles, before.keys[k].angles) << k;
  }
  EXPECT_EQ(a.app.editor.selected_keys(), (std::set<std::size_t>{2, 3, 4}));  // still selected
  ASSERT_EQ(a.run("undo\nframes 1\n"), 0);
  EXPECT_EQ(a.app.editor.motion(), before);
  // A click on a key of the selection, without a drag, selects that key alone.
  ASSERT_EQ(a.run("mouse click key:2:l_hip_pitch\nmouse click key:3:l_hip_pitch ctrl\n"
                  "mouse click key:3:l_hip_pitch\n"),
            0);
  EXPECT_EQ(a.app.editor.selected_keys(), (std::set<std::size_t>{3}));
}

// Issue 15 item 2: Alt+double-click in a joint's row inserts a key for that joint only.
TEST(GuiMouse, AltDoubleClickInARowInsertsAKeyForThatJointOnly) {
  App a;
  ASSERT_EQ(a.run("frames 2\n"), 0);
  const Motion before = a.app.editor.motion();
  const float x2 = a.centre("key:2:l_knee_pitch").x, x3 = a.centre("key:3:l_knee_pitch").x;
  const std::string between = "key:2:l_knee_pitch+" + str(std::round((x3 - x2) / 2)) + ",0";
  ASSERT_EQ(a.run("mouse double " + between + " alt\nframes 2\n"), 0);
  const Motion& after = a.app.editor.motion();
  ASSERT_EQ(after.keys.size(), before.keys.size() + 1);
  const Key& inserted = after.keys[3];
  EXPECT_EQ(inserted.set_count(after.joints.size()), 1u);
  EXPECT_TRUE(inserted.sets(a.joint("l_knee_pitch")));
  // It is drawn in the knee's row only.
  EXPECT_EQ(a.app.frame_info.widgets.count("key:3:l_knee_pitch"), 1u);
  EXPECT_EQ(a.app.frame_info.widgets.count("key:3:l_hip_pitch"), 0u);
}

// Issue 15 item 3: the curve editor's point, dragged up, raises that key's angle; dragged
// across, it moves the key in time; one undo step each.
TEST(GuiMouse, DraggingACurvePointChangesTheKeysAngleAndTime) {
  App a;
  ASSERT_EQ(a.run("select l_knee_pitch 3\nview curves\nframes 2\n"), 0);
  ASSERT_EQ(a.app.frame_info.widgets.count("curves"), 1u) << "the curve editor is not shown";
  const Motion before = a.app.editor.motion();
  const std::size_t knee = a.joint("l_knee_pitch");
  const MousePoint p3 = a.centre("curve_point:3:l_knee_pitch");
  const MousePoint p4 = a.centre("curve_point:4:l_knee_pitch");
  // Degrees per pixel up, from two points of the curve.
  const double deg_per_px =
      (a.angle_deg(4, "l_knee_pitch") - a.angle_deg(3, "l_knee_pitch")) / (p3.y - p4.y);
  const Image still = a.picture("curve_before");
  ASSERT_EQ(a.run("mouse drag curve_point:3:l_knee_pitch curve_point:3:l_knee_pitch+0,-20\n"
                  "frames 1\n"),
            0);
  const double raised_by =
      a.angle_deg(3, "l_knee_pitch") - radians_to_degrees(before.keys[3].angles[knee]);
  EXPECT_NEAR(raised_by, 20 * deg_per_px, std::abs(deg_per_px) + 1e-6);
  EXPECT_GT(raised_by, 0);
  EXPECT_EQ(a.app.editor.motion().keys[3].time, before.keys[3].time);  // straight up: same time
  EXPECT_EQ(a.app.editor.document().history().undo_label(), "Move key point");
  const Image raised = a.picture("curve_raised");
  EXPECT_GT(differing_pixels(still, raised, a.widget("curves")), 50u);
  ASSERT_EQ(a.run("undo\nframes 1\n"), 0);
  EXPECT_EQ(a.app.editor.motion(), before);
  // Across: the time moves, snapped to 10 ms.
  ASSERT_EQ(a.run("mouse drag curve_point:3:l_knee_pitch curve_point:3:l_knee_pitch+15,0\n"
                  "frames 1\n"),
            0);
  EXPECT_GT(a.app.editor.motion().keys[3].time, before.keys[3].time);
  EXPECT_NEAR(a.app.editor.motion().keys[3].time * 100,
              std::round(a.app.editor.motion().keys[3].time * 100), 1e-9);
}

}  // namespace
}  // namespace sg
