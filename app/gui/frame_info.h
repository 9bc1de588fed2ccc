// What one frame showed and where, written beside a screenshot with `--frame-info` (as
// "<shot>.json"): the panels' pixel rectangles, every graph node drawn (centre, radius, state,
// hue) and the document's title. Tests read it to know where to look in the picture; a user
// can ignore it.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/graph_node_style.h"
#include "app/gui/panel_layout.h"

namespace sg {

struct DrawnNode {
  NodeId id = 0;
  float x = 0, y = 0, radius = 0;  // pixels, in the whole frame
  NodeState state = NodeState::Recorded;
  double hue = 0;  // [0, 1): the node's time on the HSV scale
  double time = 0;
  bool current = false;  // the replay's current node
};

struct FrameInfo {
  PanelRect viewport;  // the 3D picture (empty when not shown)
  PanelRect graph;     // the graph canvas
  std::string viewport_source;
  // Whether this frame drew the 3D picture (false: the last one still showed the scene, as
  // render/scene_picture.h tells, and was shown again).
  bool viewport_drawn = false;
  std::vector<DrawnNode> nodes;
  std::size_t graph_nodes = 0, graph_edges = 0;
  // Whether this frame drew the graph canvas (false: its layer still showed the same graph,
  // layout and view, canvas_layer.h, and was shown again).
  bool graph_canvas_drawn = false;
  bool graph_trace = false;
  std::optional<NodeId> selected_node;
  std::string document;               // the window title's document part, "crawl.json*"
  std::vector<std::string> messages;  // the messages on screen
  // What a key press changes, for the tests of the shortcuts: the simulation job shown
  // ("none", "play", "record", "replay") and its state, the help window, the editor's state.
  std::string sim_job = "none";
  bool sim_running = false, sim_paused = false;
  bool help = false;
  std::optional<std::size_t> selected_key;  // the key the pose panel edits
  std::size_t keys = 0;                     // in the open motion
  double playhead = 0;                      // s
  // The dialog on screen ("Unsaved changes", "Save motion as", ...), empty when none.
  std::string modal;
  // A path dialog's browser: the folder it shows, its entries as listed ("[name]" for a
  // folder), and the selected one (file_browser.h). Empty when no path dialog is shown.
  std::string dialog_folder;
  std::vector<std::string> dialog_entries;
  std::string dialog_selected;
  // Where the script's mouse can point (docs/gui_script.md): the panels, and the widgets they
  // named as they drew them (name_widget, panels.h), wholly on screen, in pixels of the frame.
  std::map<std::string, PanelRect> widgets;
  // The graph view's tools: the edges drawn once the weight filter hid some, the route shown
  // (its nodes, the playback's node and whether it plays), the search's matches, and the node
  // whose tooltip shows, where, and whether its posture picture was in it yet.
  std::size_t graph_edges_shown = 0;
  std::vector<NodeId> route_nodes;
  std::optional<NodeId> route_current;
  bool route_playing = false;
  std::vector<NodeId> search_found;
  std::optional<NodeId> tooltip_node;
  PanelRect tooltip;
  bool tooltip_thumbnail = false;
};

std::string frame_info_json(const FrameInfo& info);
// Written atomically. Throws std::runtime_error when it cannot.
void write_frame_info(const FrameInfo& info, const std::string& path);

}  // namespace sg
