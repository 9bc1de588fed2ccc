// The desktop app: one window of panels over an Editor (the key-frame document), an
// Experiment (the simulation thread and the graph) and a graph layout thread. frame() builds
// every window for one ImGui frame — after the frame's single sync with the simulation thread —
// and render_offscreen() draws the 3D viewport's texture and the graph canvas's layer after
// ImGui::Render. The actions the
// menus, shortcuts and panels perform are public methods, and the headless script calls the
// same ones (script_runner.h).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/app_settings.h"
#include "app/gui/edge_filter.h"
#include "app/gui/editor.h"
#include "app/gui/experiment.h"
#include "app/gui/frame_info.h"
#include "app/gui/graph_layout_worker.h"
#include "app/gui/graph_view_transform.h"
#include "app/gui/messages.h"
#include "app/gui/panel_layout.h"
#include "app/gui/panel_state.h"
#include "app/gui/path_dialog.h"
#include "app/gui/platform.h"
#include "app/gui/pose_drag.h"
#include "core/graph/heaviest_route.h"
#include "render/camera.h"
#include "render/scene_picture.h"

namespace sg {

class CanvasLayer;
class NodeThumbnails;
class RobotRenderer;
class OffscreenTexture;
struct Terrain;

// What the 3D viewport shows.
enum class ViewportSource { Editor, Simulation, GraphNode };

// What the graph canvas's layer (canvas_layer.h) shows: it is drawn again when any of this
// changes. Graphs and layouts are shared read-only (a new one is a new object), so holding
// them tells a new one from the old even at the old one's address.
struct GraphCanvasPicture {
  std::shared_ptr<const MotionGraph> graph;
  std::shared_ptr<const GraphLayout> layout;
  bool trace = false;
  EdgeFilter filter;
  LayoutPoint centre;
  double zoom = 0;
  ScreenPoint canvas_min, canvas_size, framebuffer_scale;
  std::vector<DrawnNode> nodes;  // what it drew, for frame_info
  std::size_t edges_shown = 0;   // edges the filter let through

  bool shows(const GraphCanvasPicture& other) const;  // all but nodes equal
};

// The graph view's route (core/graph/heaviest_route.h): the heaviest edges from the selected
// node, highlighted while `shown`, and its playback in the viewport.
struct GraphRouteState {
  bool shown = false;                        // the Route toggle
  std::shared_ptr<const MotionGraph> graph;  // the graph it follows (recorded weights)
  std::optional<HeaviestRoute> route;
  // Seconds into the playback since Play; kept at the end when it is over, so the viewport
  // stays on the last posture until another node is picked. None: not played.
  std::optional<double> played_s;
  bool playing = false;
};
inline constexpr std::size_t kRouteMaxEdges = 200;

// The graph view's search field (node_search.h).
struct GraphSearchState {
  std::array<char, 64> text{};
  std::string query;          // what was last searched
  std::vector<NodeId> found;  // highlighted
  std::size_t next = 0;       // the match the same query again selects
  std::string message;
  bool failed = false;
};

// The graph view's state between frames.
struct GraphViewState {
  std::shared_ptr<const GraphLayout> layout;  // the last finished layout (kept while one computes)
  std::uint64_t layout_base = 0;
  std::string layout_note;  // "neato, 0.31 s" or the error
  GraphViewTransform view;
  bool auto_fit = true;  // fit each new layout until the user pans or zooms
  bool fit_now = false;
  std::optional<NodeId> selected;
  std::optional<EdgeId> selected_edge;
  bool dragging = false;
  std::optional<GraphCanvasPicture> canvas_picture;  // in the layer, or none yet
  EdgeFilter filter;
  GraphSearchState search;
  GraphRouteState route;
  // The node whose posture the tooltip shows: under the mouse, or as a script or test asks
  // (hover_node), when the mouse is elsewhere.
  std::optional<NodeId> hovered, hover_asked;
};

// The viewport's state between frames.
struct ViewportState {
  ViewportSource source = ViewportSource::Editor;
  OrbitCamera camera;
  bool camera_set = false;  // aimed at the robot at least once
  bool reframe = false;     // aim again on the next render
  bool follow = true;
  bool fsr_colors = false;
  std::string preset = "three_quarter";
  int width = 0, height = 0;  // pixels asked for by the panel this frame
  // Posing (viewport_posing.h): a link being dragged, and the link last picked (highlighted
  // while its joint is the selected one) in the document it was picked in.
  std::optional<PoseDrag> pose_drag;
  std::optional<int> picked_link;
  std::uint64_t picked_document = 0;
  bool onion_skin = false;  // ghosts of the keys before and after the playhead
};

class GuiApp {
 public:
  GuiApp(std::shared_ptr<const RobotModel> robot, AppSettings settings, bool headless);
  ~GuiApp();
  GuiApp(const GuiApp&) = delete;
  GuiApp& operator=(const GuiApp&) = delete;

