// The headless UI script: every action parses to what it says, and every bad line is
// rejected with its line number before anything runs.
#include <gtest/gtest.h>
#include <imgui.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/gui/key_chord.h"
#include "app/gui/mouse_action.h"
#include "app/gui/ui_script.h"
#include "keyframes/io/input_error.h"

namespace sg {
namespace {

TEST(UiScript, ParsesEveryAction) {
  const auto a = parse_ui_script(
      "# edit a key, play, record, replay\n"
      "load assets/motions/crawl.json\n"
      "\n"
      "select l_shoulder_pitch 3   # the fourth key\n"
      "set l_shoulder_pitch -80.5\n"
      "insert 0.25\n"
      "delete\n"
      "undo\n"
      "redo\n"
      "save\n"
      "save /tmp/out.json\n"
      "condition friction=0.1\n"
      "play 2\n"
      "record 5\n"
      "replay 4.5\n"
      "wait\n"
      "frames 3\n"
      "view graph\n"
      "screenshot shot.png\n",
      "s.txt");
  ASSERT_EQ(a.size(), 17u);
  EXPECT_EQ(a[0].kind, UiActionKind::Load);
  EXPECT_EQ(a[0].text, "assets/motions/crawl.json");
  EXPECT_EQ(a[0].line, 2);
  EXPECT_EQ(a[1].kind, UiActionKind::Select);
  EXPECT_EQ(a[1].text, "l_shoulder_pitch");
  EXPECT_EQ(a[1].number, 3);
  EXPECT_EQ(a[1].line, 4);
  EXPECT_EQ(a[2].kind, UiActionKind::Set);
  EXPECT_DOUBLE_EQ(a[2].number, -80.5);
  EXPECT_EQ(a[3].kind, UiActionKind::Insert);
  EXPECT_EQ(a[7].kind, UiActionKind::Save);
  EXPECT_TRUE(a[7].text.empty());
  EXPECT_EQ(a[8].text, "/tmp/out.json");
  EXPECT_EQ(a[9].text, "friction=0.1");
  EXPECT_EQ(a[11].number, 5);
  EXPECT_DOUBLE_EQ(a[12].number, 4.5);
  EXPECT_EQ(a[15].text, "graph");
  EXPECT_EQ(a[16].kind, UiActionKind::Screenshot);
  EXPECT_STREQ(ui_action_name(a[16].kind), "screenshot");
}

void expect_rejected(const std::string& text, int line, const std::string& fragment) {
  try {
    parse_ui_script(text, "bad.txt");
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.txt");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.reason().find(fragment), std::string::npos) << e.what();
  }
}

TEST(UiScript, RejectsBadLinesWithTheirLineNumber) {
  expect_rejected("load a\njump 3\n", 2, "unknown action 'jump'");
  expect_rejected("select knee\n", 1, "takes 2 arguments, got 1");
  expect_rejected("undo now\n", 1, "takes 0 arguments, got 1");
  expect_rejected("play\n", 1, "takes 1 argument, got 0");
  expect_rejected("\n\nplay fast\n", 3, "'fast' is not a number");
  expect_rejected("play 1e999\n", 1, "not a number");
  expect_rejected("play nan\n", 1, "not a number");
  expect_rejected("play -1\n", 1, "outside");
  expect_rejected("record 2.5\n", 1, "not a whole number");
  expect_rejected("record 0\n", 1, "outside");
  expect_rejected("set knee 720\n", 1, "outside");
  expect_rejected("view sideways\n", 1, "not viewport, graph, both, curves or keys");
  expect_rejected("save a b\n", 1, "takes 0 or 1 arguments, got 2");
}

TEST(UiScript, ParsesTheAppsOwnActions) {
  const auto a = parse_ui_script("load crawl.json\nrecover\nnode 12\n", "s.txt");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[1].kind, UiActionKind::Recover);
  EXPECT_STREQ(ui_action_name(a[1].kind), "recover");
  EXPECT_EQ(a[2].kind, UiActionKind::Node);
  EXPECT_EQ(a[2].number, 12);
  expect_rejected("recover now\n", 1, "takes 0 arguments, got 1");
  expect_rejected("node\n", 1, "takes 1 argument, got 0");
  expect_rejected("node 1.5\n", 1, "not a whole number");
  expect_rejected("node -1\n", 1, "outside");
}

TEST(UiScript, ParsesTheGraphViewsTools) {
  const auto a = parse_ui_script(
      "search t = 0.8\nfilter share 25\nfilter weight 3\nroute\nplay_route\ntooltip 5\n", "s.txt");
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(a[0].kind, UiActionKind::Search);
  EXPECT_EQ(a[0].text, "t = 0.8");
  EXPECT_EQ(a[1].kind, UiActionKind::Filter);
  EXPECT_EQ(a[1].text, "share");
  EXPECT_EQ(a[1].number, 25);
  EXPECT_EQ(a[3].kind, UiActionKind::Route);
  EXPECT_STREQ(ui_action_name(a[4].kind), "play_route");
  EXPECT_EQ(a[5].number, 5);
  expect_rejected("filter heavy 3\n", 1, "not weight or share");
  expect_rejected("filter share 120\n", 1, "a percentage");
  expect_rejected("tooltip 1.5\n", 1, "not a whole number");
  expect_rejected("route now\n", 1, "takes 0 arguments, got 1");
}

TEST(UiScript, ParsesTheDialogActions) {
  const auto a = parse_ui_script(
      "menu save_as\ntype /tmp/a b.json\nclick Save  and quit   # the button\nmenu quit\n",
      "s.txt");
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[0].kind, UiActionKind::Menu);
  EXPECT_EQ(a[0].text, "save_as");
  EXPECT_STREQ(ui_action_name(a[0].kind), "menu");
  EXPECT_EQ(a[1].kind, UiActionKind::Type);
  EXPECT_EQ(a[1].text, "/tmp/a b.json");
  EXPECT_STREQ(ui_action_name(a[1].kind), "type");
  EXPECT_EQ(a[2].kind, UiActionKind::Click);
  EXPECT_EQ(a[2].text, "Save and quit");
  EXPECT_STREQ(ui_action_name(a[2].kind), "click");
  EXPECT_EQ(a[3].text, "quit");
  expect_rejected("menu\n", 1, "takes 1 argument, got 0");
  expect_rejected("menu exit\n", 1, "'exit' is not new, open, save, save_as, save_graph or quit");
  expect_rejected("menu save as\n", 1, "takes 1 argument, got 2");
  expect_rejected("click\n", 1, "click takes text, got none");
  expect_rejected("type   # nothing\n", 1, "type takes text, got none");
}

