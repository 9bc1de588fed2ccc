// The desktop app on the headless platform (OSMesa), driven one frame at a time in the order
// the desktop loop runs it, for tests and benchmarks that look inside the app between frames.
// The built-in robot, with assets/motions/crawl.json open. Needs SG_SOURCE_DIR.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "app/gui/gui_app.h"
#include "app/gui/headless_platform.h"
#include "app/gui/imgui_session.h"
#include "core/robot/robot_loader.h"

namespace sg::test {

struct HeadlessApp {
  HeadlessPlatform platform;
  ImGuiSession imgui{platform, ""};
  GuiApp app;

  HeadlessApp(int width, int height)
      : platform(width, height),
        app(std::make_shared<const RobotModel>(
                load_robot(source_file("assets/robot/humanoid22.urdf"))),
            AppSettings{}, true) {
    app.open(source_file("assets/motions/crawl.json"));
  }

  // ImGui frame, panels, the offscreen pictures, ImGui's draw, glFinish.
  void frame() {
    imgui.begin_frame();
    app.frame(platform);
    imgui.end_frame();
    app.render_offscreen();
    imgui.draw_frame();
    platform.present();  // glFinish: the frame is really drawn
  }

  // A path as a filesystem path: GCC 12 warns falsely (-Warray-bounds) on std::string's
  // operator+ with a literal once a test is compiled in a unity batch.
  static std::string source_file(const char* relative) {
    return (std::filesystem::path(SG_SOURCE_DIR) / relative).string();
  }
};

}  // namespace sg::test
