#include "core/robot/urdf_structure_check.h"

#include <tinyxml2.h>

#include <cctype>
#include <set>

#include "core/robot/urdf_number_check.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/json_document.h"

namespace sg {

namespace {

using tinyxml2::XMLElement;

std::string attr(const XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? std::string(v) : std::string();
}

void check_collision_geometry(const XMLElement* link, const std::string& link_name,
                              const std::string& file) {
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
    if (kind == "mesh") {
      throw InputError(
          file, shape->GetLineNum(),
          "link '" + link_name + "': collision mesh '" + attr(shape, "filename") +
              "' cannot be loaded (supported collision shapes: box, cylinder, sphere)");
    }
    if (kind != "box" && kind != "cylinder" && kind != "sphere") {
      throw InputError(file, shape->GetLineNum(),
                       "link '" + link_name + "': unknown collision shape <" + kind + ">");
    }
  }
}

}  // namespace

UrdfOutline check_urdf_structure(const std::string& text, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(file, 1, "empty file");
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
  const XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw InputError(file, 1, "no <robot> element");

  UrdfOutline out;
  out.robot_name = attr(robot, "name");
  if (out.robot_name.empty()) throw InputError(file, robot->GetLineNum(), "<robot> has no name");
  check_urdf_numbers(*robot, file);

  for (const XMLElement* l = robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link")) {
    const std::string name = attr(l, "name");
    if (name.empty()) throw InputError(file, l->GetLineNum(), "<link> without a name");
    if (out.link_line.count(name))
      throw InputError(file, l->GetLineNum(),
                       "duplicate link '" + name + "' (first at line " +
                           std::to_string(out.link_line[name]) + ")");
    out.link_line[name] = l->GetLineNum();
    check_collision_geometry(l, name, file);
  }
  if (out.link_line.empty()) throw InputError(file, robot->GetLineNum(), "robot has no links");

  std::map<std::string, std::string> parent_of;  // child link -> parent link
  for (const XMLElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const int line = j->GetLineNum();
    const std::string name = attr(j, "name");
    const std::string type = attr(j, "type");
    if (name.empty()) throw InputError(file, line, "<joint> without a name");
    if (out.joint_line.count(name))
      throw InputError(file, line,
                       "duplicate joint '" + name + "' (first at line " +
                           std::to_string(out.joint_line[name]) + ")");
    out.joint_line[name] = line;
    if (type != "revolute" && type != "continuous" && type != "fixed") {
      throw InputError(file, line,
                       "joint '" + name + "' has type '" + type +
                           "': only revolute, continuous and fixed joints are supported");
    }
    const XMLElement* p = j->FirstChildElement("parent");
    const XMLElement* c = j->FirstChildElement("child");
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
    if (parent_of.count(child))
      throw InputError(file, c->GetLineNum(), "link '" + child + "' has two parent joints");
    parent_of[child] = parent;
    out.joints[name] = {type, parent, child};
    if (type != "fixed") out.joint_order.push_back(name);
    if (type == "revolute") {
      const XMLElement* lim = j->FirstChildElement("limit");
      if (!lim) throw InputError(file, line, "revolute joint '" + name + "' has no <limit>");
      if (lim->DoubleAttribute("lower", 0.0) >= lim->DoubleAttribute("upper", 0.0))
        throw InputError(file, lim->GetLineNum(),
                         "joint '" + name + "': lower limit must be below the upper limit");
    }
  }

  // Cycles: walking up from any link must end at a root within link-count steps.
  for (const auto& [link, line] : out.link_line) {
    std::set<std::string> seen{link};
    std::string at = link;
    while (parent_of.count(at)) {
      at = parent_of[at];
      if (!seen.insert(at).second)
        throw InputError(file, line, "the joints form a cycle through link '" + at + "'");
    }
  }
  std::vector<std::string> roots;
  for (const auto& [link, line] : out.link_line)
    if (!parent_of.count(link)) roots.push_back(link);
  if (roots.size() > 1) {
    throw InputError(file, out.link_line[roots[1]],
                     "the robot is not one tree: links '" + roots[0] + "' and '" + roots[1] +
                         "' both have no parent joint");
  }
  return out;
}

}  // namespace sg
