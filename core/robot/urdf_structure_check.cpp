#include "core/robot/urdf_structure_check.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <string_view>

#include "core/robot/urdf_number_check.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/json_document.h"

namespace sg {

namespace {

using tinyxml2::XMLElement;

// child link -> parent link; std::less<> lets the cycle walk look names up as string_views.
using ParentOf = std::map<std::string, std::string, std::less<>>;

std::string attr(const XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? std::string(v) : std::string();
}

// Phase 1: the robot's size, counted on the text before it is parsed (a DOM of a large file
// costs ten times its size in memory): <link> and <joint> elements directly inside the root
// element and <collision> elements directly inside a <link>. A light scan of the tags that
// skips comments, CDATA, processing instructions and declarations and respects quoted
// attribute values; the first element beyond a limit is the line reported. On malformed XML
// the counts may be off, and the parse below reports the XML's problem.
void check_size(const std::string& text, const RobotSizeLimits& limits, const std::string& file) {
  const std::string limit_text = " (sensegraph simulates robots of up to " +
                                 std::to_string(limits.max_links) + " links, " +
                                 std::to_string(limits.max_joints) + " joints and " +
                                 std::to_string(limits.max_collision_shapes) +
                                 " collision shapes; docs/errors.md, \"Limits\")";
  auto too_many = [&](int line, int limit, const char* what) {
    return InputError(file, line,
                      "the robot has more than " + std::to_string(limit) + " " + what + limit_text);
  };
  const std::string_view t = text;
  int line = 1, depth = 0, links = 0, joints = 0, shapes = 0;
  bool in_link = false;  // inside a <link> directly under the root element
  // Moves to just past `end` from `from`, counting lines; false when `end` is missing.
  auto skip_past = [&](size_t& at, std::string_view end) {
    const size_t found = t.find(end, at);
    const size_t stop = found == std::string_view::npos ? t.size() : found + end.size();
    line += static_cast<int>(std::count(t.begin() + static_cast<std::ptrdiff_t>(at),
                                        t.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    at = stop;
    return found != std::string_view::npos;
  };
  for (size_t at = 0; at < t.size();) {
    const size_t open = t.find('<', at);
    if (open == std::string_view::npos) break;
    line += static_cast<int>(std::count(t.begin() + static_cast<std::ptrdiff_t>(at),
                                        t.begin() + static_cast<std::ptrdiff_t>(open), '\n'));
    at = open;
    const std::string_view rest = t.substr(at);
    if (rest.starts_with("<!--")) {
      if (!skip_past(at, "-->")) return;
    } else if (rest.starts_with("<![CDATA[")) {
      if (!skip_past(at, "]]>")) return;
    } else if (rest.starts_with("<?")) {
      if (!skip_past(at, "?>")) return;
    } else if (rest.starts_with("<!")) {
      if (!skip_past(at, ">")) return;
    } else if (rest.starts_with("</")) {
      if (--depth == 1) in_link = false;
      if (!skip_past(at, ">")) return;
    } else {
      const int tag_line = line;
      size_t end = at + 1;
      while (end < t.size() && !std::isspace(static_cast<unsigned char>(t[end])) && t[end] != '>' &&
             t[end] != '/')
        ++end;
      const std::string_view name = t.substr(at + 1, end - at - 1);
      // To the tag's '>', past quoted attribute values (which may hold '>' or newlines).
      char quote = 0;
      for (; end < t.size() && (quote || t[end] != '>'); ++end) {
        if (t[end] == '\n') ++line;
        if (quote && t[end] == quote) {
          quote = 0;
        } else if (!quote && (t[end] == '"' || t[end] == '\'')) {
          quote = t[end];
        }
      }
      if (end >= t.size()) return;
      const bool self_closing = t[end - 1] == '/';
      at = end + 1;
      if (depth == 1 && name == "link") {
        if (++links > limits.max_links) throw too_many(tag_line, limits.max_links, "links");
        in_link = !self_closing;
      } else if (depth == 1 && name == "joint") {
        if (++joints > limits.max_joints) throw too_many(tag_line, limits.max_joints, "joints");
      } else if (depth == 2 && in_link && name == "collision") {
        if (++shapes > limits.max_collision_shapes)
          throw too_many(tag_line, limits.max_collision_shapes, "collision shapes");
      }
      if (!self_closing) ++depth;
    }
  }
}

// Phase 2: the text as XML. A file cut short and malformed XML each get their own message.
void parse_xml(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& file) {
  const tinyxml2::XMLError parsed = doc.Parse(text.data(), text.size());
  // A file cut short (an interrupted copy) makes tinyxml2 blame the element left open, or just
  // say "parsing"; the problem is at the end, so say that there. A mismatched closing tag is a
  // typo rather than a cut, and keeps tinyxml2's line.
  if (parsed != tinyxml2::XML_SUCCESS && parsed != tinyxml2::XML_ERROR_MISMATCHED_ELEMENT &&
      text.find("</robot>") == std::string::npos) {
    throw InputError(file, line_of_offset(text, text.size()),
                     "malformed XML: the file ends before </robot> (truncated?)");
  }
  if (parsed != tinyxml2::XML_SUCCESS) {
    // tinyxml2 names the error ("XML_ERROR_MISMATCHED_ELEMENT") and, in its message, the
    // element; turn that into words: "malformed XML: mismatched element (XMLElement name=robot)".
    std::string what = doc.ErrorName() ? doc.ErrorName() : "XML_ERROR";
    if (what.rfind("XML_ERROR_", 0) == 0) what = what.substr(10);
    for (char& c : what)
      c = c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
    const size_t colon = detail.find(": ");
    detail = colon == std::string::npos ? std::string() : detail.substr(colon + 2);
    throw InputError(file, doc.ErrorLineNum(),
                     "malformed XML: " + what + (detail.empty() ? "" : " (" + detail + ")"));
  }
}

// Phase 3: the <robot> element and its name.
const XMLElement& robot_element(const tinyxml2::XMLDocument& doc, const std::string& file,
                                UrdfOutline& out) {
  const XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw InputError(file, 1, "no <robot> element");
  out.robot_name = attr(robot, "name");
  if (out.robot_name.empty()) throw InputError(file, robot->GetLineNum(), "<robot> has no name");
  return *robot;
}

// The collision shapes of one link: each a geometry we simulate. A mesh's file is found and
// read later (robot_loader.cpp); its line is kept for that message.
void check_collision_geometry(const XMLElement* link, const std::string& link_name,
                              const std::string& file, UrdfOutline& out) {
  std::vector<int>& lines = out.collision_lines[link_name];
  for (const XMLElement* c = link->FirstChildElement("collision"); c;
       c = c->NextSiblingElement("collision")) {
    const XMLElement* g = c->FirstChildElement("geometry");
    if (!g)
      throw InputError(file, c->GetLineNum(),
                       "collision of link '" + link_name + "' has no <geometry>");
    const XMLElement* shape = g->FirstChildElement();
    if (!shape)
      throw InputError(file, g->GetLineNum(),
                       "collision of link '" + link_name + "' has an empty <geometry>");
    const std::string kind = shape->Name();
    if (kind == "mesh" && attr(shape, "filename").empty()) {
      throw InputError(file, shape->GetLineNum(),
                       "link '" + link_name + "': collision <mesh> without a filename");
    }
    if (kind != "box" && kind != "cylinder" && kind != "sphere" && kind != "mesh") {
      throw InputError(file, shape->GetLineNum(),
                       "link '" + link_name + "': unknown collision shape <" + kind + ">");
    }
    lines.push_back(shape->GetLineNum());
  }
}

// Phase 5: the links, their names unique, their collision shapes ones we simulate.
void read_links(const XMLElement& robot, const std::string& file, UrdfOutline& out) {
  for (const XMLElement* l = robot.FirstChildElement("link"); l;
       l = l->NextSiblingElement("link")) {
    const std::string name = attr(l, "name");
    if (name.empty()) throw InputError(file, l->GetLineNum(), "<link> without a name");
    const auto [at, inserted] = out.link_line.emplace(name, l->GetLineNum());
    if (!inserted)
      throw InputError(
          file, l->GetLineNum(),
          "duplicate link '" + name + "' (first at line " + std::to_string(at->second) + ")");
    check_collision_geometry(l, name, file, out);
  }
  if (out.link_line.empty()) throw InputError(file, robot.GetLineNum(), "robot has no links");
}

// One joint of phase 6: a unique name, a type we simulate, known parent and child links, at
// most one parent per link, limits in order.
void read_joint(const XMLElement& j, const std::string& file, UrdfOutline& out,
                ParentOf& parent_of) {
  const int line = j.GetLineNum();
  const std::string name = attr(&j, "name");
  const std::string type = attr(&j, "type");
  if (name.empty()) throw InputError(file, line, "<joint> without a name");
  const auto [first, inserted] = out.joint_line.emplace(name, line);
  if (!inserted)
    throw InputError(
        file, line,
        "duplicate joint '" + name + "' (first at line " + std::to_string(first->second) + ")");
  if (type != "revolute" && type != "continuous" && type != "fixed") {
    throw InputError(file, line,
                     "joint '" + name + "' has type '" + type +
                         "': only revolute, continuous and fixed joints are supported");
  }
  const XMLElement* p = j.FirstChildElement("parent");
  const XMLElement* c = j.FirstChildElement("child");
  if (!p || attr(p, "link").empty())
    throw InputError(file, line, "joint '" + name + "' has no parent link");
  if (!c || attr(c, "link").empty())
    throw InputError(file, line, "joint '" + name + "' has no child link");
  const std::string parent = attr(p, "link"), child = attr(c, "link");
  if (!out.link_line.count(parent))
    throw InputError(file, p->GetLineNum(),
                     "joint '" + name + "': unknown parent link '" + parent + "'");
  if (!out.link_line.count(child))
    throw InputError(file, c->GetLineNum(),
                     "joint '" + name + "': unknown child link '" + child + "'");
  if (parent == child)
    throw InputError(file, line, "joint '" + name + "' connects link '" + parent + "' to itself");
  if (!parent_of.emplace(child, parent).second)
    throw InputError(file, c->GetLineNum(), "link '" + child + "' has two parent joints");
  out.joints[name] = {type, parent, child};
  if (type != "fixed") out.joint_order.push_back(name);
  if (type == "revolute") {
    const XMLElement* lim = j.FirstChildElement("limit");
    if (!lim) throw InputError(file, line, "revolute joint '" + name + "' has no <limit>");
    if (lim->DoubleAttribute("lower", 0.0) >= lim->DoubleAttribute("upper", 0.0))
      throw InputError(file, lim->GetLineNum(),
                       "joint '" + name + "': lower limit must be below the upper limit");
  }
}

// Phase 6: the joints, in document order.
ParentOf read_joints(const XMLElement& robot, const std::string& file, UrdfOutline& out) {
  ParentOf parent_of;
  for (const XMLElement* j = robot.FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint"))
    read_joint(*j, file, out, parent_of);
  return parent_of;
}

// Phase 7: the joints make one tree. Walking up from any link must end at a root rather than
// come back to a link of the same walk. Each link is walked over once: a walk stops at a link
// an earlier walk showed to reach a root, so a chain of n links costs n steps, not n^2 / 2.
// The links are tried in name order, so the cycle reported is the one the first such link
// runs into.
void check_one_tree(const UrdfOutline& out, const ParentOf& parent_of, const std::string& file) {
  enum class Walk { OnThisWalk, ReachesARoot };
  std::map<std::string_view, Walk> walked;
  std::vector<std::string_view> path;
  for (const auto& [link, line] : out.link_line) {
    path.clear();
    std::string_view at = link;
    for (;;) {
      const auto seen = walked.find(at);
      if (seen != walked.end()) {
        if (seen->second == Walk::OnThisWalk)
          throw InputError(file, line,
                           "the joints form a cycle through link '" + std::string(at) + "'");
        break;
      }
      walked.emplace(at, Walk::OnThisWalk);
      path.push_back(at);
      const auto parent = parent_of.find(at);
      if (parent == parent_of.end()) break;
      at = parent->second;
    }
    for (const std::string_view l : path) walked[l] = Walk::ReachesARoot;
  }
  const std::string* first_root = nullptr;
  for (const auto& [link, line] : out.link_line) {
    if (parent_of.count(link)) continue;
    if (!first_root) {
      first_root = &link;
      continue;
    }
    throw InputError(file, line,
                     "the robot is not one tree: links '" + *first_root + "' and '" + link +
                         "' both have no parent joint");
  }
}

}  // namespace

UrdfOutline check_urdf_structure(const std::string& text, const std::string& file,
                                 const RobotSizeLimits& limits) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(file, 1, "empty file");
  check_size(text, limits, file);
  tinyxml2::XMLDocument doc;
  parse_xml(doc, text, file);
  UrdfOutline out;
  const XMLElement& robot = robot_element(doc, file, out);
  out.warnings = check_urdf_numbers(robot, file);  // phase 4
  read_links(robot, file, out);
  const ParentOf parent_of = read_joints(robot, file, out);
  check_one_tree(out, parent_of, file);
  return out;
}

}  // namespace sg
