#include "app/gui/script_runner.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "app/gui/viewport_posing.h"
#include "keyframes/io/input_error.h"
#include "render/png_io.h"

namespace sg {

namespace {
constexpr double kWaitTimeout = 600;  // s: a stuck job fails the script instead of hanging CI
// While a script sleeps the app draws about ten frames a second: enough for its per-frame
// timers, and little CPU for a software renderer on a shared machine.
constexpr auto kIdleFrame = std::chrono::milliseconds(100);
}  // namespace

ScriptRunner::ScriptRunner(std::vector<UiAction> actions, std::string script_label, bool frame_info)
    : actions_(std::move(actions)), label_(std::move(script_label)), frame_info_(frame_info) {}

void ScriptRunner::add_final_screenshot(const std::string& path) {
  UiAction a{UiActionKind::Screenshot, 0, path, 0, "screenshot " + path + " (--screenshot)", {}};
  actions_.push_back(std::move(a));
}

bool ScriptRunner::done() const {
  return next_ >= actions_.size() && frames_left_ == 0 && shot_.empty() && !wait_for_layout_ &&
         !sleep_until_ && !held_key_ && !click_ && !gesture_ && mouse_frames_.empty();
}

void ScriptRunner::fail(GuiApp& app, const UiAction& action, const std::string& reason) {
  ++failures_;
  const std::string where =
      action.line > 0 ? label_ + ":" + std::to_string(action.line) : std::string("sensegraph gui");
  std::fprintf(stderr, "%s: %s\n", where.c_str(), reason.c_str());
  app.messages.post(where + ": " + reason, true);
}

void ScriptRunner::before_frame(GuiApp& app) {
  // The wheel turns in one frame; modifiers are held for the frames of their gesture.
  mouse_.wheel = mouse_.wheel_h = 0;
  if (mouse_frames_.empty() && (mouse_.ctrl || mouse_.shift || mouse_.alt)) {
    mouse_.ctrl = mouse_.shift = mouse_.alt = false;
    hold_mouse_modifiers(mouse_);
  }
  if (frames_left_ > 0) return;
  if (click_) {
    // The frame after `click` has been drawn: its dialog pressed the button, or had none.
    const std::size_t index = *click_;
    click_.reset();
    if (app.take_unpressed_click())
      fail(app, actions_[index], "click: no button '" + actions_[index].text + "' on screen");
  }
  if (held_key_) {
    // The key goes up in a frame of its own: pressed again at once, ImGui would see it held.
    set_key_chord(*held_key_, false);
    held_key_.reset();
    frames_left_ = 1;
    return;
  }
  if (gesture_) {
    // The frames after `mouse` have been drawn: its targets are where the last put them.
    const std::size_t index = *gesture_;
    gesture_.reset();
    start_gesture(app, actions_[index]);
  }
  if (!mouse_frames_.empty()) {
    next_mouse_frame();
    return;
  }
  if (wait_for_layout_) {
    // The frame after `wait` asked for the final graph's layout: let it finish, then draw
    // one frame that takes it.
    wait_for_layout_ = false;
    if (!app.wait_layout(kWaitTimeout)) fail(app, actions_[next_ - 1], "graph layout timed out");
    frames_left_ = 1;
    return;
  }
  if (sleep_until_) {
    const auto now = std::chrono::steady_clock::now();
    if (now < *sleep_until_) {
      std::this_thread::sleep_for(
          std::min<std::chrono::steady_clock::duration>(*sleep_until_ - now, kIdleFrame));
      return;  // draw an idle frame
    }
    sleep_until_.reset();
  }
  while (next_ < actions_.size() && frames_left_ == 0 && !wait_for_layout_ && !sleep_until_) {
    const UiAction& a = actions_[next_++];
    try {
      run(app, a);
    } catch (const InputError& e) {
      // The reason alone: the script line is the location the user needs.
      fail(app, a,
           e.file() == "editor" || e.file() == "condition" ? e.reason() : std::string(e.what()));
    } catch (const std::exception& e) {
      fail(app, a, e.what());
    }
  }
}

void ScriptRunner::run(GuiApp& app, const UiAction& a) {
  Editor& ed = app.editor;
  switch (a.kind) {
    case UiActionKind::Load:
      app.open(a.text);
      break;
    case UiActionKind::Select:
      ed.select(a.text, a.number);
      app.viewport.source = ViewportSource::Editor;
      break;
    case UiActionKind::Set:
      ed.set_selected_angle(a.text, a.number);
      app.viewport.source = ViewportSource::Editor;
      break;
    case UiActionKind::Insert:
      ed.insert_key(a.number);
      break;
    case UiActionKind::Delete:
      ed.delete_selected();
      break;
    case UiActionKind::Undo:
      if (!ed.undo()) throw std::invalid_argument("undo: nothing to undo");
      break;
    case UiActionKind::Redo:
      if (!ed.redo()) throw std::invalid_argument("redo: nothing to redo");
      break;
    case UiActionKind::Save:
      app.save(a.text);
      break;
    case UiActionKind::Condition:
      app.experiment.set_condition(a.text);
      if (!app.experiment.condition_error().empty())
        throw std::invalid_argument("condition: " + app.experiment.condition_error());
      break;
    case UiActionKind::Play:
      app.start_play(a.number);
      break;
    case UiActionKind::Record:
      app.start_record(static_cast<int>(a.number));
      break;
    case UiActionKind::Replay:
      app.start_replay(a.number);
      break;
    case UiActionKind::Wait:
      if (!app.experiment.wait_idle(kWaitTimeout))
        throw std::runtime_error("wait: the simulation did not finish in time");
      frames_left_ = 1;  // sync, and ask for the layout of what it made
      wait_for_layout_ = true;
      break;
    case UiActionKind::Frames:
      frames_left_ = static_cast<int>(a.number);
      break;
    case UiActionKind::Sleep:
      sleep_until_ = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(a.number));
      break;
    case UiActionKind::View:
      if (a.text == "curves" || a.text == "keys") {  // the dope sheet's tab
        app.dope_sheet.curves = a.text == "curves";
        app.dope_sheet.show_tab = true;
        break;
      }
      app.set_view_mode(a.text == "viewport" ? ViewMode::Viewport
                        : a.text == "graph"  ? ViewMode::Graph
                                             : ViewMode::Both);
      break;
    case UiActionKind::Screenshot:
      shot_ = a.text;
      frames_left_ = kScreenshotFrames;
      break;
    case UiActionKind::Recover:
      app.accept_recovery();
      break;
    case UiActionKind::Node:
      app.select_node(static_cast<NodeId>(a.number));
      break;
    case UiActionKind::Key: {
      const KeyChord chord = parse_key_chord(a.text);
      set_key_chord(chord, true);
      held_key_ = chord;
      frames_left_ = 1;  // the frame that sees it pressed
      break;
    }
    case UiActionKind::Type:
      // What a window system's character callback gives a focused field.
      ImGui::GetIO().AddInputCharactersUTF8(a.text.c_str());
      frames_left_ = 1;
      break;
    case UiActionKind::Menu:
      choose_file_menu_item(app, a.text);
      frames_left_ = 1;  // a dialog it asks for opens in the next frame
      break;
    case UiActionKind::Click:
      app.click_button(a.text);
      click_ = next_ - 1;
      frames_left_ = 1;  // the frame that draws the button
      break;
    case UiActionKind::Mouse:
      gesture_ = next_ - 1;
      // The frames that show where the targets are: as for a screenshot, windows that the
      // actions before opened are laid out in the first (and hidden in it, if they size
      // themselves), in place in the second.
      frames_left_ = kScreenshotFrames;
      break;
    case UiActionKind::KeyFromSim:
      key_from_simulation(app);
      break;
    case UiActionKind::Search:
      app.search_graph(a.text);
      break;
    case UiActionKind::Filter:
      app.graph_view.filter = {a.text == "share" ? EdgeFilter::By::Share : EdgeFilter::By::Weight,
                               a.text == "share" ? a.number / 100 : a.number};
      break;
    case UiActionKind::Route:
      app.graph_view.route.shown = true;
      break;
    case UiActionKind::PlayRoute:
      app.play_route();
      break;
    case UiActionKind::Tooltip:
      app.hover_node(static_cast<NodeId>(a.number));
      frames_left_ = 2;  // the tooltip asks for the posture, the next frame shows it
      break;
  }
}

