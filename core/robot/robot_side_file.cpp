#include "core/robot/robot_side_file.h"

#include <cmath>
#include <cstdint>
#include <set>

#include "keyframes/io/input_error.h"
#include "keyframes/io/json_document.h"

namespace sg {

namespace {

using Json = nlohmann::json;
using Ptr = Json::json_pointer;

void reject_unknown_fields(const JsonDocument& doc, const Ptr& at, const Json& obj,
                           const std::set<std::string>& known) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!known.count(it.key())) doc.fail(at / it.key(), "unknown field '" + it.key() + "'");
}

const Json& object_at(const JsonDocument& doc, const Ptr& at) {
  const Json& v = doc.root()[at];
  if (!v.is_object()) doc.fail(at, "'" + at.to_string() + "' must be an object");
  return v;
}

double positive_number(const JsonDocument& doc, const Ptr& at) {
  const Json& v = doc.root()[at];
  if (!v.is_number()) doc.fail(at, "'" + at.back() + "' must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x <= 0)
    doc.fail(at, "'" + at.back() + "' must be a positive finite number");
  return x;
}

double non_negative_number(const JsonDocument& doc, const Ptr& at) {
  const Json& v = doc.root()[at];
  if (!v.is_number()) doc.fail(at, "'" + at.back() + "' must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < 0)
    doc.fail(at, "'" + at.back() + "' must be a non-negative finite number");
  return x;
}

void apply_servo(const JsonDocument& doc, const Ptr& at, ServoParams& servo) {
  const Json& obj = object_at(doc, at);
  reject_unknown_fields(doc, at, obj, {"kp", "kd", "friction", "max_torque", "max_speed"});
  if (obj.contains("kp")) servo.kp = positive_number(doc, at / "kp");
  if (obj.contains("kd")) servo.kd = non_negative_number(doc, at / "kd");
  if (obj.contains("friction")) servo.friction = non_negative_number(doc, at / "friction");
  if (obj.contains("max_torque")) servo.max_torque = positive_number(doc, at / "max_torque");
  if (obj.contains("max_speed")) servo.max_speed = positive_number(doc, at / "max_speed");
}

}  // namespace

static void apply_side_document(RobotModel& model, const JsonDocument& doc) {
  const Ptr root;
  const Json& top = object_at(doc, root);
  reject_unknown_fields(
      doc, root, top, {"format", "version", "description", "servo_defaults", "servos", "sensors"});
  // Type checks before any get<>(): nlohmann throws its own type_error for a number read as a
  // string, and get<int>() of a 64-bit number wraps (4294967297 would read as version 1).
  const auto format = top.find("format");
  if (format == top.end() || !format->is_string() || *format != "sensegraph-robot-side")
    doc.fail(root / "format", "'format' must be \"sensegraph-robot-side\"");
  const auto version = top.find("version");
  if (version == top.end() || !version->is_number_integer())
    doc.fail(root / "version", "'version' must be an integer");
  if (version->is_number_unsigned() && version->get<std::uint64_t>() > 1)
    doc.fail(root / "version", "format version " + version->dump() +
                                   " is newer than this sensegraph reads (version 1); update "
                                   "sensegraph to read this file");
  if (!version->is_number_unsigned() || version->get<std::uint64_t>() != 1)
    doc.fail(root / "version",
             "unsupported version " + version->dump() + " (this build reads version 1)");
  if (top.contains("description") && !top["description"].is_string())
    doc.fail(root / "description", "'description' must be a string");

  if (top.contains("servo_defaults"))
    for (RobotJoint& j : model.joints) apply_servo(doc, root / "servo_defaults", j.servo);
  if (top.contains("servos")) {
    const Json& servos = object_at(doc, root / "servos");
    for (auto it = servos.begin(); it != servos.end(); ++it) {
      const int j = model.joint_index(it.key());
      if (j < 0) doc.fail(root / "servos" / it.key(), "unknown joint '" + it.key() + "'");
      apply_servo(doc, root / "servos" / it.key(), model.joints[j].servo);
    }
  }
  if (top.contains("sensors")) {
    const Ptr at = root / "sensors";
    const Json& s = object_at(doc, at);
    reject_unknown_fields(doc, at, s,
                          {"encoder_sigma_rad", "fsr_sigma_n", "fsr_time_constant_s", "noise"});
    if (s.contains("encoder_sigma_rad"))
      model.sensors.encoder_sigma = positive_number(doc, at / "encoder_sigma_rad");
    if (s.contains("fsr_sigma_n"))
      model.sensors.fsr_sigma = positive_number(doc, at / "fsr_sigma_n");
    // 0 is allowed: raw contact forces (docs/robot.md, "FSR response").
    if (s.contains("fsr_time_constant_s"))
      model.sensors.fsr_time_constant = non_negative_number(doc, at / "fsr_time_constant_s");
    if (s.contains("noise")) {
      if (!s["noise"].is_boolean()) doc.fail(at / "noise", "'noise' must be true or false");
      model.sensors.noise_enabled = s["noise"].get<bool>();
    }
  }
}

void apply_side_file_text(RobotModel& model, const std::string& text, const std::string& label) {
  apply_side_document(model, JsonDocument::parse(text, label));
}

void apply_side_file(RobotModel& model, const std::string& path) {
  apply_side_document(model, JsonDocument::load_file(path));
}

}  // namespace sg
