// The script's mouse (mouse_action.h) played through Dear ImGui 1.86's legacy mouse input, as
// a real mouse: a gesture becomes one MouseState per frame (plan_mouse_frames), each written
// into io.MousePos, io.MouseDown[], io.MouseWheel/MouseWheelH and the modifier keys after the
// platform's new frame (apply_mouse_state, hold_mouse_modifiers: mouse_press.cpp), so the panels'
// own code — hover, IsItemClicked, drags, sliders, InvisibleButton canvases — sees what it would
// see from a person. Targets are found in FrameInfo::widgets, the places the panels named as they
// drew the last frame (find_mouse_target).
#pragma once

#include <array>
#include <vector>

#include "app/gui/frame_info.h"
#include "app/gui/mouse_action.h"

namespace sg {

struct MousePoint {
  float x = 0, y = 0;  // pixels of the frame
};

// What the script's mouse holds in one frame.
struct MouseState {
  // The script has used the mouse: from then on its state replaces the platform's (in a
  // scripted window too, so a person's pointer cannot disturb the script).
  bool active = false;
  bool on_screen = false;  // false: off the window (`mouse leave`), nothing hovered
  MousePoint at;
  std::array<bool, 3> down{};                     // by MouseButton: left, right, middle
  float wheel = 0, wheel_h = 0;                   // notches in this frame only
  bool ctrl = false, shift = false, alt = false;  // held during the gesture's frames
};

// Frames a move or a drag takes from one point to the next: enough for ImGui's drag threshold
// (6 px) to be passed in steps as a hand passes it, and for a drag to be seen frame by frame.
inline constexpr int kMouseMoveFrames = 8;

// The point of a target in the frame: the widget's rectangle at (fx, fy) of its size, moved by
// (dx, dy). Widgets are the frame's `widgets` and its graph nodes (`node:ID`, their circles'
// bounding squares, on the canvas only). Throws std::invalid_argument when no such target is
// on screen, naming a few that are.
MousePoint find_mouse_target(const MouseTarget& target, const FrameInfo& frame);

// The frames of a gesture from the state `now`, one MouseState each; `points` are its targets'
// (find_mouse_target). A click is a move there, a press and a release; a double click two
// clicks; a drag a press at the first point, kMouseMoveFrames moves to the second with the
// button held and the release there; a wheel a move there and one frame of notches.
std::vector<MouseState> plan_mouse_frames(const MouseAction& action,
                                          const std::vector<MousePoint>& points,
                                          const MouseState& now);

// Writes the pointer and the buttons into ImGui's io after the platform's new frame (which
// writes its own there), before ImGui::NewFrame; an inactive state leaves the platform's alone.
void apply_mouse_state(const MouseState& state);
// Writes the state's modifiers into io.KeyCtrl/KeyShift/KeyAlt: between frames, when a gesture
// that holds them starts and when it ends.
void hold_mouse_modifiers(const MouseState& state);

}  // namespace sg
