#include "app/gui/gui_app.h"

#include <glad/gl.h>
#include <imgui.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/gui/canvas_layer.h"
#include "app/gui/node_thumbnails.h"
#include "app/gui/offscreen_texture.h"
#include "app/gui/panels.h"
#include "app/gui/viewport_scene.h"
#include "core/graph/graph_file.h"
#include "core/sim/terrain.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_interchange.h"
#include "keyframes/unkeyed_joints.h"
#include "render/robot_camera.h"
#include "render/robot_renderer.h"

namespace sg {

namespace {

using Clock = std::chrono::steady_clock;

// A graph file says so in its "format" field near the top; anything else is read as a motion
// (whose reader then gives the precise error).
bool looks_like_graph_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[512] = {};
  in.read(head, sizeof head - 1);
  return std::string(head, static_cast<std::size_t>(in.gcount())).find("\"sensegraph-graph\"") !=
         std::string::npos;
}

// "stem.json" in the current folder, or "stem-2.json", ... : the first name no file has, so
// that a default never invites overwriting someone's file.
std::string unused_file_name(const std::string& stem) {
  std::error_code ec;
  for (int i = 1; i < 1000; ++i) {
    const std::string name = i == 1 ? stem + ".json" : stem + "-" + std::to_string(i) + ".json";
    if (!std::filesystem::exists(name, ec) && !ec) return name;
  }
  return stem + ".json";
}

}  // namespace

GuiApp::GuiApp(std::shared_ptr<const RobotModel> robot_model, AppSettings settings,
               bool is_headless)
    : robot(std::move(robot_model)),
      editor(MotionDocument(new_motion(robot->joint_limits()), robot->joint_limits()),
             robot->joint_limits()),
      experiment(robot),
      // Headless: no throttle, the script waits for every layout anyway.
      layouts(is_headless ? 0.0 : 0.5),
      headless(is_headless),
      settings_(std::move(settings)),
      flat_ground_(std::make_unique<Terrain>(make_terrain(Condition{}, 1))),
      last_autosave_(Clock::now()) {
  experiment.set_condition(settings_.condition);
  experiment.seed = settings_.seed;
  experiment.runs = settings_.runs;
  experiment.play_seconds = settings_.play_seconds;
  experiment.replay_seconds = settings_.replay_seconds;
  experiment.set_speed(headless ? 0.0 : settings_.speed);
  viewport.preset = settings_.camera;
  viewport.follow = settings_.follow_robot;
  show_help = settings_.show_help;
}

GuiApp::~GuiApp() {
  // GL objects go while the context is still current (the caller destroys the platform after).
  renderer_.reset();
  texture_.reset();
  graph_layer_.reset();
  thumbnails_.reset();
}

const AppSettings& GuiApp::settings() const {
  return settings_;
}

AppSettings GuiApp::current_settings() const {
  AppSettings s = settings_;
  s.condition = experiment.condition_text();
  s.seed = experiment.seed;
  s.runs = experiment.runs;
  s.play_seconds = experiment.play_seconds;
  s.replay_seconds = experiment.replay_seconds;
  if (!headless) s.speed = experiment.speed;
  s.camera = viewport.preset;
  s.follow_robot = viewport.follow;
  s.show_help = show_help;
  return s;
}

void GuiApp::post(const std::string& text, bool error) {
  messages.post(text, error);
  if (headless && error) std::fprintf(stderr, "%s\n", text.c_str());
}

// --- files ---------------------------------------------------------------------------------