TEST(UiScript, SleepTakesSecondsOfRealTime) {
  const auto a = parse_ui_script("sleep 0.5\nsleep 0\n", "s.txt");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].kind, UiActionKind::Sleep);
  EXPECT_DOUBLE_EQ(a[0].number, 0.5);
  EXPECT_STREQ(ui_action_name(a[0].kind), "sleep");
  expect_rejected("sleep\n", 1, "takes 1 argument, got 0");
  expect_rejected("sleep -1\n", 1, "outside");
  expect_rejected("sleep 3601\n", 1, "outside");
  expect_rejected("sleep soon\n", 1, "not a number");
}

TEST(UiScript, ParsesKeyChords) {
  const auto a =
      parse_ui_script("key ctrl+z\nkey Ctrl+Shift+Z\nkey space\nkey right\nkey h\n", "s.txt");
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0].kind, UiActionKind::Key);
  EXPECT_EQ(a[0].text, "ctrl+z");
  EXPECT_STREQ(ui_action_name(a[0].kind), "key");
  EXPECT_EQ(a[4].line, 5);

  const KeyChord redo = parse_key_chord(a[1].text);
  EXPECT_TRUE(redo.ctrl);
  EXPECT_TRUE(redo.shift);
  EXPECT_FALSE(redo.alt);
  EXPECT_EQ(redo.key, ChordKey::Letter);
  EXPECT_EQ(redo.letter, 'Z');
  EXPECT_EQ(parse_key_chord("h").letter, 'H');
  EXPECT_FALSE(parse_key_chord("h").ctrl);
  EXPECT_EQ(parse_key_chord("space").key, ChordKey::Space);
  EXPECT_EQ(parse_key_chord("left").key, ChordKey::Left);
  const KeyChord alt_delete = parse_key_chord("ALT+Delete");
  EXPECT_TRUE(alt_delete.alt);
  EXPECT_EQ(alt_delete.key, ChordKey::Delete);
}