  // One frame, between ImGui::NewFrame and ImGui::Render.
  void frame(Platform& platform);
  // After ImGui::Render: the viewport texture and the graph canvas's layer for the draw lists
  // of this frame, each drawn only when what it shows changed.
  void render_offscreen();

  // --- actions (menus, shortcuts, panels and the script) -------------------------------
  // Opens a motion or a graph file (told apart by their "format" field). A bad file throws
  // InputError and leaves the open document and graph as they were.
  void open(const std::string& path);
  // open(), with a failure shown in the UI instead of thrown; false if it failed.
  bool open_reporting(const std::string& path);
  void new_document();
  // Saves the motion (over its file, or to path). Throws std::runtime_error on failure.
  void save(const std::string& path = "");
  void save_graph(const std::string& path);
  // File > Save (and Ctrl+S): over the motion's file, or Save as for an untitled motion.
  void save_or_ask();
  // The path dialogs of File > Open, Save as, Save graph as: shown from the next frame.
  void ask_open();
  void ask_save_as();
  void ask_save_graph();  // throws std::invalid_argument without a graph (the item is disabled)
  // The autosave of the open document is newer than its file: the app offers it.
  bool recovery_offered() const { return recovery_offer_.has_value(); }
  void accept_recovery();
  void decline_recovery();

  // Insert at the playhead (Insert, the dope sheet's button, Edit menu): says so when the key
  // went a nudge later because one was already there (Editor::insert_key_at_playhead).
  void insert_key_at_playhead();

  void start_play(double seconds);
  void start_record(int runs);
  void start_replay(double seconds);
  // Space: pauses or resumes the job, or starts a play. A job just started counts as running
  // even before the simulation thread has taken it, so a second Space pauses it instead of
  // starting another.
  void toggle_pause();

  void set_view_mode(ViewMode mode);
  ViewMode view_mode() const { return view_mode_; }
  // The default place of a panel in this frame's display; while relayout_windows() the panels
  // are put there (a view change, View > Reset layout, the first frame).
  PanelRect panel_rect(Panel panel) const;
  bool relayout_windows() const { return relayout_windows_; }
  void reset_layout() { relayout_windows_ = true; }
  // The viewport's texture for ImGui::Image (0 before the first render).
  std::uintptr_t viewport_texture() const;
  // The layer the graph panel draws its canvas on (made on first use; GL context current).
  CanvasLayer& graph_layer();
  void select_node(NodeId id);
  // The graph view's search field: selects, centres and highlights what `query` finds
  // (node_search.h); the same query again moves to the next match. Throws
  // std::invalid_argument when nothing is found (the message says why).
  void search_graph(const std::string& query);
  // Plays the heaviest route from the selected node in the viewport (throws without one).
  void play_route();
  void stop_route();
  // Shows the tooltip of node id (its posture) as when the mouse is over it; none: the mouse's.
  void hover_node(std::optional<NodeId> id) { graph_view.hover_asked = id; }
  // The posture thumbnails of the tooltips (made on first use; GL context current).
  NodeThumbnails& node_thumbnails();
  // The route the graph view shows (recomputed when the selection or the graph changed and it
  // is not playing), or null.
  const HeaviestRoute* current_route();
  // Blocks until the layout thread is idle (the script's `wait`).
  bool wait_layout(double timeout_s);

