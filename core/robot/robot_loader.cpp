#include "core/robot/robot_loader.h"

#include <console_bridge/console.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>

#include "core/robot/mesh_file.h"
#include "core/robot/robot_side_file.h"
#include "core/robot/urdf_structure_check.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/input_file.h"

namespace sg {

namespace {

// urdfdom reports problems through console_bridge, with its own source locations; capture
// the text instead so the user sees one "file:line: reason" line from us.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty())
      first_error = text;
  }
  std::string first_error;
};

std::mutex console_bridge_mutex;  // console_bridge's handler is process-wide

// Installs a handler for its scope and puts the previous one back however the scope ends: an
// exception that is not a std::exception would otherwise leave console_bridge pointing at a
// handler that no longer exists.
class ScopedOutputHandler {
 public:
  explicit ScopedOutputHandler(console_bridge::OutputHandler* handler) {
    console_bridge::useOutputHandler(handler);
  }
  ~ScopedOutputHandler() { console_bridge::restorePreviousOutputHandler(); }
  ScopedOutputHandler(const ScopedOutputHandler&) = delete;
  ScopedOutputHandler& operator=(const ScopedOutputHandler&) = delete;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

// A link's mass properties in its own frame.
struct MassProps {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com
};

MassProps mass_of(const urdf::Link& link) {
  MassProps m;
  if (!link.inertial) return m;
  const urdf::Inertial& in = *link.inertial;
  const Eigen::Isometry3d frame = to_isometry(in.origin);
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  m.mass = in.mass;
  m.com = frame.translation();
  m.inertia = frame.linear() * i * frame.linear().transpose();
  return m;
}

// Adds b (expressed in a's frame through t) to a: masses add, the centre of mass moves, and the
// inertias combine by the parallel-axis theorem.
MassProps combine(const MassProps& a, const MassProps& b, const Eigen::Isometry3d& t) {
  MassProps out;
  out.mass = a.mass + b.mass;
  if (out.mass <= 0) return a;
  const Eigen::Vector3d b_com = t * b.com;
  out.com = (a.mass * a.com + b.mass * b_com) / out.mass;
  auto shifted = [&](const Eigen::Matrix3d& i, double m, const Eigen::Vector3d& d) {
    return i + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  out.inertia = shifted(a.inertia, a.mass, a.com - out.com) +
                shifted(t.linear() * b.inertia * t.linear().transpose(), b.mass, b_com - out.com);
  return out;
}

struct Converter {
  const urdf::ModelInterface& urdf;
  const UrdfOutline& outline;
  const std::string& file;
  const ResourceSearch& search;
  RobotModel model;
  // Mesh files already read, by resolved path and scale: links often share one.
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const TriangleMesh>>
      meshes;
  std::vector<MassProps> mass;  // per output link, accumulated over merged links

  struct Pending {
    int parent_link;
    const urdf::Joint* joint;
    Eigen::Isometry3d origin;
  };
  std::vector<Pending> pending;

  // Adds the shapes of urdf link `src` to output link `dst`, src's frame being `t` in dst's
  // frame.
  // A <mesh> collision: its file found (resource_path.h) and read (mesh_file.h); `line` is the
  // <mesh> element's.
  void load_mesh(CollisionShape& s, const urdf::Mesh& m, const std::string& link, int line) {
    const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
    if (!scale.allFinite() || (scale.array() <= 0).any())
      throw InputError(file, line, "link '" + link + "': mesh scale must be positive");
    try {
      const ResolvedResource where = resolve_resource(m.filename, search);
      if (!where.note.empty()) model.warnings.push_back("link '" + link + "': " + where.note);
      auto& cached = meshes[{where.path, {scale.x(), scale.y(), scale.z()}}];
      if (!cached) cached = std::make_shared<const TriangleMesh>(read_mesh_file(where.path, scale));
      s.kind = CollisionShape::Kind::Mesh;
      s.mesh = cached;
      s.mesh_file = where.path;
      s.size = cached->upper - cached->lower;
    } catch (const ResourceNotFound& e) {
      throw InputError(file, line, "link '" + link + "': " + e.what());
    } catch (const MeshFileError& e) {
      throw InputError(file, line, "link '" + link + "': " + e.what());
    }
  }

  // The geometry of a <collision> or <visual> (`what`) into s: kind, size, mesh. `line` is the
  // element's.
  void set_geometry(CollisionShape& s, const urdf::Geometry& g, const std::string& link, int line,
                    const std::string& what) {
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        s.kind = CollisionShape::Kind::Box;
        s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& b = static_cast<const urdf::Sphere&>(g);
        s.kind = CollisionShape::Kind::Sphere;
        s.size = Eigen::Vector3d(b.radius, 0, 0);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& b = static_cast<const urdf::Cylinder&>(g);
        s.kind = CollisionShape::Kind::Cylinder;
        s.size = Eigen::Vector3d(b.radius, 0, b.length);
        break;
      }
      case urdf::Geometry::MESH:
        load_mesh(s, static_cast<const urdf::Mesh&>(g), link, line);
        break;
      default:
        throw InputError(file, outline.link_line.at(link),
                         "link '" + link + "': unsupported " + what + " geometry");
    }
    if (!s.size.allFinite() || (s.size.array() < 0).any() || s.size.maxCoeff() <= 0)
      throw InputError(file, line,
                       "link '" + link + "': " + what + " shape with a non-positive size");
  }