// The press goes where ImGui looks: io.KeysDown at the io.KeyMap index for the keys ImGui
// names, at the ASCII code for other letters, the modifiers, and a typed character for a plain
// letter (a window system sends one too); the release clears it all.
TEST(UiScript, AKeyChordIsPressedThroughImGuisKeyInput) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Z] = 'Z';
  io.KeyMap[ImGuiKey_Delete] = 300;
  set_key_chord(parse_key_chord("ctrl+shift+z"), true);
  EXPECT_TRUE(io.KeysDown['Z']);
  EXPECT_TRUE(io.KeyCtrl);
  EXPECT_TRUE(io.KeyShift);
  EXPECT_FALSE(io.KeyAlt);
  EXPECT_EQ(io.InputQueueCharacters.Size, 0);  // no character with Ctrl held
  set_key_chord(parse_key_chord("ctrl+shift+z"), false);
  EXPECT_FALSE(io.KeysDown['Z']);
  EXPECT_FALSE(io.KeyCtrl);
  EXPECT_FALSE(io.KeyShift);
  set_key_chord(parse_key_chord("delete"), true);
  EXPECT_TRUE(io.KeysDown[300]);
  set_key_chord(parse_key_chord("delete"), false);
  set_key_chord(parse_key_chord("h"), true);
  EXPECT_TRUE(io.KeysDown['H']);
  ASSERT_EQ(io.InputQueueCharacters.Size, 1);
  EXPECT_EQ(io.InputQueueCharacters[0], 'h');
  set_key_chord(parse_key_chord("h"), false);
  // Without a map entry the press would be lost: it fails instead.
  EXPECT_THROW(set_key_chord(parse_key_chord("home"), true), std::runtime_error);
  ImGui::DestroyContext();
}

TEST(UiScript, RejectsBadKeyChordsBeforeAnythingRuns) {
  expect_rejected("frames 1\nkey ctrl+q+z\n", 2, "key: 'ctrl+q+z' names two keys");
  expect_rejected("key f13\n", 1, "key: unknown key 'f13' (ctrl, shift, alt");
  expect_rejected("key ctrl+\n", 1, "key: 'ctrl+' has an empty part");
  expect_rejected("key +\n", 1, "has an empty part");
  expect_rejected("key ctrl+shift\n", 1, "has modifiers but no key");
  expect_rejected("key ctrl+ctrl+z\n", 1, "names ctrl twice");
  expect_rejected("key\n", 1, "takes 1 argument, got 0");
  expect_rejected("key ctrl z\n", 1, "takes 1 argument, got 2");
  EXPECT_THROW(parse_key_chord(""), std::invalid_argument);
}

