#include "core/robot/urdf_number_check.h"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <sstream>
#include <vector>

#include "keyframes/io/input_error.h"

namespace sg {

namespace {

using tinyxml2::XMLElement;

struct NumericAttribute {
  const char* element;
  const char* attribute;
  int count;      // how many numbers the attribute holds
  bool required;  // urdfdom refuses the element without it (and does not say where)
};

// Where urdfdom reads each of those elements: under one of these parents. Anywhere else (a
// <mass> straight under a <link>, as the Poppy Humanoid's URDF has one) urdfdom, and its
// check_urdf, ignore it, so it is a warning and not an error.
struct ReadUnder {
  const char* element;
  std::initializer_list<const char*> parents;
};
const ReadUnder kReadUnder[] = {
    {"origin", {"inertial", "visual", "collision", "joint"}},
    {"mass", {"inertial"}},
    {"inertia", {"inertial"}},
    {"box", {"geometry"}},
    {"cylinder", {"geometry"}},
    {"sphere", {"geometry"}},
    {"axis", {"joint"}},
    {"limit", {"joint"}},
    {"dynamics", {"joint"}},
};

// Whether urdfdom reads the element where it is; true for elements it reads anywhere or not at
// all (those kNumeric does not name).
bool read_where_it_is(const XMLElement& e) {
  const XMLElement* parent = e.Parent() ? e.Parent()->ToElement() : nullptr;
  for (const ReadUnder& r : kReadUnder) {
    if (std::strcmp(e.Name(), r.element) != 0) continue;
    if (!parent) return false;
    return std::any_of(r.parents.begin(), r.parents.end(),
                       [&](const char* name) { return std::strcmp(parent->Name(), name) == 0; });
  }
  return true;
}

// What urdfdom parses as numbers, by element name (wherever the element appears in a link or a
// joint). The optional ones default to 0 or identity.
constexpr NumericAttribute kNumeric[] = {
    {"origin", "xyz", 3, false},       {"origin", "rpy", 3, false},
    {"axis", "xyz", 3, false},         {"limit", "lower", 1, false},
    {"limit", "upper", 1, false},      {"limit", "effort", 1, true},
    {"limit", "velocity", 1, true},    {"mass", "value", 1, true},
    {"inertia", "ixx", 1, true},       {"inertia", "ixy", 1, true},
    {"inertia", "ixz", 1, true},       {"inertia", "iyy", 1, true},
    {"inertia", "iyz", 1, true},       {"inertia", "izz", 1, true},
    {"box", "size", 3, true},          {"cylinder", "radius", 1, true},
    {"cylinder", "length", 1, true},   {"sphere", "radius", 1, true},
    {"dynamics", "damping", 1, false}, {"dynamics", "friction", 1, false},
};

// The attribute's numbers, or a reason why it does not hold `count` finite ones.
std::string number_problem(const std::string& value, int count, std::vector<double>& numbers) {
  std::istringstream words(value);
  numbers.clear();
  for (std::string w; words >> w;) {
    // from_chars is locale-independent but refuses the leading '+' that urdfdom accepts.
    const char* begin = w.data() + (w[0] == '+' ? 1 : 0);
    const char* end = w.data() + w.size();
    double x = 0;
    const auto [p, ec] = std::from_chars(begin, end, x);
    if (ec == std::errc::result_out_of_range) return "'" + w + "' is out of range for a double";
    if (ec != std::errc() || p != end) return "'" + w + "' is not a number";
    if (!std::isfinite(x)) return "'" + w + "' is not a finite number";
    numbers.push_back(x);
  }
  if (static_cast<int>(numbers.size()) != count) {
    return count == 1 ? std::string("needs a number")
                      : "needs " + std::to_string(count) + " numbers, has " +
                            std::to_string(numbers.size());
  }
  return "";
}

std::string prefixed(const std::string& owner, const std::string& text) {
  return owner.empty() ? text : owner + ": " + text;
}

void check_attributes(const XMLElement& e, const std::string& owner, const std::string& file) {
  std::vector<double> numbers;
  for (const NumericAttribute& n : kNumeric) {
    if (std::strcmp(e.Name(), n.element) != 0) continue;
    const std::string tag = std::string("<") + n.element + ">";
    const char* value = e.Attribute(n.attribute);
    if (!value) {
      if (n.required)
        throw InputError(file, e.GetLineNum(),
                         prefixed(owner, tag + " has no " + n.attribute + " attribute"));
      continue;
    }
    const std::string problem = number_problem(value, n.count, numbers);
    // Only for a message: made per attribute, it would copy the owner's name each time.
    auto where = [&] { return prefixed(owner, tag + " " + n.attribute + "=\"" + value + "\""); };
    if (!problem.empty()) throw InputError(file, e.GetLineNum(), where() + ": " + problem);
    if (std::strcmp(n.element, "mass") == 0 && numbers[0] < 0)
      throw InputError(file, e.GetLineNum(), where() + ": a mass cannot be negative");
  }
  if (std::strcmp(e.Name(), "inertial") == 0) {
    for (const char* child : {"mass", "inertia"}) {
      if (!e.FirstChildElement(child))
        throw InputError(file, e.GetLineNum(),
                         prefixed(owner, std::string("<inertial> has no <") + child + ">"));
    }
  }
}

}  // namespace

std::vector<std::string> check_urdf_numbers(const XMLElement& robot, const std::string& file) {
  std::vector<std::string> warnings;
  // Only links and joints: urdfdom ignores <gazebo> and <transmission>, whose contents follow
  // other rules. Depth first in document order, with an explicit stack (a fuzzed file can
  // nest deeply). The owner's name is made once per link or joint, not copied per element (a
  // long name times many elements would grow as their product).
  std::vector<const XMLElement*> stack;
  for (const XMLElement* top = robot.FirstChildElement(); top; top = top->NextSiblingElement()) {
    if (std::strcmp(top->Name(), "link") != 0 && std::strcmp(top->Name(), "joint") != 0) continue;
    const char* name = top->Attribute("name");
    // "link 'tip'", "joint 'j1'": the enclosing link or joint
    const std::string owner = std::string(top->Name()) + " '" + (name ? name : "") + "'";
    stack.assign(1, top);
    while (!stack.empty()) {
      const XMLElement* e = stack.back();
      stack.pop_back();
      if (!read_where_it_is(*e)) {
        const XMLElement* parent = e->Parent()->ToElement();
        warnings.push_back(file + ":" + std::to_string(e->GetLineNum()) + ": " + owner + ": <" +
                           e->Name() + "> in <" + (parent ? parent->Name() : "") +
                           "> is not where URDF reads it; ignored");
        continue;  // nor its children: urdfdom reads none of them
      }
      check_attributes(*e, owner, file);
      const std::size_t first_child = stack.size();
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
        stack.push_back(c);
      std::reverse(stack.begin() + static_cast<std::ptrdiff_t>(first_child), stack.end());
    }
  }
  return warnings;
}

}  // namespace sg
