#include "core/robot/robot_side_file.h"

#include "keyframes/io/json_document.h"
#include "keyframes/io/json_fields.h"

namespace sg {

namespace {

constexpr const char* kSideFileFormat = "sensegraph-robot-side";
constexpr int kSideFileVersion = 1;

void apply_servo(const JsonObject& obj, ServoParams& servo) {
  obj.allow_only({"kp", "ki", "kd", "friction", "max_torque", "max_speed"});
  servo.kp = obj.number_or("kp", servo.kp, NumberRange::positive());
  servo.ki = obj.number_or("ki", servo.ki, NumberRange::non_negative());
  servo.kd = obj.number_or("kd", servo.kd, NumberRange::non_negative());
  servo.friction = obj.number_or("friction", servo.friction, NumberRange::non_negative());
  servo.max_torque = obj.number_or("max_torque", servo.max_torque, NumberRange::positive());
  servo.max_speed = obj.number_or("max_speed", servo.max_speed, NumberRange::positive());
}

void apply_side_document(RobotModel& model, const JsonDocument& doc) {
  const JsonInput input(doc);
  const JsonObject top = json_root_object(input, "robot side");
  check_json_format(top, "robot side", kSideFileFormat, kSideFileVersion);
  top.allow_only({"format", "version", "description", "servo_defaults", "servos", "sensors"});
  if (const auto description = top.find("description")) description->string();

  if (const auto defaults = top.find("servo_defaults")) {
    const JsonObject obj = defaults->object().in(" in \"servo_defaults\"");
    for (RobotJoint& j : model.joints) apply_servo(obj, j.servo);
  }
  if (const auto servos = top.find("servos")) {
    for (const JsonField& servo : servos->object().members()) {
      const std::string& name = servo.pointer().back();
      const int j = model.joint_index(name);
      if (j < 0) servo.fail("unknown joint " + json_quoted(name));
      const JsonObject obj = servo.named("servo " + servo.name()).object();
      apply_servo(obj.in(" in servo " + servo.name()), model.joints[j].servo);
    }
  }
  if (const auto sensors_field = top.find("sensors")) {
    const JsonObject s = sensors_field->object().in(" in \"sensors\"");
    s.allow_only({"encoder_sigma_rad", "fsr_sigma_n", "fsr_time_constant_s", "noise"});
    SensorModel& sensors = model.sensors;
    sensors.encoder_sigma =
        s.number_or("encoder_sigma_rad", sensors.encoder_sigma, NumberRange::positive());
    sensors.fsr_sigma = s.number_or("fsr_sigma_n", sensors.fsr_sigma, NumberRange::positive());
    // 0 is allowed: raw contact forces (docs/robot.md, "FSR response").
    sensors.fsr_time_constant =
        s.number_or("fsr_time_constant_s", sensors.fsr_time_constant, NumberRange::non_negative());
    sensors.noise_enabled = s.boolean_or("noise", sensors.noise_enabled);
  }
}

}  // namespace

void apply_side_file_text(RobotModel& model, const std::string& text, const std::string& label) {
  apply_side_document(model, JsonDocument::parse(text, label));
}

void apply_side_file(RobotModel& model, const std::string& path) {
  apply_side_document(model, JsonDocument::load_file(path));
}

}  // namespace sg