  void add_shapes(int dst, const urdf::Link& src, const Eigen::Isometry3d& t) {
    int index = 0;
    const std::vector<int>& lines = outline.collision_lines.at(src.name);
    const size_t first_shape = model.links[dst].shapes.size();
    for (size_t k = 0; k < src.collision_array.size(); ++k) {
      const urdf::CollisionSharedPtr& c = src.collision_array[k];
      if (!c || !c->geometry) continue;
      const int line = k < lines.size() ? lines[k] : outline.link_line.at(src.name);
      CollisionShape s;
      s.origin = t * to_isometry(c->origin);
      s.name = src.name + "_" + std::to_string(index++);
      set_geometry(s, *c->geometry, src.name, line, "collision");
      model.links[dst].shapes.push_back(s);
    }
    add_visuals(dst, src, t, first_shape);
  }

  // The <visual> geometry of urdf link `src`, which only the renderer reads (RobotLink::visuals).
  // A part without a usable <visual> is drawn as its collision shapes (those from first_shape
  // on), so a link merged from several parts is drawn whole. A visual that does not load (a
  // mesh missing, say) is a warning, not an error: it changes no simulated number.
  void add_visuals(int dst, const urdf::Link& src, const Eigen::Isometry3d& t, size_t first_shape) {
    std::vector<CollisionShape> visuals;
    try {
      for (const urdf::VisualSharedPtr& v : src.visual_array) {
        if (!v || !v->geometry) continue;
        CollisionShape s;
        s.origin = t * to_isometry(v->origin);
        s.name = v->name;
        set_geometry(s, *v->geometry, src.name, outline.link_line.at(src.name), "visual");
        visuals.push_back(s);
      }
    } catch (const InputError& e) {
      model.warnings.push_back(std::string(e.what()) + " (drawn as its collision shapes)");
      visuals.clear();
    }
    std::vector<CollisionShape>& out = model.links[dst].visuals;
    if (visuals.empty()) {
      const std::vector<CollisionShape>& shapes = model.links[dst].shapes;
      out.insert(out.end(), shapes.begin() + static_cast<std::ptrdiff_t>(first_shape),
                 shapes.end());
    } else {
      out.insert(out.end(), visuals.begin(), visuals.end());
    }
  }

  // Adds the shapes and mass of urdf link `root` to output link `dst` and follows its fixed
  // joints, merging the links below them too; revolute and continuous joints start new output
  // links (queued in `pending`). Depth first in the order of each link's child joints, with an
  // explicit stack: a long chain of fixed joints would overflow the call stack. An entry is
  // either a link to merge or an actuated joint to queue, so the queue keeps the order of a
  // recursive walk.
  void absorb(int dst, const urdf::Link& root, const Eigen::Isometry3d& root_t) {
    struct Visit {
      const urdf::Link* link;    // to merge, or null for
      const urdf::Joint* joint;  // an actuated joint to queue
      Eigen::Isometry3d t;       // the link's (or the joint's) frame in dst's frame
    };
    std::vector<Visit> stack{{&root, nullptr, root_t}};
    while (!stack.empty()) {
      const Visit v = stack.back();
      stack.pop_back();
      if (!v.link) {
        pending.push_back({dst, v.joint, v.t});
        continue;
      }
      const urdf::Link& src = *v.link;
      mass[dst] = combine(mass[dst], mass_of(src), v.t);
      add_shapes(dst, src, v.t);
      const std::size_t first_child = stack.size();
      for (const urdf::JointSharedPtr& j : src.child_joints) {
        const Eigen::Isometry3d child_t = v.t * to_isometry(j->parent_to_joint_origin_transform);
        if (j->type == urdf::Joint::FIXED) {
          stack.push_back({urdf.getLink(j->child_link_name).get(), nullptr, child_t});
        } else {
          stack.push_back({nullptr, j.get(), child_t});
        }
      }
      std::reverse(stack.begin() + static_cast<std::ptrdiff_t>(first_child), stack.end());
    }
  }

