// Reading motion files: every check that turns a bad file into "file:line: reason".
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "keyframes/angle_units.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/json_document.h"
#include "keyframes/motion_file.h"
#include "keyframes/io/name_suggestion.h"
#include "keyframes/io/number_text.h"

namespace sg {

namespace {

using Json = nlohmann::json;
using Pointer = Json::json_pointer;

const std::vector<std::string> kTopLevelFields = {
    "format", "version", "name", "description", "loop", "period", "start_orientation_deg", "keys"};
const std::vector<std::string> kKeyFields = {"time", "interp", "pose"};
const std::vector<std::string> kOrientationFields = {"roll", "pitch", "yaw"};

// Listing every missing joint of a 22-joint robot would not fit on a line.
constexpr std::size_t kMaxNamesListed = 6;

// A name from the file in JSON quotes and escapes, so that a control character in it cannot
// break the one-line reason.
std::string in_quotes(std::string_view text) {
  return Json(std::string(text)).dump(-1, ' ', false, Json::error_handler_t::replace);
}

// "a string (\"zero\")", "an object", ... for "must be a number, not ...".
std::string describe(const Json& value) {
  constexpr std::size_t kMaxShown = 40;
  std::string shown = value.dump();
  if (shown.size() > kMaxShown) shown = shown.substr(0, kMaxShown) + "...";
  switch (value.type()) {
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::null:
      return "null";
    case Json::value_t::string:
      return "a string (" + shown + ")";
    case Json::value_t::boolean:
      return "a boolean (" + shown + ")";
    default:
      return "a number (" + shown + ")";
  }
}

class MotionReader {
 public:
  MotionReader(const JsonDocument& doc, const std::vector<JointLimit>& robot_joints)
      : doc_(doc), robot_joints_(robot_joints) {
    for (std::size_t j = 0; j < robot_joints.size(); ++j) {
      robot_names_.push_back(robot_joints[j].name);
      joint_slots_.emplace(robot_joints[j].name, j);
    }
  }

  Motion read() const {
    const Json& root = doc_.root();
    const Pointer top;
    if (!root.is_object()) fail(top, "a motion file must be a JSON object, not " + describe(root));
    check_format(root);
    reject_unknown_fields(root, top, kTopLevelFields, "");

    Motion motion;
    motion.joints = robot_names_;
    motion.name = required_string(root, top, "name");
    if (motion.name.empty()) fail(top / "name", "\"name\" must not be empty");
    if (const Json* description = optional_field(root, "description")) {
      motion.description = string_value(*description, top / "description", "\"description\"");
    }
    if (const Json* loop = optional_field(root, "loop")) {
      if (!loop->is_boolean()) {
        fail(top / "loop", "\"loop\" must be true or false, not " + describe(*loop));
      }
      motion.loop = loop->get<bool>();
    }
    read_period(root, motion);
    if (const Json* start = optional_field(root, "start_orientation_deg")) {
      motion.start = read_orientation(*start, top / "start_orientation_deg");
    }
    read_keys(root, motion);
    return motion;
  }

 private:
  [[noreturn]] void fail(const Pointer& ptr, const std::string& reason) const {
    doc_.fail(ptr, reason);
  }

  void check_format(const Json& root) const {
    const Pointer top;
    const Json* format = optional_field(root, "format");
    if (!format) {
      fail(top, "not a sensegraph motion file: \"format\" is missing (expected \"format\": " +
                    in_quotes(kMotionFormatName) + ")");
    }
    if (!format->is_string() || format->get<std::string>() != kMotionFormatName) {
      fail(top / "format", "not a sensegraph motion file: \"format\" is " +
                               (format->is_string() ? format->dump() : describe(*format)) +
                               ", expected " + in_quotes(kMotionFormatName));
    }
    const std::string supported =
        "this sensegraph reads version " + std::to_string(kMotionFormatVersion);
    const Json* version = optional_field(root, "version");
    if (!version) fail(top, "\"version\" is missing (" + supported + ")");
    if (!version->is_number_integer()) {
      fail(top / "version", "\"version\" must be an integer, not " + describe(*version));
    }
    // nlohmann stores every non-negative integer as unsigned, so "not unsigned" is "negative".
    if (!version->is_number_unsigned() || version->get<std::uint64_t>() < 1) {
      fail(top / "version",
           "unsupported format version " + version->dump() + " (" + supported + ")");
    }
    if (version->get<std::uint64_t>() > static_cast<std::uint64_t>(kMotionFormatVersion)) {
      fail(top / "version",
           "format version " + version->dump() + " is newer than this sensegraph reads (version " +
               std::to_string(kMotionFormatVersion) + "); update sensegraph to read this file");
    }
  }