void ScriptRunner::start_gesture(GuiApp& app, const UiAction& a) {
  try {
    std::vector<MousePoint> points;
    for (const MouseTarget& t : a.mouse.targets)
      points.push_back(find_mouse_target(t, app.frame_info));
    const std::vector<MouseState> frames = plan_mouse_frames(a.mouse, points, mouse_);
    mouse_frames_.assign(frames.begin(), frames.end());
  } catch (const std::invalid_argument& e) {
    fail(app, a, std::string("mouse: ") + e.what());
  }
}

void ScriptRunner::next_mouse_frame() {
  const MouseState next = mouse_frames_.front();
  mouse_frames_.pop_front();
  if (next.ctrl != mouse_.ctrl || next.shift != mouse_.shift || next.alt != mouse_.alt)
    hold_mouse_modifiers(next);
  mouse_ = next;
  frames_left_ = 1;
}

void ScriptRunner::choose_file_menu_item(GuiApp& app, const std::string& item) {
  // What menu_bar.cpp's File menu calls for each item.
  if (item == "new")
    app.new_document();
  else if (item == "open")
    app.ask_open();
  else if (item == "save")
    app.save_or_ask();
  else if (item == "save_as")
    app.ask_save_as();
  else if (item == "save_graph")
    app.ask_save_graph();
  else if (item == "quit")
    app.request_quit();
  else
    throw std::invalid_argument("menu: no item '" + item + "'");
}

void ScriptRunner::after_frame(GuiApp& app, GlContext& context) {
  if (frames_left_ == 0) return;
  if (--frames_left_ > 0 || shot_.empty()) return;
  const std::string path = std::move(shot_);
  shot_.clear();
  try {
    write_png(context.read_pixels(), path, 1);
    if (frame_info_) write_frame_info(app.frame_info, path + ".json");
    std::printf("wrote %s\n", path.c_str());
  } catch (const std::exception& e) {
    ++failures_;
    std::fprintf(stderr, "%s: cannot write screenshot: %s\n", path.c_str(), e.what());
  }
}

}  // namespace sg