  // Shows a message in the UI (and, headless, on stderr).
  void post(const std::string& text, bool error = false);
  // Runs an action, turning its exception into a message. Returns false if it threw.
  template <typename F>
  bool attempt(const std::string& what, F&& f);

  // The app is done (the frame loop ends). request_quit() is File > Quit: like closing the
  // window, it asks first when there are unsaved edits.
  bool quit_requested() const { return quit_; }
  void request_quit() { quit_asked_ = true; }
  const AppSettings& settings() const;
  // The settings as the UI has them now (window size, panel choices), for saving at exit.
  AppSettings current_settings() const;

  // --- state the panels read and change -----------------------------------------------
  std::shared_ptr<const RobotModel> robot;
  Editor editor;
  Experiment experiment;
  GraphLayoutWorker layouts;
  GraphViewState graph_view;
  ViewportState viewport;
  DopeSheetState dope_sheet;
  CurveEditorState curve_editor;
  PosePanelState pose_panel;
  ConditionFieldState condition_field;
  Messages messages;
  PanelVisibility panels;
  FrameInfo frame_info;  // where things were drawn this frame (for --frame-info and tests)
  bool headless;
  bool show_help = false;

  // The buttons of the dialogs (path dialogs, "Unsaved changes", "Recover autosave?"): a
  // dialog draws each with modal_button(), which is also pressed when the script's `click`
  // named it. click_button() presses the button so labelled in the next frame;
  // take_unpressed_click() then says (and forgets) whether no such button was drawn.
  bool modal_button(const char* label, float width);
  void click_button(std::string label) { scripted_click_ = std::move(label); }
  bool take_unpressed_click();

 private:
  void sync_and_layout();
  void handle_shortcuts(Platform& platform);
  void autosave_tick();
  void draw_modals(Platform& platform);
  void draw_path_dialogs();
  void draw_recovery_question();
  void draw_quit_question(Platform& platform);
  void check_recovery(const std::string& path);
  // What Save as offers: the motion's file, or for an untitled one a name no file has yet.
  std::string save_as_path() const;
  // What Save graph as offers: the file the graph was opened from or last saved to.
  std::string save_graph_path() const;

  AppSettings settings_;
  std::optional<std::string> recovery_offer_;
  std::unique_ptr<RobotRenderer> renderer_;
  std::unique_ptr<OffscreenTexture> texture_;
  std::unique_ptr<CanvasLayer> graph_layer_;
  std::unique_ptr<NodeThumbnails> thumbnails_;
  // What the texture shows, and the robot it was drawn with, held so that the picture's
  // robot address stays its own (render/scene_picture.h).
  std::optional<ScenePicture> viewport_picture_;
  std::shared_ptr<const RobotModel> pictured_robot_;
  std::unique_ptr<Terrain> flat_ground_;
  ViewMode view_mode_ = ViewMode::Both;
  bool relayout_windows_ = false;
  float menu_height_ = 0;
  bool quit_ = false;
  bool quit_asked_ = false;
  // "Save and quit" of an untitled motion: the document (Editor::document_id) whose Save as,
  // once it succeeds, quits. Cleared whenever that dialog closes, however it closed.
  std::optional<std::uint64_t> quit_after_save_;
  bool recovery_popup_ = false;  // open the recovery question on the next frame
  PathDialog open_dialog_{"Open file", "Motion or graph file (or drop a file on the window):",
                          FileKind::MotionOrGraph, true};
  PathDialog save_as_dialog_{"Save motion as", "Save the motion to:", FileKind::Motion};
  PathDialog save_graph_dialog_{"Save graph as", "Save the graph to:", FileKind::Graph};
  std::string open_path_;  // the path last opened through the dialog, offered again
  // The graph's file (opened from or saved to) and which graph it is (Experiment::graph_id).
  std::string graph_path_;
  std::uint64_t graph_path_id_ = 0;
  std::optional<std::string> scripted_click_;
  std::chrono::steady_clock::time_point last_autosave_;
  std::string last_autosave_error_;  // the failure last posted, until an autosave succeeds
  std::string title_;
};

template <typename F>
bool GuiApp::attempt(const std::string& what, F&& f) {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    post(what + ": " + e.what(), true);
    return false;
  }
}

}  // namespace sg
