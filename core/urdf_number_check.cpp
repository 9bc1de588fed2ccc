#include "core/urdf_number_check.h"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include "keyframes/input_error.h"

namespace sg {

namespace {

using tinyxml2::XMLElement;

struct NumericAttribute {
  const char* element;
  const char* attribute;
  int count;  // how many numbers the attribute holds
};

// What urdfdom parses as numbers, by element name (wherever the element appears).
constexpr NumericAttribute kNumeric[] = {
    {"origin", "xyz", 3},       {"origin", "rpy", 3},        {"axis", "xyz", 3},
    {"limit", "lower", 1},      {"limit", "upper", 1},       {"limit", "effort", 1},
    {"limit", "velocity", 1},   {"mass", "value", 1},        {"inertia", "ixx", 1},
    {"inertia", "ixy", 1},      {"inertia", "ixz", 1},       {"inertia", "iyy", 1},
    {"inertia", "iyz", 1},      {"inertia", "izz", 1},       {"box", "size", 3},
    {"cylinder", "radius", 1},  {"cylinder", "length", 1},   {"sphere", "radius", 1},
    {"dynamics", "damping", 1}, {"dynamics", "friction", 1},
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

void check_attributes(const XMLElement& e, const std::string& owner, const std::string& file) {
  std::vector<double> numbers;
  for (const NumericAttribute& n : kNumeric) {
    if (std::strcmp(e.Name(), n.element) != 0) continue;
    const char* value = e.Attribute(n.attribute);
    if (!value) continue;  // urdfdom's defaults apply
    const std::string problem = number_problem(value, n.count, numbers);
    const std::string where = (owner.empty() ? "" : owner + ": ") + "<" + n.element + "> " +
                              n.attribute + "=\"" + value + "\"";
    if (!problem.empty()) throw InputError(file, e.GetLineNum(), where + ": " + problem);
    if (std::strcmp(n.element, "mass") == 0 && numbers[0] < 0)
      throw InputError(file, e.GetLineNum(), where + ": a mass cannot be negative");
  }
}

}  // namespace

void check_urdf_numbers(const XMLElement& robot, const std::string& file) {
  // Depth first in document order, with an explicit stack: a fuzzed file can nest deeply.
  struct Visit {
    const XMLElement* element;
    std::string owner;  // "link 'tip'", "joint 'j1'": the enclosing link or joint
  };
  std::vector<Visit> stack{{&robot, ""}};
  while (!stack.empty()) {
    Visit v = std::move(stack.back());
    stack.pop_back();
    const XMLElement& e = *v.element;
    if (std::strcmp(e.Name(), "link") == 0 || std::strcmp(e.Name(), "joint") == 0) {
      const char* name = e.Attribute("name");
      v.owner = std::string(e.Name()) + " '" + (name ? name : "") + "'";
    }
    check_attributes(e, v.owner, file);
    const std::size_t first_child = stack.size();
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
      stack.push_back({c, v.owner});
    std::reverse(stack.begin() + static_cast<std::ptrdiff_t>(first_child), stack.end());
  }
}

}  // namespace sg
