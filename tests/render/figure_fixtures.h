// Small hand-made graphs and pixel helpers for the figure tests.
//
// ring(): six offline nodes of a periodic motion (period 1.2 s) at 0, 0.2, ... 1.0 s, joined
// 0 -> 1 -> ... -> 5 -> 0, angles far apart so no two share a hypercube. trace_of_ring(): its
// replay trace with nodes 0-3 visited, 4 and 5 not, and two online-only states (6 near node 1,
// 7 near node 2) joined by online edges 1 -> 6 -> 7 -> 2.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>

#include "core/graph/motion_graph.h"
#include "core/graph/replay_trace.h"
#include "render/image.h"

namespace sg::test {

inline GraphMetadata ring_metadata() {
  GraphMetadata m;
  m.motion_name = "ring";
  m.joint_names = {"l_hip", "r_hip"};
  m.encoder_sigma = Eigen::VectorXd::Constant(2, 1.0 / 3.0);  // 3 sigma = 1 rad
  m.fsr_sigma = Eigen::VectorXd(0);
  m.time_scale = 1.0;
  m.period = 1.2;
  m.sample_period = 0.01;
  m.dwell_bin_width = 0.01;
  m.executions = 1;
  return m;
}

inline SensoryState state(double a, double b, double t) {
  return {Eigen::Vector2d(a, b), Eigen::VectorXd(0), t};
}

inline MotionGraph ring() {
  MotionGraph g(ring_metadata());
  for (int i = 0; i < 6; ++i) {
    const double angle = 2 * M_PI * i / 6;
    g.add_node(state(10 * std::cos(angle), 10 * std::sin(angle), 0.2 * i), 0.2 * i, 0,
               Origin::Offline);
  }
  for (NodeId i = 0; i < 6; ++i) {
    const EdgeId e = g.add_edge(i, (i + 1) % 6, Origin::Offline);
    g.edge(e).weight = 3 + static_cast<std::int64_t>(i);
    g.edge(e).dwell.add(2, g.edge(e).weight);
  }
  return g;
}

inline MotionGraph trace_of_ring(const MotionGraph& offline) {
  MotionGraph t = make_trace_graph(offline);
  for (NodeId i = 0; i < 4; ++i) t.node(i).visits = 2;
  for (NodeId i = 0; i < 3; ++i) {
    t.edge(*t.find_edge(i, i + 1)).weight = 1;
    t.edge(*t.find_edge(i, i + 1)).dwell.add(2, 1);
  }
  const Node& n1 = offline.node(1);
  const Node& n2 = offline.node(2);
  const NodeId a =
      t.add_node(state(n1.angles[0] + 2.5, n1.angles[1], n1.time + 0.05), 9.0, 0, Origin::Online);
  const NodeId b =
      t.add_node(state(n2.angles[0] + 2.5, n2.angles[1], n2.time + 0.05), 9.1, 0, Origin::Online);
  for (auto [from, to] : {std::pair{NodeId{1}, a}, std::pair{a, b}, std::pair{b, NodeId{2}}}) {
    const EdgeId e = t.add_edge(from, to, Origin::Online);
    t.edge(e).weight = 1;
    t.edge(e).dwell.add(3, 1);
  }
  return t;
}

struct Hsv {
  double h = 0, s = 0, v = 0;  // [0, 1]
};

inline Hsv hsv_of(std::array<std::uint8_t, 4> px) {
  const double r = px[0] / 255.0, g = px[1] / 255.0, b = px[2] / 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  Hsv out{0, mx > 0 ? d / mx : 0, mx};
  if (d <= 0) return out;
  double h = mx == r ? std::fmod((g - b) / d, 6.0) : mx == g ? (b - r) / d + 2 : (r - g) / d + 4;
  h /= 6.0;
  out.h = h < 0 ? h + 1 : h;
  return out;
}

// Distance between two hues around the circle.
inline double hue_distance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

inline std::array<std::uint8_t, 4> pixel(const Image& im, double x, double y) {
  return im.at(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
}

// The cairo plots put bars and markers on whole pixels: tests find them by exact colour.
inline bool has_colour(const std::array<std::uint8_t, 4>& px, unsigned rgb) {
  return px[0] == ((rgb >> 16) & 0xff) && px[1] == ((rgb >> 8) & 0xff) && px[2] == (rgb & 0xff);
}

// A fresh folder under the system temp dir, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("sg_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace sg::test