void GuiApp::open(const std::string& path) {
  if (looks_like_graph_file(path)) {
    MotionGraph g = load_graph_for_robot(path, robot->joint_names(), robot->fsr_names());
    const std::size_t n = g.node_count(), e = g.edge_count();
    experiment.set_graph(std::make_shared<const MotionGraph>(std::move(g)), path);
    graph_path_ = path;
    graph_path_id_ = experiment.graph_id();
    graph_view.selected.reset();
    graph_view.selected_edge.reset();  // an edge id of the graph before
    graph_view.search.found.clear();   // node ids of the graph before
    graph_view.search.message.clear();
    graph_view.auto_fit = true;
    post("opened graph " + path + " (" + std::to_string(n) + " nodes, " + std::to_string(e) +
         " edges)");
  } else if (motion_format_for_path(path).value_or(MotionFormat::Json) != MotionFormat::Json) {
    std::vector<std::string> unkeyed;
    editor.replace_document(MotionDocument::import(path, robot->joint_limits(), &unkeyed));
    viewport.source = ViewportSource::Editor;
    viewport.reframe = true;
    std::string message = "imported " + path;
    message += " as a new motion (Save writes it as JSON)";
    if (!unkeyed.empty()) {
      message += "; nothing set ";
      message += unkeyed_joints_text(unkeyed);
      message += ": held at 0";
    }
    post(message);
  } else {
    editor.replace_document(MotionDocument::open(path, robot->joint_limits()));
    viewport.source = ViewportSource::Editor;
    viewport.reframe = true;
    post("opened " + path);
    check_recovery(path);
  }
  settings_.add_recent(path);
}

bool GuiApp::open_reporting(const std::string& path) {
  try {
    open(path);
    return true;
  } catch (const InputError& e) {
    post(std::string("cannot open: ") + e.what(), true);
  } catch (const std::exception& e) {
    post("cannot open " + path + ": " + e.what(), true);
  }
  return false;
}

void GuiApp::check_recovery(const std::string& path) {
  recovery_offer_.reset();
  if (MotionDocument::recoverable_autosave(path)) {
    recovery_offer_ = path;
    recovery_popup_ = !headless;  // a script answers with its `recover` action
  }
}

void GuiApp::accept_recovery() {
  if (!recovery_offer_) throw std::invalid_argument("no autosave to recover");
  const std::string path = *recovery_offer_;
  editor.replace_document(MotionDocument::recover(path, robot->joint_limits()));
  recovery_offer_.reset();
  post("recovered the autosave of " + path + " (not saved yet)");
}

void GuiApp::decline_recovery() {
  if (!recovery_offer_) return;
  std::error_code ec;
  std::filesystem::remove(autosave_path_for(*recovery_offer_), ec);
  recovery_offer_.reset();
}

void GuiApp::new_document() {
  editor.replace_document(MotionDocument(new_motion(robot->joint_limits()), robot->joint_limits()));
  recovery_offer_.reset();
  viewport.source = ViewportSource::Editor;
}

void GuiApp::save(const std::string& path) {
  if (path.empty())
    editor.document().save();
  else
    editor.document().save_as(path);
  settings_.add_recent(editor.document().path());
  post("saved " + editor.document().path());
}

void GuiApp::save_graph(const std::string& path) {
  if (!experiment.graph()) throw std::invalid_argument("no graph to save");
  sg::save_graph(*experiment.graph(), path);
  graph_path_ = path;
  graph_path_id_ = experiment.graph_id();
  post("saved graph " + path);
}

void GuiApp::save_or_ask() {
  if (editor.document().path().empty())
    ask_save_as();
  else
    attempt("save", [&] { save(); });
}

void GuiApp::ask_open() {
  open_dialog_.open(open_path_);
}

void GuiApp::ask_save_as() {
  save_as_dialog_.open(save_as_path(), editor.document_id());
}

void GuiApp::ask_save_graph() {
  if (!experiment.graph()) throw std::invalid_argument("no graph to save");
  save_graph_dialog_.open(save_graph_path(), experiment.graph_id());
}

std::string GuiApp::save_as_path() const {
  const std::string& path = editor.document().path();
  return path.empty() ? unused_file_name("untitled") : path;
}

std::string GuiApp::save_graph_path() const {
  return graph_path_id_ == experiment.graph_id() && !graph_path_.empty()
             ? graph_path_
             : unused_file_name("graph");
}

