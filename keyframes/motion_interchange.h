// Motion files of every format sensegraph reads and writes, chosen by the file's extension:
// ".json" (sensegraph's own, motion_file.h), ".motion" (Webots, webots_motion.h) and ".csv"
// (q(t) tables, motion_csv.h). `sensegraph convert` and the app's File > Open use these.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "keyframes/imported_motion.h"
#include "keyframes/motion.h"
#include "keyframes/motion_csv.h"

namespace sg {

enum class MotionFormat { Json, Webots, Csv };

// By the extension, ignoring case: .json, .motion, .csv; nullopt for any other.
std::optional<MotionFormat> motion_format_for_path(const std::string& path);
const char* motion_format_name(MotionFormat format);  // "JSON", "Webots motion", "CSV"

// How a conversion samples (CSV out) and decimates (CSV in).
struct InterchangeOptions {
  double rate_hz = kDefaultCsvRateHz;
  double tolerance_deg = kDefaultCsvToleranceDeg;
};

// Reads a motion file of any of the formats. An imported one (.motion, .csv) is named after
// the file's stem. Throws InputError(path, line, reason) for a bad file or an unknown extension.
ImportedMotion load_any_motion(const std::string& path, const std::vector<JointLimit>& robot_joints,
                               const InterchangeOptions& options = {});

// The text of the motion in the format. Throws std::invalid_argument when the motion cannot be
// written in it (Webots: two poses on one millisecond; CSV: a bad rate).
std::string motion_text(const Motion& motion, MotionFormat format,
                        const InterchangeOptions& options = {});

}  // namespace sg
