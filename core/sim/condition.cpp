#include "core/sim/condition.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "keyframes/io/input_error.h"

namespace sg {

const char* to_string(Condition::PushDirection d) {
  switch (d) {
    case Condition::PushDirection::Back:
      return "back";
    case Condition::PushDirection::Left:
      return "left";
    case Condition::PushDirection::Right:
      return "right";
  }
  return "back";
}

namespace {

std::string trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

double parse_number(const std::string& key, const std::string& text, const std::string& label) {
  double v = 0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p != end || !std::isfinite(v))
    throw InputError(label, 0, "'" + key + "' needs a number, got '" + text + "'");
  return v;
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The shortest text that parses back to exactly v (sensor_noise's to_string round-trips).
std::string exact_number(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;  // 32 characters hold any double
  return std::string(buf, end);
}

// --- Disturbances (issue 16, item 2) ---

// "A@B" -> {A, B}; a reason naming the expected form otherwise.
std::pair<std::string, std::string> split_at(const std::string& key, const std::string& value,
                                             const std::string& form, const std::string& label) {
  const size_t at = value.find('@');
  if (at == std::string::npos || value.find('@', at + 1) != std::string::npos || at == 0 ||
      at + 1 == value.size())
    throw InputError(label, 0,
                     "'" + key + "' needs the form " + key + "=" + form + ", got '" + value + "'");
  return {trim(value.substr(0, at)), trim(value.substr(at + 1))};
}

Condition::Push parse_push(const std::string& value, const std::string& label) {
  const std::string form = "F@T[:back|left|right] (newtons at motion seconds), e.g. push=5@20";
  std::string rest = value, direction = "back";
  if (const size_t colon = value.find(':'); colon != std::string::npos) {
    rest = trim(value.substr(0, colon));
    direction = trim(value.substr(colon + 1));
  }
  const auto [force, start] = split_at("push", rest, form, label);
  Condition::Push p;
  p.force_n = parse_number("push", force, label);
  if (p.force_n < 0 || p.force_n > 500)
    throw InputError(label, 0, "push force must be in [0, 500] N, got " + force);
  p.start_s = parse_number("push", start, label);
  if (p.start_s < 0 || p.start_s > 1e6)
    throw InputError(label, 0, "push time must be in [0, 1e6] s of motion, got " + start);
  if (direction == "back")
    p.direction = Condition::PushDirection::Back;
  else if (direction == "left")
    p.direction = Condition::PushDirection::Left;
  else if (direction == "right")
    p.direction = Condition::PushDirection::Right;
  else
    throw InputError(label, 0,
                     "push direction must be back, left or right, got '" + direction + "'");
  return p;
}

Condition::Obstacle parse_obstacle(const std::string& value, const std::string& label) {
  const auto [height, distance] =
      split_at("obstacle", value, "H@X (metres high, metres ahead), e.g. obstacle=0.02@0.3", label);
  Condition::Obstacle o;
  o.height_m = parse_number("obstacle", height, label);
  if (o.height_m <= 0 || o.height_m > 0.5)
    throw InputError(label, 0, "obstacle height must be in (0, 0.5] m, got " + height);
  o.distance_m = parse_number("obstacle", distance, label);
  if (o.distance_m < 0 || o.distance_m > 25)
    throw InputError(label, 0, "obstacle distance must be in [0, 25] m, got " + distance);
  return o;
}

}  // namespace

std::string with_condition_item(std::string_view spec, std::string_view item) {
  const auto key_of = [](const std::string& part) {
    return part.substr(0, part.find_first_of("=:"));
  };
  const std::string added = trim(std::string(item));
  std::string out;
  std::string part;
  std::istringstream in{std::string(spec)};
  while (std::getline(in, part, ',')) {
    part = trim(part);
    if (part.empty() || part == "flat" || key_of(part) == key_of(added)) continue;
    out += part;
    out += ',';
  }
  return out + added;
}

Condition Condition::parse(std::string_view spec, const std::string& label) {
  Condition c;
  std::vector<std::string> parts;
  std::string item;
  std::istringstream in{std::string(spec)};
  while (std::getline(in, item, ',')) parts.push_back(trim(item));
  if (parts.empty()) throw InputError(label, 0, "empty condition (try 'flat')");
  std::vector<std::string> seen;  // keys so far
  for (const std::string& part : parts) {
    if (part.empty())
      throw InputError(label, 0, "empty item in condition '" + std::string(spec) + "'");
    const size_t sep = part.find_first_of("=:");
    const std::string key = part.substr(0, sep);
    const std::string value = sep == std::string::npos ? "" : trim(part.substr(sep + 1));
    const bool has_value = sep != std::string::npos;
    // "friction=0.1,friction=0.5" would otherwise quietly mean the last one.
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      throw InputError(label, 0, "'" + key + "' is given twice in '" + std::string(spec) + "'");
    seen.push_back(key);
    auto need_value = [&] {
      if (!has_value || value.empty())
        throw InputError(label, 0, "'" + key + "' needs a value, e.g. " + key + "=0.5");
    };
    auto no_value = [&] {
      if (has_value) throw InputError(label, 0, "'" + key + "' takes no value");
    };
    if (key == "flat") {
      no_value();
    } else if (key == "friction") {
      need_value();
      c.friction_scale = parse_number(key, value, label);
      if (c.friction_scale <= 0 || c.friction_scale > 10)
        throw InputError(label, 0, "friction scale must be in (0, 10], got " + value);
    } else if (key == "mass") {
      need_value();
      c.mass_scale = parse_number(key, value, label);
      if (c.mass_scale <= 0 || c.mass_scale > 10)
        throw InputError(label, 0, "mass scale must be in (0, 10], got " + value);
    } else if (key == "slope") {
      need_value();
      c.slope_deg = parse_number(key, value, label);
      if (std::abs(c.slope_deg) > 45)
        throw InputError(label, 0, "slope must be within [-45, 45] degrees, got " + value);
    } else if (key == "rough") {
      c.rough = true;
      if (has_value) {
        std::uint64_t seed = 0;
        auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), seed);
        if (ec != std::errc() || p != value.data() + value.size())
          throw InputError(
              label, 0, "rough terrain seed must be a non-negative integer, got '" + value + "'");
        c.rough_seed = seed;
      }
    } else if (key == "roughness") {
      need_value();
      c.rough = true;
      c.rough_scale = parse_number(key, value, label);
      if (c.rough_scale < 0 || c.rough_scale > 2)
        throw InputError(label, 0, "roughness must be in [0, 2], got " + value);
    } else if (key == "noise") {
      no_value();
      c.servo_noise = true;
    } else if (key == "sensor_noise") {
      need_value();
      const double s = parse_number(key, value, label);
      if (s < 0 || s > 10)
        throw InputError(
            label, 0,
            "sensor_noise must be in [0, 10] (times the robot's stated sigmas), got " + value);
      c.sensor_noise = s + 0.0;  // -0 is 0
    } else if (key == "push") {
      need_value();
      c.push = parse_push(value, label);
    } else if (key == "obstacle") {
      need_value();
      c.obstacle = parse_obstacle(value, label);
    } else {
      throw InputError(
          label, 0,
          "unknown condition '" + key +
              "' (known: flat, friction=F, mass=M, slope=DEG, rough[:SEED], roughness=S, "
              "noise, sensor_noise=S, push=F@T[:back|left|right], obstacle=H@X)");
    }
  }
  return c;
}

