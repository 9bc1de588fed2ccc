#include "app/gui/mouse_gesture.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace sg {

namespace {

constexpr std::size_t kNamesListed = 6;

std::string node_name(NodeId id) {
  std::string name = "node:";
  name += std::to_string(id);
  return name;
}

// A node drawn partly off the canvas is drawn, but the mouse finds it only by its centre.
bool on_canvas(const DrawnNode& n, const PanelRect& g) {
  return n.x >= g.x && n.y >= g.y && n.x <= g.x + g.w && n.y <= g.y + g.h;
}

// A graph node's bounding square, when its centre is on the canvas.
bool node_rect(const std::string& name, const FrameInfo& frame, PanelRect& rect) {
  if (name.rfind("node:", 0) != 0) return false;
  for (const DrawnNode& n : frame.nodes)
    if (on_canvas(n, frame.graph) && node_name(n.id) == name) {
      rect = {n.x - n.radius, n.y - n.radius, 2 * n.radius, 2 * n.radius};
      return true;
    }
  return false;
}

// "no 'key:3:knee' on screen; there are key:0:l_hip_pitch, key:0:l_hip_roll, ... (132)": the
// names of the same kind (the part before the first ':') first, else any.
std::string no_target(const MouseTarget& target, const FrameInfo& frame) {
  std::vector<std::string> all;
  for (const auto& [name, rect] : frame.widgets) all.push_back(name);
  for (const DrawnNode& n : frame.nodes)
    if (on_canvas(n, frame.graph)) all.push_back(node_name(n.id));
  std::string reason = "no '" + target.name + "' on screen";
  if (all.empty()) return reason + " (nothing is)";
  const std::size_t colon = target.name.find(':');
  std::vector<std::string> listed;
  if (colon != std::string::npos) {
    const std::string kind = target.name.substr(0, colon + 1);
    for (const std::string& name : all)
      if (name.rfind(kind, 0) == 0) listed.push_back(name);
  }
  if (listed.empty()) listed = all;
  reason += "; there are ";
  for (std::size_t i = 0; i < listed.size() && i < kNamesListed; ++i) {
    if (i > 0) reason += ", ";
    reason += listed[i];
  }
  if (listed.size() > kNamesListed) {
    reason += ", ... (";
    reason += std::to_string(listed.size());
    reason += ")";
  }
  return reason;
}

MousePoint lerp(MousePoint a, MousePoint b, float s) {
  return {a.x + (b.x - a.x) * s, a.y + (b.y - a.y) * s};
}

}  // namespace

MousePoint find_mouse_target(const MouseTarget& target, const FrameInfo& frame) {
  PanelRect r;
  if (const auto it = frame.widgets.find(target.name); it != frame.widgets.end())
    r = it->second;
  else if (!node_rect(target.name, frame, r))
    throw std::invalid_argument(no_target(target, frame));
  return {static_cast<float>(r.x + target.fx * r.w + target.dx),
          static_cast<float>(r.y + target.fy * r.h + target.dy)};
}

std::vector<MouseState> plan_mouse_frames(const MouseAction& a,
                                          const std::vector<MousePoint>& points,
                                          const MouseState& now) {
  MouseState s = now;
  s.active = true;
  s.wheel = s.wheel_h = 0;
  s.ctrl = a.ctrl;
  s.shift = a.shift;
  s.alt = a.alt;
  const auto button = static_cast<std::size_t>(a.button);
  std::vector<MouseState> frames;
  const auto at = [&](MousePoint p) {
    s.on_screen = true;
    s.at = p;
    frames.push_back(s);
  };
  const auto press = [&](bool down) {
    s.down[button] = down;
    frames.push_back(s);
  };
  // From where the pointer is, in steps; in one frame when it is off the window (or the
  // script has not used it yet).
  const auto move_to = [&](MousePoint p) {
    if (!s.on_screen) {
      at(p);
      return;
    }
    const MousePoint from = s.at;
    for (int i = 1; i <= kMouseMoveFrames; ++i)
      at(lerp(from, p, static_cast<float>(i) / kMouseMoveFrames));
  };
  switch (a.verb) {
    case MouseVerb::Move:
      move_to(points.at(0));
      break;
    case MouseVerb::Click:
      at(points.at(0));
      press(true);
      press(false);
      break;
    case MouseVerb::Double:
      at(points.at(0));
      press(true);
      press(false);
      press(true);
      press(false);
      break;
    case MouseVerb::Drag:
      at(points.at(0));
      press(true);
      move_to(points.at(1));
      press(false);
      break;
    case MouseVerb::Down:
      at(points.at(0));
      press(true);
      break;
    case MouseVerb::Up:
      if (a.button_given)
        s.down[button] = false;
      else
        s.down = {};
      frames.push_back(s);
      break;
    case MouseVerb::Wheel:
    case MouseVerb::HWheel:
      at(points.at(0));
      (a.verb == MouseVerb::Wheel ? s.wheel : s.wheel_h) = static_cast<float>(a.steps);
      frames.push_back(s);
      break;
    case MouseVerb::Leave:
      s.on_screen = false;
      frames.push_back(s);
      break;
  }
  return frames;
}

}  // namespace sg
