// Where the app's windows go by default, from the display size: the 3D viewport and the graph
// view side by side on top, the dope sheet and the experiment panel below them, the transport
// along the bottom, the pose panel and the node inspector on the right. The `view` choice of
// the View menu (and of the headless script) gives the whole top row to the viewport or to
// the graph view.
#pragma once

namespace sg {

enum class ViewMode { Both, Viewport, Graph };

enum class Panel { Viewport, Graph, DopeSheet, Experiment, Transport, Pose, Node, Count };

struct PanelRect {
  float x = 0, y = 0, w = 0, h = 0;
};

struct PanelVisibility {
  bool shown[static_cast<int>(Panel::Count)] = {true, true, true, true, true, true, true};
  bool& operator[](Panel p) { return shown[static_cast<int>(p)]; }
  bool operator[](Panel p) const { return shown[static_cast<int>(p)]; }
};

// The default rectangle of a panel below a menu bar of menu_height pixels. A panel the mode
// hides (the graph view in Viewport mode, the viewport in Graph mode) gets w = h = 0.
PanelRect default_panel_rect(Panel panel, ViewMode mode, float display_w, float display_h,
                             float menu_height);

const char* panel_title(Panel panel);

}  // namespace sg
