// What the panels keep between frames beyond the editor's and the experiment's state: a drag
// under way, a field being typed in, the row last scrolled to. GuiApp holds one of each
// (STYLE.md 10: UI state in the object that owns it, not in file statics), and each belongs
// to the document it was made for: a panel starts its state over when Editor::document_id()
// changes (another file opened or dropped in the middle of a drag).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sg {

// The dope sheet (dope_sheet_panel.cpp).
struct DopeSheetState {
  // Interaction that lasts over several frames: a key moved in time, a box selection.
  enum class Drag { None, Key, Box };
  Drag drag = Drag::None;
  std::size_t key = 0;             // the key under the mouse when the drag began
  double key_time = 0;             // its time then; the others move by as much as it does
  bool whole_selection = false;    // the key was selected: the drag moves every selected key
  float start_x = 0, start_y = 0;  // where the mouse went down, pixels
  int scrolled_to = -1;            // the joint row last scrolled into view
  std::uint64_t document = 0;      // Editor::document_id() this state belongs to
  // Which tab shows: the keys (the dope sheet itself) or the curve editor. `show_tab` asks for
  // one in the next frame (View menu, the script's `view curves|keys`).
  bool curves = false;
  bool show_tab = false;
  // The retime popup (Edit > Retime selected keys, the dope sheet's Retime button).
  bool retime_open = false;
  float retime_factor = 2.0f;
  bool retime_about_playhead = false;  // else about the first selected key
};

// The curve editor (curve_editor_panel.cpp), the dope sheet's second tab: which joints' curves
// it shows besides the selected one, and a key point being dragged.
struct CurveEditorState {
  std::vector<bool> pinned;  // per joint: shown even when another joint is selected
  bool dragging = false;
  std::size_t key = 0, joint = 0;  // the point being dragged
  float start_x = 0, start_y = 0;  // where the mouse went down, pixels
  double key_time = 0;             // the point's time and angle (degrees) then
  double key_degrees = 0;
  std::size_t segment_key = 0;  // the key whose segment the right-click menu changes
  std::uint64_t document = 0;
};

// The pose panel (pose_panel.cpp): values the widgets edit across frames, which are not the
// motion yet while the user drags them.
struct PosePanelState {
  std::vector<float> degrees;
  int active_joint = -1;
  float key_time = 0;
  bool key_time_active = false;
  float period = 1;
  bool period_active = false;
  int scrolled_to = -1;
  std::uint64_t document = 0;
};

// The experiment panel's condition field (experiment_panel.cpp): the text being typed, and the
// condition it was last filled from (a preset button or the script changes the condition).
struct ConditionFieldState {
  std::array<char, 256> text{};
  std::string shown;
};

}  // namespace sg