TEST(UiScript, ParsesMouseGestures) {
  const auto a = parse_ui_script(
      "mouse move viewport\n"
      "mouse click key:3:l_hip_pitch right ctrl\n"
      "mouse double dialog_entry:crawl.json\n"
      "mouse drag slider:l_knee_pitch@0.5 slider:l_knee_pitch@1.25,0.5 shift\n"
      "mouse down viewport@0.25,0.75+10,-4 middle\n"
      "mouse up\n"
      "mouse up right\n"
      "mouse wheel viewport -2.5   # zoom out\n"
      "mouse hwheel graph 1\n"
      "mouse click \"button:Save and quit\"\n"
      "mouse leave\n",
      "s.txt");
  ASSERT_EQ(a.size(), 11u);
  for (const UiAction& x : a) EXPECT_EQ(x.kind, UiActionKind::Mouse);
  EXPECT_STREQ(ui_action_name(a[0].kind), "mouse");
  EXPECT_EQ(a[0].mouse.verb, MouseVerb::Move);
  EXPECT_EQ(a[0].text, "move");
  ASSERT_EQ(a[0].mouse.targets.size(), 1u);
  EXPECT_EQ(a[0].mouse.targets[0].name, "viewport");
  EXPECT_EQ(a[0].mouse.targets[0].fx, 0.5);
  EXPECT_EQ(a[0].mouse.targets[0].fy, 0.5);
  EXPECT_EQ(a[1].mouse.verb, MouseVerb::Click);
  EXPECT_EQ(a[1].mouse.targets[0].name, "key:3:l_hip_pitch");
  EXPECT_EQ(a[1].mouse.button, MouseButton::Right);
  EXPECT_TRUE(a[1].mouse.ctrl);
  EXPECT_FALSE(a[1].mouse.shift);
  EXPECT_EQ(a[2].mouse.verb, MouseVerb::Double);
  EXPECT_EQ(a[2].mouse.targets[0].name, "dialog_entry:crawl.json");
  EXPECT_EQ(a[2].mouse.button, MouseButton::Left);
  const MouseAction& drag = a[3].mouse;
  EXPECT_EQ(drag.verb, MouseVerb::Drag);
  ASSERT_EQ(drag.targets.size(), 2u);
  EXPECT_EQ(drag.targets[0].name, "slider:l_knee_pitch");
  EXPECT_EQ(drag.targets[0].fx, 0.5);
  EXPECT_EQ(drag.targets[0].fy, 0.5);  // the middle, when only FX is given
  EXPECT_EQ(drag.targets[1].fx, 1.25);
  EXPECT_TRUE(drag.shift);
  const MouseTarget& down = a[4].mouse.targets[0];
  EXPECT_EQ(down.name, "viewport");
  EXPECT_EQ(down.fx, 0.25);
  EXPECT_EQ(down.fy, 0.75);
  EXPECT_EQ(down.dx, 10);
  EXPECT_EQ(down.dy, -4);
  EXPECT_EQ(a[4].mouse.button, MouseButton::Middle);
  EXPECT_EQ(a[5].mouse.verb, MouseVerb::Up);
  EXPECT_FALSE(a[5].mouse.button_given);  // every button
  EXPECT_TRUE(a[6].mouse.button_given);
  EXPECT_EQ(a[6].mouse.button, MouseButton::Right);
  EXPECT_EQ(a[7].mouse.verb, MouseVerb::Wheel);
  EXPECT_EQ(a[7].mouse.steps, -2.5);
  EXPECT_EQ(a[8].mouse.verb, MouseVerb::HWheel);
  EXPECT_EQ(a[9].mouse.targets[0].name, "button:Save and quit");
  EXPECT_EQ(a[10].mouse.verb, MouseVerb::Leave);
  EXPECT_TRUE(a[10].mouse.targets.empty());
}

TEST(UiScript, ReadsATargetsPointAndOffsetFromTheRight) {
  const MouseTarget offset = parse_mouse_target("viewport-40,20");
  EXPECT_EQ(offset.name, "viewport");
  EXPECT_EQ(offset.dx, -40);
  EXPECT_EQ(offset.dy, 20);
  // A name may hold '-' and ',' where they do not end it as an offset.
  EXPECT_EQ(parse_mouse_target("dialog_entry:crawl-2.json").name, "dialog_entry:crawl-2.json");
  EXPECT_EQ(parse_mouse_target("dialog_entry:a,b.json").name, "dialog_entry:a,b.json");
  EXPECT_EQ(parse_mouse_target("key:0:l_hip_pitch+5.5,0").dx, 5.5);
  EXPECT_EQ(parse_mouse_target("node:12@1,0").fy, 0);
  EXPECT_EQ(split_mouse_words(" a \"b c\"  d"), (std::vector<std::string>{"a", "b c", "d"}));
}