bool GuiApp::modal_button(const char* label, float width) {
  bool pressed = ImGui::Button(label, ImVec2(width, 0));
  std::string name = "button:";
  name += label;
  name_widget(*this, name);
  if (scripted_click_ && *scripted_click_ == label) {
    scripted_click_.reset();
    pressed = true;
  }
  return pressed;
}

bool GuiApp::take_unpressed_click() {
  const bool unpressed = scripted_click_.has_value();
  scripted_click_.reset();
  return unpressed;
}

// --- simulation ----------------------------------------------------------------------------

void GuiApp::start_play(double seconds) {
  experiment.play(editor.motion(), seconds);
  viewport.source = ViewportSource::Simulation;
  viewport.reframe = true;
}

void GuiApp::start_record(int runs) {
  experiment.record(editor.motion(), runs);
  viewport.source = ViewportSource::Simulation;
  viewport.reframe = true;
  graph_view.selected.reset();
  graph_view.selected_edge.reset();
  graph_view.search.found.clear();
  graph_view.search.message.clear();
  graph_view.auto_fit = true;
}

void GuiApp::start_replay(double seconds) {
  experiment.replay(seconds);
  viewport.source = ViewportSource::Simulation;
  viewport.reframe = true;
}

void GuiApp::toggle_pause() {
  if (experiment.job_active())
    experiment.pause(!experiment.paused());
  else
    attempt("play", [&] { start_play(experiment.play_seconds); });
}

void GuiApp::insert_key_at_playhead() {
  attempt("insert key", [&] {
    const Editor::Inserted inserted = editor.insert_key_at_playhead();
    if (inserted.nudged) {
      post("a key was already at the playhead: inserted key " + std::to_string(inserted.key) +
           " 10 ms later");
    }
    viewport.source = ViewportSource::Editor;
  });
}

void GuiApp::set_view_mode(ViewMode mode) {
  view_mode_ = mode;
  relayout_windows_ = true;
  panels[Panel::Viewport] = panels[Panel::Viewport] || mode != ViewMode::Graph;
  panels[Panel::Graph] = panels[Panel::Graph] || mode != ViewMode::Viewport;
}

void GuiApp::select_node(NodeId id) {
  const DisplayedGraph shown = experiment.displayed_graph();
  if (!shown.graph || id >= shown.graph->node_count())
    throw std::invalid_argument("no node " + std::to_string(id) + " in the graph shown");
  graph_view.selected = id;
  graph_view.selected_edge.reset();  // the node panel picks the heaviest out-edge
  stop_route();                      // the viewport shows this node, not a route's end
  viewport.source = ViewportSource::GraphNode;
  viewport.reframe = true;
}

bool GuiApp::wait_layout(double timeout_s) {
  return layouts.wait_idle(timeout_s);
}

// --- the frame -----------------------------------------------------------------------------

void GuiApp::sync_and_layout() {
  experiment.sync();  // the frame's one sync point with the simulation thread
  const DisplayedGraph shown = experiment.displayed_graph();
  if (shown.graph && shown.graph->node_count() > 0) layouts.request({shown.graph, shown.base});
  if (auto r = layouts.take()) {
    if (r->layout) {
      const bool new_family = r->base != graph_view.layout_base;
      if (new_family) graph_view.auto_fit = true;
      graph_view.fit_now = graph_view.auto_fit;
      graph_view.layout = r->layout;
      graph_view.layout_base = r->base;
      char note[128];
      std::snprintf(note, sizeof note, "%s%s, %.2f s",
                    r->full || r->splines ? r->layout->engine.c_str() : "reused",
                    r->splines ? "+splines" : "", r->seconds);
      graph_view.layout_note = note;
    } else {
      graph_view.layout_note = "layout failed: " + r->error;
      post("graph layout failed: " + r->error, true);
    }
  }
}

