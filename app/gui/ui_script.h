// The headless UI script (`sensegraph gui --headless --script S`): one action per line, the
// same actions a user performs with the mouse and keyboard, so CI can drive the real UI and
// look at its screenshots. Format (docs/gui_script.md):
//
//   # comment; blank lines are ignored
//   load PATH                     open a motion (or a graph: *.graph.json / a graph file)
//   select JOINT KEY              select key KEY (0-based) of joint JOINT in the dope sheet
//   set JOINT DEGREES             set the selected key's value of JOINT (an undoable edit)
//   insert TIME                   insert a key at TIME seconds (the pose sampled there)
//   delete                        delete the selected key
//   undo | redo
//   save [PATH]                   save the motion (atomically); without PATH over its file
//   condition SPEC                the experiment panel's condition (flat, friction=0.1, ...)
//   play SECONDS                  play the motion open-loop for SECONDS of simulated time
//   record RUNS                   record a graph from RUNS open-loop executions
//   replay SECONDS                replay the current graph under the condition
//   wait                          let the simulation thread finish what it is doing
//   frames N                      render N frames
//   sleep SECONDS                 stay idle for SECONDS of real time, frames still drawn
//   view viewport|graph|both      which panels the screenshot emphasises
//   view curves|keys              the dope sheet's tab: the curve editor or the keys
//   screenshot PATH               write the current frame as PNG
//   recover                       accept the offer to recover an autosave (after `load`)
//   node ID                       click graph node ID in the graph view (inspect its posture)
//   key CHORD                     press a key for one frame (ctrl+z, space, right; key_chord.h)
//   type TEXT                     type TEXT (the rest of the line) into the focused text field
//   menu ITEM                     choose File > ITEM: new, open, save, save_as, save_graph, quit
//   click LABEL                   press the button LABEL (the rest of the line) of the dialog
//                                 on screen ("Save and quit", "Cancel", "OK")
//   mouse GESTURE ...             the mouse through Dear ImGui's input: move, click, double,
//                                 drag, down, up, wheel, hwheel, leave at targets such as
//                                 viewport@0.5,0.5 or key:3:l_hip_pitch (mouse_action.h)
//   keyfromsim                    the simulated posture as the key at the playhead
//   search TEXT                   the graph view's search: a node id or a time (t=0.8, 0.8s)
//   filter weight|share MIN       hide edges lighter than MIN (a weight, or a share in %)
//   route                         highlight the heaviest route from the selected node
//   play_route                    play that route in the viewport
//   tooltip ID                    the tooltip of node ID (its posture), as under the mouse
//
// Parsing checks every line before anything runs, so a bad script fails with
// `file:line: reason` and does nothing.
#pragma once

#include <string>
#include <vector>

#include "app/gui/mouse_action.h"

namespace sg {

enum class UiActionKind {
  Load,
  Select,
  Set,
  Insert,
  Delete,
  Undo,
  Redo,
  Save,
  Condition,
  Play,
  Record,
  Replay,
  Wait,
  Frames,
  Sleep,
  View,
  Screenshot,
  Recover,
  Node,
  Key,
  Type,
  Menu,
  Click,
  Mouse,
  KeyFromSim,
  // The graph view's tools (graph_panel.cpp).
  Search,
  Filter,
  Route,
  PlayRoute,
  Tooltip,
};

struct UiAction {
  UiActionKind kind;
  int line = 0;         // 1-based line in the script
  std::string text;     // PATH, JOINT, SPEC, view name, key chord, menu item, TEXT or LABEL
  double number = 0;    // KEY, DEGREES, TIME, SECONDS, RUNS, N, ID
  std::string display;  // the line as written, for logs
  MouseAction mouse;    // `mouse`: the gesture, its targets, button and modifiers
};

// Throws InputError(file_label, line, reason) for an unknown action, a missing or extra
// argument, a malformed or out-of-range number.
std::vector<UiAction> parse_ui_script(const std::string& text, const std::string& file_label);
std::vector<UiAction> load_ui_script(const std::string& path);

const char* ui_action_name(UiActionKind kind);

}  // namespace sg