  int add_link(const std::string& name) {
    model.links.push_back(RobotLink{name, 0, {}, {}, {}, {}, -1});
    mass.emplace_back();
    return static_cast<int>(model.links.size()) - 1;
  }

  void convert() {
    model.name = urdf.getName();
    model.source_file = file;
    const urdf::LinkConstSharedPtr root = urdf.getRoot();
    absorb(add_link(root->name), *root, Eigen::Isometry3d::Identity());
    std::map<std::string, RobotJoint> by_name;
    // Breadth-first over actuated joints; the output joint order is the document order.
    for (size_t k = 0; k < pending.size(); ++k) {
      const Pending p = pending[k];
      const urdf::Joint& j = *p.joint;
      const int line = outline.joint_line.at(j.name);
      RobotJoint rj;
      rj.name = j.name;
      rj.parent_link = p.parent_link;
      rj.origin = p.origin;
      rj.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
      // stableNorm: a finite axis such as (1e308, 1, 0) overflows the plain norm's squares
      // and would normalise to zero (found by fuzz_robot_urdf).
      const double axis_norm = rj.axis.allFinite() ? rj.axis.stableNorm() : 0.0;
      if (!(axis_norm >= 1e-9) || !std::isfinite(axis_norm))
        throw InputError(file, line, "joint '" + j.name + "' has a zero or invalid axis");
      rj.axis /= axis_norm;
      rj.limited = j.type == urdf::Joint::REVOLUTE;
      if (j.limits) {
        rj.lower = j.limits->lower;
        rj.upper = j.limits->upper;
        if (j.limits->effort > 0) rj.servo.max_torque = j.limits->effort;
        if (j.limits->velocity > 0) rj.servo.max_speed = j.limits->velocity;
      }
      if (rj.limited && !(rj.lower < rj.upper))
        throw InputError(file, line,
                         "joint '" + j.name + "': lower limit must be below the upper limit");
      const urdf::LinkConstSharedPtr child = urdf.getLink(j.child_link_name);
      rj.child_link = add_link(child->name);
      absorb(rj.child_link, *child, Eigen::Isometry3d::Identity());
      by_name.emplace(rj.name, std::move(rj));
    }
    // Joints in document order; links keep their breadth-first order (parents first).
    for (const std::string& name : outline.joint_order) {
      const auto it = by_name.find(name);
      if (it == by_name.end()) continue;  // a joint below a link urdfdom did not reach
      model.joints.push_back(std::move(it->second));
    }
    for (size_t i = 0; i < model.joints.size(); ++i)
      model.links[model.joints[i].child_link].parent_joint = static_cast<int>(i);
    for (size_t i = 0; i < model.links.size(); ++i) {
      RobotLink& l = model.links[i];
      const MassProps& m = mass[i];
      l.mass = m.mass;
      l.com = m.com;
      l.inertia = m.inertia;
      if (!(l.mass > 0)) {
        // ODE bodies need a positive mass; URDFs often leave marker links massless.
        l.mass = 1e-3;
        l.inertia = Eigen::Matrix3d::Identity() * 1e-7;
        model.warnings.push_back("link '" + l.name + "' has no mass: using 1 g");
      }
      const double min_diag = l.inertia.diagonal().minCoeff();
      if (!(min_diag > 0)) {
        l.inertia += Eigen::Matrix3d::Identity() * 1e-7;
        model.warnings.push_back("link '" + l.name + "' has a singular inertia: regularised");
      }
      if (!l.inertia.allFinite() || !l.com.allFinite())
        throw InputError(file, outline.link_line.at(l.name),
                         "link '" + l.name + "' has a non-finite inertial");
    }
    if (model.joints.empty())
      throw InputError(file, 1, "robot has no revolute or continuous joints");
  }
};

// A name for a one-line message: control characters and bytes outside ASCII as \xNN.
std::string printable(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      static const char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 15];
    }
  }
  return out;
}

const char* joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "other";
  }
}