  void read_period(const Json& root, Motion& motion) const {
    const Pointer top;
    const Json* period = optional_field(root, "period");
    if (!motion.loop) {
      if (period) {
        fail(top / "period",
             "\"period\" is given but \"loop\" is not true; remove it or set \"loop\": true");
      }
      return;
    }
    if (!period) fail(top / "loop", "\"loop\" is true but \"period\" is missing");
    motion.period = number_value(*period, top / "period", "\"period\"");
    if (motion.period <= 0) {
      fail(top / "period",
           "\"period\" must be positive, is " + shortest_text(motion.period) + " s");
    }
  }

  StartOrientation read_orientation(const Json& value, const Pointer& ptr) const {
    if (!value.is_object()) {
      fail(ptr,
           "\"start_orientation_deg\" must be an object with \"roll\", \"pitch\" and \"yaw\", "
           "not " +
               describe(value));
    }
    reject_unknown_fields(value, ptr, kOrientationFields, " in \"start_orientation_deg\"");
    const auto angle = [&](const char* name) {
      const Json* field = optional_field(value, name);
      return field ? degrees_to_radians(number_value(*field, ptr / name, in_quotes(name))) : 0.0;
    };
    return StartOrientation{angle("roll"), angle("pitch"), angle("yaw")};
  }

  void read_keys(const Json& root, Motion& motion) const {
    const Pointer keys_ptr = Pointer() / "keys";
    const Json* keys = optional_field(root, "keys");
    if (!keys) fail(Pointer(), "\"keys\" is missing");
    if (!keys->is_array()) fail(keys_ptr, "\"keys\" must be an array, not " + describe(*keys));
    if (keys->empty()) fail(keys_ptr, "\"keys\" is empty: a motion needs at least one key");
    for (std::size_t i = 0; i < keys->size(); ++i) {
      motion.keys.push_back(read_key((*keys)[i], keys_ptr / i, i, motion));
    }
    if (motion.loop && motion.period <= motion.keys.back().time) {
      fail(Pointer() / "period", "\"period\" " + shortest_text(motion.period) +
                                     " s must be greater than the last key's time " +
                                     shortest_text(motion.keys.back().time) +
                                     " s (the keys of a loop lie in [0, period))");
    }
  }

  Key read_key(const Json& value, const Pointer& ptr, std::size_t index,
               const Motion& motion) const {
    const std::string prefix = "key " + std::to_string(index) + ": ";
    if (!value.is_object()) fail(ptr, prefix + "must be an object, not " + describe(value));
    reject_unknown_fields(value, ptr, kKeyFields, "", prefix);

    Key key;
    const Json* time = optional_field(value, "time");
    if (!time) fail(ptr, prefix + "\"time\" is missing");
    key.time = number_value(*time, ptr / "time", "\"time\"", prefix);
    if (key.time < 0) {
      fail(ptr / "time",
           prefix + "\"time\" is " + shortest_text(key.time) + " s; times must not be negative");
    }
    if (index > 0 && !(key.time > motion.keys.back().time)) {
      fail(ptr / "time", prefix + "\"time\" " + shortest_text(key.time) +
                             " s is not after the previous key's time " +
                             shortest_text(motion.keys.back().time) +
                             " s (times must strictly increase)");
    }
    if (const Json* interp = optional_field(value, "interp")) {
      key.interp = read_interpolation(*interp, ptr / "interp", prefix);
    }
    const Json* pose = optional_field(value, "pose");
    if (!pose) fail(ptr, prefix + "\"pose\" is missing");
    key.angles = read_pose(*pose, ptr / "pose", prefix);
    return key;
  }

  Interpolation read_interpolation(const Json& value, const Pointer& ptr,
                                   const std::string& prefix) const {
    const std::string name = string_value(value, ptr, "\"interp\"", prefix);
    if (const auto interp = interpolation_from_name(name)) return *interp;
    fail(ptr, prefix + "unknown interpolation " + in_quotes(name) +
                  did_you_mean(name, {"step", "linear", "cubic"}) +
                  "; expected \"step\", \"linear\" or \"cubic\"");
  }