bool begin_panel(GuiApp& app, Panel panel, ImGuiWindowFlags flags) {
  const PanelRect r = app.panel_rect(panel);
  const ImGuiCond cond = app.relayout_windows() ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  if (r.w > 0 && r.h > 0) {
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y), cond);
    ImGui::SetNextWindowSize(ImVec2(r.w, r.h), cond);
  }
  bool* open = &app.panels.shown[static_cast<int>(panel)];
  const bool shown = ImGui::Begin(panel_title(panel), open, flags | ImGuiWindowFlags_NoCollapse);
  if (shown) name_window(app, panel_target_name(panel));
  return shown;
}

PanelRect GuiApp::panel_rect(Panel panel) const {
  const ImGuiIO& io = ImGui::GetIO();
  return default_panel_rect(panel, view_mode_, io.DisplaySize.x, io.DisplaySize.y, menu_height_);
}

void GuiApp::frame(Platform& platform) {
  messages.tick(ImGui::GetIO().DeltaTime);
  sync_and_layout();
  if (graph_view.route.playing && graph_view.route.played_s && graph_view.route.route &&
      graph_view.route.graph) {
    // The route's clock: frame time, so a headless run (1/60 s a frame) plays it the same way.
    double& t = *graph_view.route.played_s;
    t += ImGui::GetIO().DeltaTime;
    const double end = route_seconds(*graph_view.route.graph, *graph_view.route.route);
    if (t >= end) {
      t = end;
      graph_view.route.playing = false;
    }
  }
  handle_shortcuts(platform);
  autosave_tick();
  frame_info = FrameInfo{};

  menu_height_ = draw_menu_bar(*this);
  const bool both_views = view_mode_ == ViewMode::Both;
  if (panels[Panel::Viewport] && (both_views || view_mode_ == ViewMode::Viewport))
    draw_viewport_panel(*this);
  if (panels[Panel::Graph] && (both_views || view_mode_ == ViewMode::Graph))
    draw_graph_panel(*this);
  if (panels[Panel::DopeSheet]) draw_dope_sheet_panel(*this);
  if (panels[Panel::Experiment]) draw_experiment_panel(*this);
  if (panels[Panel::Transport]) draw_transport_panel(*this);
  if (panels[Panel::Pose]) draw_pose_panel(*this);
  if (panels[Panel::Node]) draw_node_panel(*this);
  if (show_help) draw_help_window(*this);
  draw_modals(platform);
  draw_messages(*this);
  relayout_windows_ = false;

  frame_info.document = editor.document().title();
  frame_info.viewport_source = viewport_source_name(viewport.source);
  frame_info.selected_node = graph_view.selected;
  for (const Message* m : messages.visible()) frame_info.messages.push_back(m->text);
  const SimView& sim = experiment.view();
  frame_info.sim_job = sim_job_names(sim.job).name;
  frame_info.sim_running = sim.running;
  frame_info.sim_paused = sim.paused;
  frame_info.help = show_help;
  frame_info.selected_key = editor.selected_key();
  frame_info.keys = editor.motion().keys.size();
  frame_info.playhead = editor.playhead();
  const std::string title = "sensegraph - " + editor.document().title();
  if (title != title_) {
    platform.set_title(title);
    title_ = title;
  }
}

CanvasLayer& GuiApp::graph_layer() {
  if (!graph_layer_) graph_layer_ = std::make_unique<CanvasLayer>();
  return *graph_layer_;
}

