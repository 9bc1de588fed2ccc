// The script's `mouse` action (docs/gui_script.md), as parsed: a gesture (move, click, double
// click, drag, press, release, wheel, leave) at one or two targets, with a button and the
// modifier keys held. Parsed and checked when the script is read (mouse_action.cpp, no ImGui:
// the fuzzer links the parser alone); found on screen and played frame by frame by
// mouse_gesture.h.
//
//   mouse move TARGET [MODS]                 mouse click TARGET [BUTTON] [MODS]
//   mouse double TARGET [BUTTON] [MODS]      mouse drag TARGET TARGET2 [BUTTON] [MODS]
//   mouse down TARGET [BUTTON] [MODS]        mouse up [BUTTON]
//   mouse wheel TARGET STEPS [MODS]          mouse hwheel TARGET STEPS [MODS]
//   mouse leave
//
// BUTTON is left (the default), right or middle; MODS any of ctrl, shift, alt. A TARGET is a
// name the frame's panels gave a place (viewport, key:3:l_hip_pitch, slider:l_knee_pitch,
// node:12, dialog_entry:crawl.json, button:OK) followed by an optional point in it,
// `@FX[,FY]` (fractions of its rectangle, the centre by default), and an optional offset in
// pixels, `+DX,DY` or `-DX,DY`: `viewport@0.25,0.5`, `viewport+40,-20`,
// `slider:l_knee_pitch@0.25`, `key:3:l_hip_pitch+20,0`. A target holding spaces is quoted:
// `mouse click "button:Save and quit"`.
#pragma once

#include <string>
#include <vector>

namespace sg {

enum class MouseVerb { Move, Click, Double, Drag, Down, Up, Wheel, HWheel, Leave };

// ImGuiMouseButton's numbering: left 0, right 1, middle 2.
enum class MouseButton { Left = 0, Right = 1, Middle = 2 };

struct MouseTarget {
  std::string name;           // what a panel registered, or node:ID
  double fx = 0.5, fy = 0.5;  // the point in its rectangle, as fractions of its size
  double dx = 0, dy = 0;      // then moved by these pixels
  std::string text;           // as written, for messages
};

struct MouseAction {
  MouseVerb verb = MouseVerb::Move;
  std::vector<MouseTarget> targets;  // none (up, leave), one, or two (drag)
  MouseButton button = MouseButton::Left;
  bool button_given = false;  // `mouse up` without one releases every button held
  bool ctrl = false, shift = false, alt = false;
  double steps = 0;  // wheel, hwheel: notches, positive up (wheel) or right (hwheel)
};

// words: the line's words after `mouse`, a quoted target already one word without its quotes.
// Throws std::invalid_argument with the reason ("drag takes two targets, got one", "unknown
// option 'big'", "'viewport@x' has a bad point: ...").
MouseAction parse_mouse_action(const std::vector<std::string>& words);
MouseTarget parse_mouse_target(const std::string& text);

// The words of a mouse line: split at blanks, "a quoted part" one word. Throws
// std::invalid_argument for an unclosed quote.
std::vector<std::string> split_mouse_words(const std::string& text);

const char* mouse_verb_name(MouseVerb verb);

}  // namespace sg