// The structure check reads the XML with tinyxml2 (which keeps line numbers), urdfdom with
// TinyXML 1, and the two differ in corner cases: carriage returns and other whitespace in
// attribute values, entities, encodings. Everything checked on the first reading only holds
// for the robot urdfdom built if both saw the same links and joints, so insist on that;
// otherwise a joint could be dropped silently or a name lookup fail.
void check_same_robot(const UrdfOutline& outline, const urdf::ModelInterface& urdf,
                      const std::string& file) {
  const std::string advice = " (the XML readers disagree on it; use plain characters in names)";
  for (const auto& [name, line] : outline.link_line) {
    if (!urdf.getLink(name))
      throw InputError(file, line, "link '" + printable(name) + "' is read differently" + advice);
  }
  for (const auto& [name, line] : outline.joint_line) {
    const auto it = urdf.joints_.find(name);
    if (it == urdf.joints_.end() || !it->second)
      throw InputError(file, line, "joint '" + printable(name) + "' is read differently" + advice);
    const urdf::Joint& j = *it->second;
    const UrdfOutline::JointOutline& o = outline.joints.at(name);
    if (j.parent_link_name != o.parent || j.child_link_name != o.child ||
        joint_type_name(j.type) != o.type) {
      throw InputError(file, line,
                       "joint '" + printable(name) +
                           "': its type, parent or child is read "
                           "differently" +
                           advice);
    }
  }
  // Names urdfdom has beyond those: elements the first reading did not see at all.
  if (urdf.links_.size() != outline.link_line.size() ||
      urdf.joints_.size() != outline.joint_line.size()) {
    throw InputError(file, 0,
                     "urdfdom reads " + std::to_string(urdf.links_.size()) + " links and " +
                         std::to_string(urdf.joints_.size()) + " joints, the structure check " +
                         std::to_string(outline.link_line.size()) + " and " +
                         std::to_string(outline.joint_line.size()) + advice);
  }
}

std::string shortest_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// What a robot without a side file gets, from the defaults themselves (robot_model.h).
std::string default_parameters_text() {
  const ServoParams s;
  const SensorModel m;
  std::string t = "default parameters: servos kp ";
  t += shortest_number(s.kp) + " N m/rad, ki " + shortest_number(s.ki) + ", kd " +
       shortest_number(s.kd);
  t += " N m s/rad, gearbox friction " + shortest_number(s.friction);
  t += " N m, stall torque and no-load speed from each joint's <limit effort velocity> (else ";
  t += shortest_number(s.max_torque) + " N m, " + shortest_number(s.max_speed) +
       " rad/s); encoder sigma ";
  t += shortest_number(m.encoder_sigma) + " rad, FSR sigma " + shortest_number(m.fsr_sigma) +
       " N, FSR time ";
  t += "constant " + shortest_number(m.fsr_time_constant) +
       " s; one touch sensor per collision shape";
  return t;
}

}  // namespace

RobotModel parse_robot_urdf(const std::string& text, const std::string& file,
                            const RobotSizeLimits& limits, const ResourceSearch& search) {
  const UrdfOutline outline = check_urdf_structure(text, file, limits);
  urdf::ModelInterfaceSharedPtr parsed;
  std::string urdf_error;
  {
    std::lock_guard<std::mutex> lock(console_bridge_mutex);
    CapturingOutput capture;
    {
      const ScopedOutputHandler installed(&capture);
      try {
        parsed = urdf::parseURDF(text);
      } catch (const std::exception& e) {
        capture.first_error = e.what();
      }
    }
    urdf_error = capture.first_error;
  }
  if (!parsed) {
    throw InputError(file, 0,
                     "urdfdom rejected the file: " +
                         (urdf_error.empty() ? std::string("unknown reason") : urdf_error));
  }
  check_same_robot(outline, *parsed, file);
  Converter c{*parsed, outline, file, search, {}, {}, {}, {}};
  c.convert();
  c.model.warnings.insert(c.model.warnings.begin(), outline.warnings.begin(),
                          outline.warnings.end());
  return std::move(c.model);
}

RobotModel load_robot(const std::string& urdf_path, const std::string& side_file_path,
                      const std::vector<std::string>& package_path) {
  ResourceSearch search{std::filesystem::path(urdf_path).parent_path(), package_path};
  for (const std::string& dir : ros_package_path()) search.package_path.push_back(dir);
  RobotModel model = parse_robot_urdf(read_input_file(urdf_path), urdf_path, {}, search);
  std::string side = side_file_path;
  if (side.empty()) {
    std::filesystem::path p(urdf_path);
    p.replace_extension(".json");
    side = p.string();
    if (!std::filesystem::exists(side)) {
      model.warnings.push_back("no side file " + side + ": " + default_parameters_text());
      return model;
    }
  }
  apply_side_file(model, side);
  model.side_file = side;
  return model;
}

std::string builtin_robot_path() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path();
         dir = dir.parent_path()) {
      candidates.push_back(dir / "assets/robot/humanoid22.urdf");
      candidates.push_back(dir / "share/sensegraph/assets/robot/humanoid22.urdf");
    }
  }
#ifdef SG_SOURCE_DIR_FOR_ASSETS
  candidates.push_back(fs::path(SG_SOURCE_DIR_FOR_ASSETS) / "assets/robot/humanoid22.urdf");
#endif
  for (const fs::path& c : candidates)
    if (fs::exists(c)) return c.string();
  return "assets/robot/humanoid22.urdf";
}

}  // namespace sg
