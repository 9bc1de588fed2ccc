// Reading motion files: every check that turns a bad file into "file:line: reason".
#include <algorithm>

#include "keyframes/angle_units.h"
#include "keyframes/io/json_document.h"
#include "keyframes/io/json_fields.h"
#include "keyframes/io/name_suggestion.h"
#include "keyframes/io/number_text.h"
#include "keyframes/motion_file.h"
#include "keyframes/robot_joint_names.h"

namespace sg {

namespace {

const std::vector<std::string> kTopLevelFields = {
    "format", "version", "name", "description", "loop", "period", "start_orientation_deg", "keys"};
const std::vector<std::string> kKeyFields = {"time", "interp", "pose"};
const std::vector<std::string> kOrientationFields = {"roll", "pitch", "yaw"};

// Listing every missing joint of a 22-joint robot would not fit on a line.
constexpr std::size_t kMaxNamesListed = 6;

class MotionReader {
 public:
  MotionReader(const JsonDocument& doc, const std::vector<JointLimit>& robot_joints)
      : input_(doc), robot_joints_(robot_joints), joints_(robot_joints) {}

  Motion read() {
    const JsonObject root = json_root_object(input_, "motion");
    version_ = check_json_format(root, "motion", kMotionFormatName, kMotionFormatVersion);
    root.allow_only(kTopLevelFields);

    Motion motion;
    motion.joints = joints_.names();
    motion.name = root.get("name").non_empty_string();
    motion.description = root.string_or("description", motion.description);
    motion.loop = root.boolean_or("loop", motion.loop);
    read_period(root, motion);
    if (const auto start = root.find("start_orientation_deg")) {
      motion.start = read_orientation(*start);
    }
    read_keys(root, motion);
    return motion;
  }

 private:
  static void read_period(const JsonObject& root, Motion& motion) {
    const auto period = root.find("period");
    if (!motion.loop) {
      if (period) {
        period->fail(
            "\"period\" is given but \"loop\" is not true; remove it or set \"loop\": true");
      }
      return;
    }
    if (!period) root.get("loop").fail("\"loop\" is true but \"period\" is missing");
    motion.period = period->number();
    if (motion.period <= 0) {
      period->fail("\"period\" must be positive, is " + shortest_text(motion.period) + " s");
    }
  }

  static StartOrientation read_orientation(const JsonField& field) {
    const JsonObject value =
        field.object("an object with \"roll\", \"pitch\" and \"yaw\"").in(" in " + field.name());
    value.allow_only(kOrientationFields);
    const auto angle = [&](const char* name) {
      return degrees_to_radians(value.number_or(name, 0.0));
    };
    return StartOrientation{angle("roll"), angle("pitch"), angle("yaw")};
  }

  void read_keys(const JsonObject& root, Motion& motion) const {
    const JsonArray keys = root.get("keys").array();
    if (keys.empty()) keys.fail("\"keys\" is empty: a motion needs at least one key");
    for (std::size_t i = 0; i < keys.size(); ++i) {
      motion.keys.push_back(
          read_key(keys[i].named("").with_prefix("key " + std::to_string(i) + ": "), i, motion));
    }
    check_every_joint_is_set(keys, motion);
    if (motion.loop && motion.period <= motion.keys.back().time) {
      root.get("period").fail("\"period\" " + shortest_text(motion.period) +
                              " s must be greater than the last key's time " +
                              shortest_text(motion.keys.back().time) +
                              " s (the keys of a loop lie in [0, period))");
    }
  }

  Key read_key(const JsonField& field, std::size_t index, const Motion& motion) const {
    const JsonObject value = field.object();
    value.allow_only(kKeyFields);

    Key key;
    const JsonField time = value.get("time");
    key.time = time.number();
    if (key.time < 0) {
      time.fail("\"time\" is " + shortest_text(key.time) + " s; times must not be negative");
    }
    if (index > 0 && !(key.time > motion.keys.back().time)) {
      time.fail("\"time\" " + shortest_text(key.time) + " s is not after the previous key's time " +
                shortest_text(motion.keys.back().time) + " s (times must strictly increase)");
    }
    if (const auto interp = value.find("interp")) key.interp = read_interpolation(*interp);
    read_pose(value.get("pose"), key);
    return key;
  }

  // Version 2's partial keys could leave a joint to no key, and then it would have no curve.
  void check_every_joint_is_set(const JsonArray& keys, const Motion& motion) const {
    std::vector<std::string> unset;
    for (std::size_t j = 0; j < joints_.names().size(); ++j) {
      if (std::none_of(motion.keys.begin(), motion.keys.end(),
                       [&](const Key& key) { return key.sets(j); }))
        unset.push_back(joints_.names()[j]);
    }
    if (!unset.empty()) keys.fail("no key sets " + joint_list_text(unset));
  }

  static Interpolation read_interpolation(const JsonField& field) {
    const std::string name = field.string();
    if (const auto interp = interpolation_from_name(name)) return *interp;
    field.fail("unknown interpolation " + json_quoted(name) +
               did_you_mean(name, {"step", "linear", "cubic"}) +
               "; expected \"step\", \"linear\" or \"cubic\"");
  }

  // Version 1: every joint. Version 2: the joints the key sets (at least one), the others
  // interpolated across it.
  void read_pose(const JsonField& field, Key& key) const {
    const JsonObject pose = field.object("an object of joint angles");
    std::vector<double> angles(robot_joints_.size());
    std::vector<bool> given(robot_joints_.size(), false);
    for (const JsonField& member : pose.members()) {
      const std::string& name = member.pointer().back();
      const auto slot = joints_.find(name);
      if (!slot) member.fail(joints_.unknown(name));
      const JointLimit& joint = robot_joints_[*slot];
      const double degrees = member.number();
      const double radians = degrees_to_radians(degrees);
      if (auto problem = angle_limit_problem(joint, radians, degrees)) member.fail(*problem);
      angles[*slot] = radians;
      given[*slot] = true;
    }
    std::vector<std::string> missing;
    for (std::size_t j = 0; j < given.size(); ++j) {
      if (!given[j]) missing.push_back(joints_.names()[j]);
    }
    if (version_ < 2 && !missing.empty()) {
      field.fail("\"pose\" is missing " + joint_list_text(missing) +
                 " (a version 1 key sets every joint; version 2 allows partial keys)");
    }
    if (missing.size() == given.size()) field.fail("\"pose\" sets no joint");
    key.angles = std::move(angles);
    if (!missing.empty()) key.set = std::move(given);
  }

  // "joint \"a\"" or "3 joints: \"a\", \"b\", \"c\"", at most kMaxNamesListed names.
  static std::string joint_list_text(const std::vector<std::string>& missing) {
    std::string text =
        missing.size() == 1 ? "joint " : std::to_string(missing.size()) + " joints: ";
    for (std::size_t i = 0; i < std::min(missing.size(), kMaxNamesListed); ++i) {
      text += (i > 0 ? ", " : "") + json_quoted(missing[i]);
    }
    if (missing.size() > kMaxNamesListed) {
      text += " and " + std::to_string(missing.size() - kMaxNamesListed) + " more";
    }
    return text;
  }

  const JsonInput input_;
  std::int64_t version_ = kMotionFormatVersion;  // of the file being read
  const std::vector<JointLimit>& robot_joints_;
  RobotJointNames joints_;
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
