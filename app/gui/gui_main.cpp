#include "app/gui/gui_main.h"

#include <cstdio>
#include <memory>
#include <optional>

#include "app/gui/glfw_platform.h"
#include "app/gui/gui_app.h"
#include "app/gui/headless_platform.h"
#include "app/gui/imgui_session.h"
#include "app/gui/script_runner.h"
#include "core/robot/robot_loader.h"

namespace sg {

namespace {

constexpr int kHeadlessWidth = 1280, kHeadlessHeight = 800;

}  // namespace

int run_gui(const GuiOptions& o) {
  // Everything that can be wrong with the input is found before a window opens.
  auto robot = std::make_shared<const RobotModel>(
      load_robot(o.robot.empty() ? builtin_robot_path() : o.robot));
  std::optional<ScriptRunner> script;
  if (!o.script.empty()) script.emplace(load_ui_script(o.script), o.script, o.frame_info);
  if (!script && (o.headless || !o.screenshot.empty()))
    script.emplace(std::vector<UiAction>{}, "", o.frame_info);
  if (script && !o.screenshot.empty()) script->add_final_screenshot(o.screenshot);

  // Settings and window layout belong to interactive sessions only.
  const bool keep_settings = !o.headless && !script;
  const std::filesystem::path config = config_folder();
  std::string settings_problem;
  AppSettings settings = keep_settings && !config.empty()
                             ? AppSettings::load(config / "settings.json", &settings_problem)
                             : AppSettings{};
  const double stored_autosave_seconds = settings.autosave_seconds;
  if (o.autosave_seconds > 0) settings.autosave_seconds = o.autosave_seconds;
  const int width = o.width ? o.width : (o.headless ? kHeadlessWidth : settings.window_width);
  const int height = o.height ? o.height : (o.headless ? kHeadlessHeight : settings.window_height);

  std::unique_ptr<Platform> platform;
  if (o.headless)
    platform = std::make_unique<HeadlessPlatform>(width, height);
  else
    platform = std::make_unique<GlfwPlatform>(width, height, "sensegraph");
  std::string ini;
  if (keep_settings && !config.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(config, ec);
    ini = (config / "imgui.ini").string();
  }
  int failures = 0;
  {
    ImGuiSession imgui(*platform, ini);
    // A scripted window runs its jobs as fast as possible too: the script waits on them.
    GuiApp app(robot, settings, o.headless || script.has_value());
    if (!settings_problem.empty()) app.post(settings_problem, true);
    for (const std::string& f : o.files)
      if (!app.open_reporting(f)) {
        ++failures;
        if (!o.headless) std::fprintf(stderr, "%s\n", app.messages.log().back().text.c_str());
      }
    // The canonical ImGui frame order (imgui_session.h), with the script's actions between
    // frames and the viewport's offscreen pass after ImGui::Render.
    for (;;) {
      platform->poll_events();
      for (const std::string& f : platform->take_dropped_files()) app.open_reporting(f);
      if (script) {
        script->before_frame(app);
        if (script->done()) break;
      }
      imgui.begin_frame(script ? &script->mouse() : nullptr);
      app.frame(*platform);
      imgui.end_frame();
      app.render_offscreen();
      imgui.draw_frame();
      if (script) script->after_frame(app, platform->context());
      platform->present();
      if (app.quit_requested()) break;
    }
    if (script) failures += script->failures();
    if (keep_settings && !config.empty()) {
      AppSettings s = app.current_settings();
      s.autosave_seconds = stored_autosave_seconds;
      if (auto* window = dynamic_cast<GlfwPlatform*>(platform.get()))
        window->window_size(s.window_width, s.window_height);
      try {
        s.save(config / "settings.json");
      } catch (const std::exception& e) {
        std::fprintf(stderr, "sensegraph gui: settings not saved: %s\n", e.what());
      }
    }
  }
  return failures ? 2 : 0;
}

}  // namespace sg