std::string Condition::to_string() const {
  std::vector<std::string> parts;
  if (friction_scale != 1.0) parts.push_back("friction=" + format_number(friction_scale));
  if (mass_scale != 1.0) parts.push_back("mass=" + format_number(mass_scale));
  if (slope_deg != 0.0) parts.push_back("slope=" + format_number(slope_deg));
  if (rough && (rough_seed || rough_scale == 1.0))
    parts.push_back(rough_seed ? "rough:" + std::to_string(*rough_seed) : "rough");
  if (rough && rough_scale != 1.0) parts.push_back("roughness=" + format_number(rough_scale));
  if (servo_noise) parts.push_back("noise");
  if (sensor_noise) parts.push_back("sensor_noise=" + exact_number(*sensor_noise));
  if (push) {
    std::string p = "push=" + format_number(push->force_n);
    p += "@";
    p += format_number(push->start_s);
    if (push->direction != PushDirection::Back) {
      p += ":";
      p += sg::to_string(push->direction);
    }
    parts.push_back(p);
  }
  if (obstacle) {
    std::string o = "obstacle=" + format_number(obstacle->height_m);
    o += "@";
    o += format_number(obstacle->distance_m);
    parts.push_back(o);
  }
  if (parts.empty()) return "flat";
  std::string out = parts[0];
  for (size_t i = 1; i < parts.size(); ++i) out += "," + parts[i];
  return out;
}

}  // namespace sg