TEST(UiScript, RejectsBadMouseLinesBeforeAnythingRuns) {
  expect_rejected("frames 1\nmouse\n", 2, "mouse: takes a gesture: move, click");
  expect_rejected("mouse press viewport\n", 1, "mouse: unknown gesture 'press'");
  expect_rejected("mouse click\n", 1, "mouse: click takes a target, got 0 words");
  expect_rejected("mouse drag viewport\n", 1, "mouse: drag takes two targets, got 1 word");
  expect_rejected("mouse wheel viewport\n", 1, "wheel takes a target and a number of steps");
  expect_rejected("mouse wheel viewport lots\n", 1, "wheel: 'lots' is not a number");
  expect_rejected("mouse wheel viewport 0\n", 1, "is not in [-100, 100] or is 0");
  expect_rejected("mouse wheel viewport 1e3\n", 1, "'1e3' is not a number");
  expect_rejected("mouse click viewport sideways\n", 1,
                  "click: unexpected 'sideways' (left, right, middle, ctrl, shift, alt)");
  expect_rejected("mouse click viewport left right\n", 1, "click: two buttons");
  expect_rejected("mouse click viewport ctrl ctrl\n", 1, "click: ctrl twice");
  expect_rejected("mouse move viewport right\n", 1, "move: unexpected 'right' (ctrl, shift");
  expect_rejected("mouse up viewport\n", 1, "up: unexpected 'viewport' (left, right, middle)");
  expect_rejected("mouse leave now\n", 1, "leave: unexpected 'now'");
  expect_rejected("mouse click viewport@half\n", 1, "'viewport@half' has a bad point '@half'");
  expect_rejected("mouse click viewport@0.5,\n", 1, "has a bad point");
  expect_rejected("mouse click viewport@20\n", 1, "'viewport@20' has a fraction beyond +-10");
  expect_rejected("mouse click viewport+20000,0\n", 1, "has an offset beyond +-10000");
  expect_rejected("mouse click @0.5\n", 1, "'@0.5' names no target");
  expect_rejected("mouse click \"button:OK\n", 1, "mouse: a quote is not closed");
}

TEST(UiScript, AnEmptyScriptIsNoActions) {
  EXPECT_TRUE(parse_ui_script("", "e.txt").empty());
  EXPECT_TRUE(parse_ui_script("# only a comment\n\n   \n", "e.txt").empty());
}

TEST(UiScript, AMissingFileIsAnInputError) {
  EXPECT_THROW(load_ui_script("/nonexistent/script.txt"), InputError);
}

TEST(UiScript, AFolderOrAnOversizedFileIsAnInputError) {
  const std::string dir = ::testing::TempDir();
  EXPECT_THROW(load_ui_script(dir), InputError);
  const std::string huge = dir + "sg_huge_script.txt";
  { std::ofstream(huge) << "frames 1\n"; }
  std::filesystem::resize_file(huge, (std::uintmax_t{1} << 20) + 1);  // sparse
  try {
    load_ui_script(huge);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.reason().rfind("file too large (more than 1 MiB", 0), 0u) << e.what();
  }
  std::filesystem::remove(huge);
}

TEST(UiScript, ABinaryFileIsAnInputError) {
  const std::string path = ::testing::TempDir() + "sg_binary_script.txt";
  std::ofstream(path, std::ios::binary) << std::string("frames 1\n\0\x01", 11);
  try {
    load_ui_script(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.reason(), "not a text file");
  }
  std::filesystem::remove(path);
}

TEST(UiScript, ParsesKeyFromSim) {
  const auto a = parse_ui_script("play 1\nwait\nkeyfromsim   # the posture as a key\n", "s.txt");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[2].kind, UiActionKind::KeyFromSim);
  EXPECT_STREQ(ui_action_name(a[2].kind), "keyfromsim");
  expect_rejected("keyfromsim 3\n", 1, "keyfromsim takes 0 arguments, got 1");
}

}  // namespace
}  // namespace sg
