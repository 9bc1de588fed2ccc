// sensegraph gui [FILES...] [--headless] [--script S] [--screenshot PNG] [--size WxH]: the
// desktop app (app/gui/), or the same UI rendered offscreen and driven by a script.
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/gui/gui_main.h"
#include "keyframes/io/input_error.h"

namespace sg {

namespace {

const std::vector<OptionSpec> kOptions = {
    {"headless", false, "", "no window: render the UI offscreen (OSMesa), for scripts and CI"},
    {"script", true, "S", "run the UI script S (docs/gui_script.md), then quit"},
    {"screenshot", true, "PNG", "write the last frame as PNG before quitting"},
    {"size", true, "WxH",
     "window or offscreen size in pixels (default 1440x900, headless 1280x800)"},
    {"frame-info", false, "",
     "with each screenshot also write PNG.json: panel rectangles and graph nodes drawn"},
    {"robot", true, "URDF", "robot file (default: the built-in humanoid22)"},
    {"autosave-seconds", true, "S",
     "autosave unsaved edits every S seconds (default: the settings, 5)"},
};

void parse_size(const std::string& text, int& w, int& h) {
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%dx%d%n", &w, &h, &consumed) != 2 ||
      consumed != static_cast<int>(text.size()) || w < 320 || h < 240 || w > 8192 || h > 8192)
    throw InputError("sensegraph gui", 0,
                     "--size must be WxH, 320x240 to 8192x8192 pixels, got '" + text + "'");
}

}  // namespace

int cmd_gui(const Arguments& argv) {
  CliArgs args("gui", argv, kOptions);
  if (args.help_requested()) {
    std::printf("%s",
                format_help("sensegraph gui [FILES...] [--headless] [--script S] "
                            "[--screenshot PNG] [--size WxH]",
                            "The desktop app: key-frame editor, simulation, graph recording and "
                            "replay in one window\n(docs/app.md). FILES are motions or graphs to "
                            "open. With --headless the same UI renders\noffscreen; a script "
                            "drives it (docs/gui_script.md). Exit code 2 when a file or a\nscript "
                            "action failed.",
                            kOptions)
                    .c_str());
    return 0;
  }
  GuiOptions o;
  o.files = args.positional();
  o.headless = args.has("headless");
  o.script = args.get("script");
  o.screenshot = args.get("screenshot");
  o.frame_info = args.has("frame-info");
  o.robot = args.get("robot");
  if (args.has("size")) parse_size(args.get("size"), o.width, o.height);
  if (args.has("autosave-seconds")) {
    o.autosave_seconds = args.get_double("autosave-seconds", 0);
    if (!(o.autosave_seconds >= 0.1 && o.autosave_seconds <= 86400))
      throw InputError("sensegraph gui", 0, "--autosave-seconds must be 0.1 to 86400 seconds");
  }
  if (o.headless && o.script.empty() && o.screenshot.empty())
    throw InputError("sensegraph gui", 0,
                     "--headless needs --script or --screenshot (there is no one to look)");
  return run_gui(o);
}

}  // namespace sg
