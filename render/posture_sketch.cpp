#include "render/posture_sketch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/robot/kinematics.h"
#include "keyframes/io/atomic_file.h"
#include "render/cairo_output.h"

namespace sg {

namespace {

struct Colour {
  double r, g, b;
};

// Left limbs blue, right limbs red, the rest dark grey: the paper's robot pictures show the
// body from one side, where the two sides are otherwise hard to tell apart.
Colour side_colour(const std::string& name) {
  if (name.rfind("l_", 0) == 0) return {0.15, 0.35, 0.85};
  if (name.rfind("r_", 0) == 0) return {0.85, 0.2, 0.15};
  return {0.2, 0.2, 0.2};
}

void caption(cairo_t* cr, const Node& node) {
  char text[64];
  std::snprintf(text, sizeof text, "node %zu   t = %.2f s", node.id, node.time);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 12);
  cairo_move_to(cr, 6, 15);
  cairo_show_text(cr, text);
}

void frame(cairo_t* cr, double w, double h) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, 0.5, 0.5, w - 1, h - 1);
  cairo_stroke(cr);
}

std::string image_path(const std::string& dir, NodeId id) {
  return (std::filesystem::path(dir) / ("posture_" + std::to_string(id) + ".png")).string();
}

struct Segment {
  Eigen::Vector3d a, b;
  Colour colour;
};

class StickFigure {
 public:
  StickFigure(const RobotModel& robot, const std::vector<std::string>& joint_names,
              const Eigen::Vector3d& root_rpy)
      : robot_(robot) {
    for (const std::string& name : joint_names) {
      const int j = robot.joint_index(name);
      if (j < 0) throw std::invalid_argument("the robot has no joint '" + name + "'");
      joint_of_angle_.push_back(j);
    }
    root_.setIdentity();
    root_.linear() = rotation_from_rpy(root_rpy.x(), root_rpy.y(), root_rpy.z());
    // One scale for every picture, from the robot's size in its zero posture (its height,
    // standing), so that the sketches of different nodes compare.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const Segment& s :
         segments(Eigen::VectorXd::Zero(robot.joints.size()), Eigen::Isometry3d::Identity())) {
      lo = lo.cwiseMin(s.a).cwiseMin(s.b);
      hi = hi.cwiseMax(s.a).cwiseMax(s.b);
    }
    pixels_per_metre_ = 0.8 * kPostureSketchPixels / std::max((hi - lo).maxCoeff(), 0.05);
  }

  std::vector<Segment> segments(const Eigen::VectorXd& q, const Eigen::Isometry3d& root) const {
    const std::vector<Eigen::Isometry3d> poses = forward_kinematics(robot_, q, root);
    std::vector<Segment> out;
    for (const RobotJoint& j : robot_.joints)
      out.push_back({poses[j.parent_link].translation(), poses[j.child_link].translation(),
                     side_colour(robot_.links[j.child_link].name)});
    for (std::size_t l = 0; l < robot_.links.size(); ++l)
      for (const CollisionShape& s : robot_.links[l].shapes)
        out.push_back({poses[l].translation(), poses[l] * s.origin.translation(),
                       side_colour(robot_.links[l].name)});
    return out;
  }

  void draw(cairo_t* cr, double w, double h, const Node& node) const {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot_.joints.size());
    for (std::size_t i = 0; i < joint_of_angle_.size() && i < std::size_t(node.angles.size()); ++i)
      q[joint_of_angle_[i]] = node.angles[i];
    const std::vector<Segment> segs = segments(q, root_);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Segment& s : segs) centre += s.a + s.b;
    centre /= 2.0 * segs.size();
    frame(cr, w, h);
    // Seen from the robot's right side: forward (+x) to the right, up (+z) up.
    auto to_screen = [&](const Eigen::Vector3d& p) {
      return std::pair{w / 2 + (p.x() - centre.x()) * pixels_per_metre_,
                       h / 2 + 8 - (p.z() - centre.z()) * pixels_per_metre_};
    };
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_width(cr, 3);
    for (const Segment& s : segs) {
      const auto [ax, ay] = to_screen(s.a);
      const auto [bx, by] = to_screen(s.b);
      cairo_set_source_rgb(cr, s.colour.r, s.colour.g, s.colour.b);
      cairo_move_to(cr, ax, ay);
      cairo_line_to(cr, bx, by);
      cairo_stroke(cr);
    }
    caption(cr, node);
  }

 private:
  RobotModel robot_;  // a copy: the provider may outlive the caller's model
  std::vector<int> joint_of_angle_;
  Eigen::Isometry3d root_;
  double pixels_per_metre_ = 1;
};

void draw_joint_bars(cairo_t* cr, double w, double h, const Node& node,
                     const std::vector<std::string>& joint_names) {
  frame(cr, w, h);
  const int n = static_cast<int>(node.angles.size());
  const double zero_y = h / 2 + 10, half = h / 2 - 26, left = 8,
               bar = (w - 2 * left) / std::max(n, 1);
  cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, left, zero_y);
  cairo_line_to(cr, w - left, zero_y);
  cairo_stroke(cr);
  for (int i = 0; i < n; ++i) {
    const double a = std::clamp(node.angles[i] / M_PI, -1.0, 1.0);  // +-180 deg fills the half
    const Colour c = side_colour(i < int(joint_names.size()) ? joint_names[i] : "");
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, left + i * bar + 1, zero_y, bar - 2, -a * half);
    cairo_fill(cr);
  }
  caption(cr, node);
}

PostureProvider writing_provider(std::string dir,
                                 std::function<void(cairo_t*, double, double, const Node&)> draw) {
  return [dir = std::move(dir), draw = std::move(draw)](const Node& node) {
    const std::string path = image_path(dir, node.id);
    write_file_atomically(
        path, cairo_png(kPostureSketchPixels, kPostureSketchPixels,
                        [&](cairo_t* cr, double w, double h) { draw(cr, w, h, node); }));
    return path;
  };
}

}  // namespace

PostureProvider stick_figure_postures(const RobotModel& robot,
                                      const std::vector<std::string>& joint_names,
                                      const Eigen::Vector3d& root_rpy, const std::string& dir) {
  auto figure = std::make_shared<StickFigure>(robot, joint_names, root_rpy);
  return writing_provider(dir, [figure](cairo_t* cr, double w, double h, const Node& node) {
    figure->draw(cr, w, h, node);
  });
}

PostureProvider joint_angle_postures(const std::vector<std::string>& joint_names,
                                     const std::string& dir) {
  return writing_provider(dir, [joint_names](cairo_t* cr, double w, double h, const Node& node) {
    draw_joint_bars(cr, w, h, node, joint_names);
  });
}

PostureProvider posture_sketches(const MotionGraph& graph, const RobotModel& robot,
                                 const std::string& dir) {
  const std::vector<std::string>& names = graph.metadata().joint_names;
  const bool robot_has_them = std::all_of(
      names.begin(), names.end(), [&](const std::string& n) { return robot.joint_index(n) >= 0; });
  if (robot_has_them) return stick_figure_postures(robot, names, graph.metadata().start_rpy, dir);
  return joint_angle_postures(names, dir);
}

}  // namespace sg