void GuiApp::render_offscreen() {
  if (graph_layer_) graph_layer_->render();
  if (thumbnails_) {
    // Multisampling costs 2-4x the frame on llvmpipe (docs/rendering.md): a window on a GPU
    // gets it, the headless software path does not.
    if (!renderer_) renderer_ = std::make_unique<RobotRenderer>(RendererOptions{headless ? 0 : 4});
    thumbnails_->render_pending(*renderer_, *robot, *flat_ground_);
  }
  if (viewport.width < 2 || viewport.height < 2) return;
  if (!renderer_) renderer_ = std::make_unique<RobotRenderer>(RendererOptions{headless ? 0 : 4});
  if (!texture_) texture_ = std::make_unique<OffscreenTexture>();
  const Scene scene = viewport_scene(*this, *flat_ground_);
  const int w = viewport.width, h = viewport.height;
  const Eigen::Vector3d centre = robot_box_center(*robot, scene.link_poses);
  if (!viewport.camera_set || viewport.reframe) {
    const auto preset = camera_preset_from_name(viewport.preset);
    viewport.camera = camera_on_robot(preset.value_or(CameraPreset::ThreeQuarter), *robot,
                                      scene.link_poses, centre, w, h);
    viewport.camera_set = true;
    viewport.reframe = false;
  } else if (viewport.follow && !viewport.pose_drag) {
    // Held while a limb is dragged: the picture must not slide under the mouse.
    viewport.camera.target = centre;
  }
  if (viewport_picture_ && pictured_robot_ == robot &&
      viewport_picture_->shows(scene, viewport.camera, w, h))
    return;  // the texture still shows it
  texture_->bind(w, h);
  renderer_->draw(scene, viewport.camera, w, h);
  OffscreenTexture::unbind();
  viewport_picture_.emplace(scene, viewport.camera, w, h);
  pictured_robot_ = robot;
  frame_info.viewport_drawn = true;
}

std::uintptr_t GuiApp::viewport_texture() const {
  return texture_ ? texture_->texture() : 0;
}

// --- keyboard, autosave, dialogs -----------------------------------------------------------

void GuiApp::handle_shortcuts(Platform& platform) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;  // typing in a field: keys belong to it
  // A question ("Recover autosave?", "Unsaved changes") or a menu is open: keys must not act
  // on the document behind it.
  if (ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
  // No shortcut uses Alt: Alt+key belongs to the window manager, and Alt+Delete must not
  // delete keys.
  if (io.KeyAlt) return;
  const bool ctrl = io.KeyCtrl;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  auto named = [&](ImGuiKey key, bool repeat = false) {
    return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), repeat);
  };
  if (ctrl && named(ImGuiKey_Z)) {
    if (io.KeyShift)
      editor.redo();
    else
      editor.undo();
  } else if (ctrl && named(ImGuiKey_Y)) {
    editor.redo();
  } else if (ctrl && pressed(platform.letter_key('S'))) {
    save_or_ask();
  } else if (ctrl && pressed(platform.letter_key('O'))) {
    ask_open();
  } else if (ctrl && named(ImGuiKey_C)) {
    attempt("copy pose", [&] { editor.copy_pose(); });
  } else if (ctrl && io.KeyShift && named(ImGuiKey_V)) {
    attempt("paste keys", [&] { editor.paste_keys(); });
  } else if (ctrl && named(ImGuiKey_V)) {
    attempt("paste pose", [&] { editor.paste_pose(); });
  } else if (!ctrl && named(ImGuiKey_Space)) {
    toggle_pause();
  } else if (!ctrl && named(ImGuiKey_Delete)) {
    attempt("delete key", [&] { editor.delete_selected(); });
  } else if (!ctrl && named(ImGuiKey_Insert)) {
    insert_key_at_playhead();
  } else if (!ctrl && named(ImGuiKey_LeftArrow, true)) {
    editor.step_key(-1);
    viewport.source = ViewportSource::Editor;
  } else if (!ctrl && named(ImGuiKey_RightArrow, true)) {
    editor.step_key(+1);
    viewport.source = ViewportSource::Editor;
  } else if (!ctrl && named(ImGuiKey_Home)) {
    editor.set_playhead(0);
  } else if (!ctrl && named(ImGuiKey_End)) {
    editor.set_playhead(editor.timeline_end());
  } else if (!ctrl && pressed(platform.letter_key('H'))) {
    show_help = !show_help;
  }
}

