// Runs a headless UI script (ui_script.h) against the app between frames: the actions call the
// same GuiApp functions the mouse and keyboard do. Before each frame, actions run until one
// needs frames drawn (`frames N`, a screenshot, the frame after a `wait`); after each frame,
// a screenshot that was due is read back and written.
//
// The script's mouse (`mouse`, mouse_gesture.h) is held here: a gesture draws two frames, finds
// its targets in the second, then plays its frames one by one; mouse() is what the frame loop
// writes into ImGui's input after the platform's (ImGuiSession::begin_frame).
//
// A failing action (a bad file, an unknown joint, nothing to undo) is reported as
// `script:line: reason` on stderr and in the UI, and the script goes on, so its later
// screenshots show what the user would see; failures() makes the exit code 2.
#pragma once

#include <chrono>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/gui_app.h"
#include "app/gui/key_chord.h"
#include "app/gui/mouse_gesture.h"
#include "app/gui/ui_script.h"

namespace sg {

class ScriptRunner {
 public:
  // frame_info: also write "<shot>.json" (frame_info.h) beside each screenshot.
  ScriptRunner(std::vector<UiAction> actions, std::string script_label, bool frame_info);

  void before_frame(GuiApp& app);
  void after_frame(GuiApp& app, GlContext& context);
  // Appends a screenshot after the script (the command line's --screenshot).
  void add_final_screenshot(const std::string& path);
  bool done() const;
  int failures() const { return failures_; }
  // The script's mouse in the next frame (inactive until the script first uses it).
  const MouseState& mouse() const { return mouse_; }

 private:
  void run(GuiApp& app, const UiAction& action);
  void fail(GuiApp& app, const UiAction& action, const std::string& reason);
  static void choose_file_menu_item(GuiApp& app, const std::string& item);
  void start_gesture(GuiApp& app, const UiAction& action);
  void next_mouse_frame();

  std::vector<UiAction> actions_;
  std::string label_;
  bool frame_info_;
  std::size_t next_ = 0;
  int frames_left_ = 0;  // frames to draw before the next action
  std::string shot_;     // screenshot due when frames_left_ reaches 0
  bool wait_for_layout_ = false;
  // `sleep`: idle frames until then (real time, so wall-clock timers such as autosave run).
  std::optional<std::chrono::steady_clock::time_point> sleep_until_;
  std::optional<KeyChord> held_key_;  // `key`: pressed for one frame, released for the next
  std::optional<std::size_t> click_;  // `click`: the action, checked after its frame
  MouseState mouse_;
  std::optional<std::size_t> gesture_;   // `mouse`: the action, begun after its first frames
  std::deque<MouseState> mouse_frames_;  // the gesture's frames still to draw
  int failures_ = 0;
};

// Frames drawn before a screenshot is taken: the first lays windows out (ImGui sizes
// auto-resizing windows a frame late), the second is the picture.
inline constexpr int kScreenshotFrames = 2;

}  // namespace sg