  std::vector<double> read_pose(const Json& pose, const Pointer& ptr,
                                const std::string& prefix) const {
    if (!pose.is_object()) {
      fail(ptr, prefix + "\"pose\" must be an object of joint angles, not " + describe(pose));
    }
    std::vector<double> angles(robot_joints_.size());
    std::vector<bool> given(robot_joints_.size(), false);
    for (const Member& member : members_in_file_order(pose, ptr)) {
      const auto slot = joint_slots_.find(member.name);
      if (slot == joint_slots_.end()) {
        fail(member.ptr, prefix + "unknown joint " + in_quotes(member.name) +
                             did_you_mean(member.name, robot_names_));
      }
      const JointLimit& joint = robot_joints_[slot->second];
      const double degrees =
          number_value(*member.value, member.ptr, in_quotes(member.name), prefix);
      const double radians = degrees_to_radians(degrees);
      if (auto problem = angle_limit_problem(joint, radians, degrees)) {
        fail(member.ptr, prefix + *problem);
      }
      angles[slot->second] = radians;
      given[slot->second] = true;
    }
    std::vector<std::string> missing;
    for (std::size_t j = 0; j < given.size(); ++j) {
      if (!given[j]) missing.push_back(robot_names_[j]);
    }
    if (!missing.empty()) fail(ptr, prefix + missing_joints_text(missing));
    return angles;
  }

  static std::string missing_joints_text(const std::vector<std::string>& missing) {
    std::string text = missing.size() == 1
                           ? "\"pose\" is missing joint "
                           : "\"pose\" is missing " + std::to_string(missing.size()) + " joints: ";
    for (std::size_t i = 0; i < std::min(missing.size(), kMaxNamesListed); ++i) {
      text += (i > 0 ? ", " : "") + in_quotes(missing[i]);
    }
    if (missing.size() > kMaxNamesListed) {
      text += " and " + std::to_string(missing.size() - kMaxNamesListed) + " more";
    }
    return text;
  }

  struct Member {
    std::string name;
    Pointer ptr;
    const Json* value;
  };

  // The members of an object in the order they appear in the file (nlohmann sorts them by
  // name), so that the first problem reported is the first one a reader of the file meets.
  std::vector<Member> members_in_file_order(const Json& object, const Pointer& ptr) const {
    std::vector<Member> members;
    for (const auto& [name, value] : object.items()) members.push_back({name, ptr / name, &value});
    std::stable_sort(members.begin(), members.end(), [&](const Member& a, const Member& b) {
      return doc_.line_of(a.ptr) < doc_.line_of(b.ptr);
    });
    return members;
  }

  // where: " in \"...\"" naming the enclosing object, prefix: "key 3: " or "".
  void reject_unknown_fields(const Json& object, const Pointer& ptr,
                             const std::vector<std::string>& allowed, const std::string& where,
                             const std::string& prefix = "") const {
    for (const Member& member : members_in_file_order(object, ptr)) {
      if (std::find(allowed.begin(), allowed.end(), member.name) == allowed.end()) {
        fail(member.ptr, prefix + "unknown field " + in_quotes(member.name) + where +
                             did_you_mean(member.name, allowed));
      }
    }
  }

  static const Json* optional_field(const Json& object, std::string_view name) {
    const auto it = object.find(name);
    return it == object.end() ? nullptr : &*it;
  }

  std::string required_string(const Json& object, const Pointer& ptr, const char* name,
                              const std::string& prefix = "") const {
    const Json* field = optional_field(object, name);
    if (!field) fail(ptr, prefix + in_quotes(name) + " is missing");
    return string_value(*field, ptr / name, in_quotes(name), prefix);
  }

  std::string string_value(const Json& value, const Pointer& ptr, const std::string& what,
                           const std::string& prefix = "") const {
    if (!value.is_string()) fail(ptr, prefix + what + " must be a string, not " + describe(value));
    return value.get<std::string>();
  }

  // A finite number. The parser already refuses literals beyond double range, so the
  // finiteness check only matters if that ever changes, but it is what the format promises.
  double number_value(const Json& value, const Pointer& ptr, const std::string& what,
                      const std::string& prefix = "") const {
    if (!value.is_number()) fail(ptr, prefix + what + " must be a number, not " + describe(value));
    const double number = value.get<double>();
    if (!std::isfinite(number)) fail(ptr, prefix + what + " is not a finite number");
    return number;
  }

  const JsonDocument& doc_;
  const std::vector<JointLimit>& robot_joints_;
  std::vector<std::string> robot_names_;
  std::unordered_map<std::string, std::size_t> joint_slots_;  // name -> index in robot_joints_
};

}  // namespace

Motion parse_motion(std::string_view text, const std::string& file_label,
                    const std::vector<JointLimit>& robot_joints) {
  return MotionReader(JsonDocument::parse(text, file_label), robot_joints).read();
}

Motion load_motion(const std::string& path, const std::vector<JointLimit>& robot_joints) {
  return MotionReader(JsonDocument::load_file(path), robot_joints).read();
}

}  // namespace sg
