#include "keyframes/motion_interchange.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "keyframes/io/input_error.h"
#include "keyframes/io/input_file.h"
#include "keyframes/motion_file.h"
#include "keyframes/webots_motion.h"

namespace sg {

std::optional<MotionFormat> motion_format_for_path(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".json") return MotionFormat::Json;
  if (extension == ".motion") return MotionFormat::Webots;
  if (extension == ".csv") return MotionFormat::Csv;
  return std::nullopt;
}

const char* motion_format_name(MotionFormat format) {
  switch (format) {
    case MotionFormat::Json:
      return "JSON";
    case MotionFormat::Webots:
      return "Webots motion";
    case MotionFormat::Csv:
      return "CSV";
  }
  return "?";
}

ImportedMotion load_any_motion(const std::string& path, const std::vector<JointLimit>& robot_joints,
                               const InterchangeOptions& options) {
  const auto format = motion_format_for_path(path);
  if (!format) {
    throw InputError(path, 0,
                     "unknown motion file extension; expected .json, .motion (Webots) or .csv");
  }
  if (*format == MotionFormat::Json)
    return ImportedMotion{load_motion(path, robot_joints), {}, 0, 0};
  const std::string text = read_input_file(path);
  const std::string name = std::filesystem::path(path).stem().string();
  if (*format == MotionFormat::Webots) return parse_webots_motion(text, path, robot_joints, name);
  return parse_motion_csv(text, path, robot_joints, name, options.tolerance_deg);
}

std::string motion_text(const Motion& motion, MotionFormat format,
                        const InterchangeOptions& options) {
  switch (format) {
    case MotionFormat::Json:
      return motion_to_json(motion);
    case MotionFormat::Webots:
      return webots_motion_text(motion);
    case MotionFormat::Csv:
      return motion_csv_text(motion, options.rate_hz);
  }
  return {};
}

}  // namespace sg