void GuiApp::autosave_tick() {
  if (!editor.document().dirty()) {
    last_autosave_ = Clock::now();
    return;
  }
  const double since = std::chrono::duration<double>(Clock::now() - last_autosave_).count();
  if (since < settings_.autosave_seconds) return;
  last_autosave_ = Clock::now();
  try {
    editor.document().autosave();
    last_autosave_error_.clear();
  } catch (const std::exception& e) {
    // Said once per cause: a full disk would otherwise repeat it every few seconds.
    const std::string message = std::string("autosave failed: ") + e.what();
    if (message != last_autosave_error_) post(message, true);
    last_autosave_error_ = message;
  }
}

namespace {
const char* const kQuitQuestion = "Unsaved changes";
}  // namespace

void GuiApp::draw_modals(Platform& platform) {
  draw_path_dialogs();
  draw_recovery_question();
  draw_quit_question(platform);
}

void GuiApp::draw_path_dialogs() {
  if (const auto path = open_dialog_.draw(*this)) {
    open_path_ = *path;
    open_reporting(*path);
  }
  if (const auto path = save_as_dialog_.draw(*this, editor.document_id())) {
    const bool saved = attempt("save", [&] { save(*path); });
    if (saved && quit_after_save_ == editor.document_id() && !editor.document().dirty())
      quit_ = true;
  }
  // "Quit after saving" ends with its dialog: saved (and quitting), failed, cancelled, or closed
  // because another document was opened. The next close then asks again.
  if (!save_as_dialog_.active()) quit_after_save_.reset();
  if (const auto path = save_graph_dialog_.draw(*this, experiment.graph_id()))
    attempt("save graph", [&] { save_graph(*path); });
}

void GuiApp::draw_recovery_question() {
  if (recovery_popup_) {
    ImGui::OpenPopup("Recover autosave?");
    recovery_popup_ = false;
  }
  if (!ImGui::BeginPopupModal("Recover autosave?", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
    return;
  frame_info.modal = "Recover autosave?";
  if (!recovery_offer_) {
    ImGui::CloseCurrentPopup();
  } else {
    ImGui::Text("%s has an autosave newer than the file:", recovery_offer_->c_str());
    ImGui::TextDisabled("%s", autosave_path_for(*recovery_offer_).c_str());
    ImGui::TextUnformatted("It holds edits that were not saved (the app closed before).");
    if (modal_button("Recover the edits", 160)) {
      attempt("recover", [&] { accept_recovery(); });
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (modal_button("Discard the autosave", 160)) {
      decline_recovery();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (modal_button("Decide later", 120)) {
      recovery_offer_.reset();
      ImGui::CloseCurrentPopup();
    }
  }
  ImGui::EndPopup();
}

void GuiApp::draw_quit_question(Platform& platform) {
  // Closing the window (or File > Quit) with unsaved edits asks first — every time: a choice
  // that did not quit (Cancel, a failed or cancelled save) leaves nothing decided, and a close
  // while the question is on screen leaves it there.
  if (platform.close_requested() || quit_asked_) {
    quit_asked_ = false;
    if (!editor.document().dirty()) {
      quit_ = true;
    } else {
      platform.cancel_close();
      if (!ImGui::IsPopupOpen(kQuitQuestion)) ImGui::OpenPopup(kQuitQuestion);
    }
  }
  if (!ImGui::BeginPopupModal(kQuitQuestion, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  frame_info.modal = kQuitQuestion;
  ImGui::Text("%s has unsaved changes.", editor.document().title().c_str());
  if (modal_button("Save and quit", 130)) {
    if (editor.document().path().empty()) {
      ask_save_as();  // quits once that save succeeds
      quit_after_save_ = editor.document_id();
    } else if (attempt("save", [&] { save(); })) {
      quit_ = true;
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (modal_button("Quit without saving", 150)) {
    editor.document().discard_autosave();  // said so: nothing to recover next time
    quit_ = true;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (modal_button("Cancel", 90)) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace sg
