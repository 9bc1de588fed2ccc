// Writing motion files. nlohmann::ordered_json keeps fields in the order they are added, so the
// file reads top-down like the documentation and diffs of edited motions stay small.
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "keyframes/angle_units.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/motion_file.h"

namespace sg {

namespace {

using OrderedJson = nlohmann::ordered_json;

// nlohmann would write a NaN or an infinity as null, giving a file that cannot be read back.
double finite(double x, const std::string& what) {
  if (!std::isfinite(x))
    throw std::invalid_argument("cannot write motion: " + what + " is not finite");
  return x;
}

double file_degrees(double radians, const std::string& what) {
  const double degrees = degrees_for_file(finite(radians, what));
  // Mirroring a zero roll or yaw angle gives -0; "-0.0" in a file would only puzzle its reader,
  // and it reads back equal (though not bitwise) either way.
  return degrees == 0 ? 0.0 : degrees;
}

OrderedJson key_json(const Motion& motion, std::size_t index) {
  const Key& key = motion.keys[index];
  const std::string where = "key " + std::to_string(index);
  if (key.angles.size() != motion.joints.size()) {
    throw std::invalid_argument("cannot write motion: " + where + " has " +
                                std::to_string(key.angles.size()) + " angles for " +
                                std::to_string(motion.joints.size()) + " joints");
  }
  OrderedJson pose = OrderedJson::object();
  if (!key.set.empty() && key.set.size() != motion.joints.size()) {
    throw std::invalid_argument("cannot write motion: " + where + " has " +
                                std::to_string(key.set.size()) + " set flags for " +
                                std::to_string(motion.joints.size()) + " joints");
  }
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    if (!key.sets(j)) continue;
    pose[motion.joints[j]] = file_degrees(key.angles[j], where + " angle of " + motion.joints[j]);
  }
  OrderedJson json;
  json["time"] = finite(key.time, where + " time");
  json["interp"] = std::string(interpolation_name(key.interp));
  json["pose"] = std::move(pose);
  return json;
}

}  // namespace

std::string motion_to_json(const Motion& motion) {
  OrderedJson json;
  json["format"] = std::string(kMotionFormatName);
  json["version"] = motion.has_partial_keys() ? kMotionFormatVersion : 1;
  json["name"] = motion.name;
  if (!motion.description.empty()) json["description"] = motion.description;
  json["loop"] = motion.loop;
  if (motion.loop) json["period"] = finite(motion.period, "period");
  json["start_orientation_deg"] = {
      {"roll", file_degrees(motion.start.roll, "start roll")},
      {"pitch", file_degrees(motion.start.pitch, "start pitch")},
      {"yaw", file_degrees(motion.start.yaw, "start yaw")},
  };
  OrderedJson keys = OrderedJson::array();
  for (std::size_t i = 0; i < motion.keys.size(); ++i) keys.push_back(key_json(motion, i));
  json["keys"] = std::move(keys);
  try {
    return json.dump(2) + "\n";
  } catch (const nlohmann::json::type_error&) {  // only raised for invalid UTF-8
    throw std::invalid_argument(
        std::string("cannot write motion: a name or the description is "
                    "not valid UTF-8"));
  }
}

void save_motion(const Motion& motion, const std::string& path) {
  write_file_atomically(path, motion_to_json(motion));
}

}  // namespace sg
