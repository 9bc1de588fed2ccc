// `sensegraph gui`: the desktop app's frame loop, in a GLFW window or headless through
// OSMesa, optionally driven by a script (script_runner.h).
#pragma once

#include <string>
#include <vector>

namespace sg {

struct GuiOptions {
  std::vector<std::string> files;  // motions and graphs to open, in order
  bool headless = false;
  std::string script;         // "" = none
  std::string screenshot;     // written after the script (or after a few frames)
  int width = 0, height = 0;  // 0: the settings' window size (headless: 1280 x 800)
  bool frame_info = false;    // "<shot>.json" beside every screenshot
  std::string robot;          // URDF; "" = the built-in robot
  // Autosave interval for this session (0: the settings' autosave_seconds); not kept in the
  // settings, so a test or a one-off session does not change the user's choice.
  double autosave_seconds = 0;
};

// Runs the app until the window closes (or, with a script or headless, until the script and
// the screenshot are done). Returns the exit code: 0, or 2 when a file, a script action or a
// screenshot failed. Throws InputError for a bad script or robot before anything opens.
int run_gui(const GuiOptions& options);

}  // namespace sg
