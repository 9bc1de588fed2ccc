// CSV tables of q(t): writing samples, reading and decimating them.
#include "keyframes/motion_csv.h"
#include "keyframes/robot_joint_names.h"

#include <cmath>
#include <stdexcept>

#include "keyframes/angle_units.h"
#include "keyframes/io/comma_fields.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/json_fields.h"
#include "keyframes/io/number_text.h"
#include "keyframes/motion_validate.h"
#include "keyframes/pose_decimation.h"
#include "keyframes/unkeyed_joints.h"

namespace sg {

namespace {

std::string csv_row(double t, const Eigen::VectorXd& q) {
  std::string row = shortest_text(t);
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    row += ',';
    row += shortest_text(degrees_for_file(q[j]));
  }
  row += '\n';
  return row;
}

// The table as read: sample times and, per sample, the radians of the columns' joints.
struct CsvTable {
  std::vector<std::size_t> columns;  // robot joint of each value column
  std::vector<double> times;
  std::vector<std::vector<double>> rows;
};

class CsvReader {
 public:
  CsvReader(const std::string& file, const std::vector<JointLimit>& robot_joints)
      : file_(file), robot_joints_(robot_joints), joints_(robot_joints) {}

  CsvTable read(std::string_view text) {
    const std::vector<TextLine> lines = non_blank_lines(text);
    if (lines.empty()) fail(0, "the file is empty; a table starts with \"time_s,<joint>,...\"");
    read_header(lines.front());
    if (lines.size() == 1) {
      fail(lines.front().number, "no rows after the header: a motion needs at least one");
    }
    for (std::size_t i = 1; i < lines.size(); ++i) read_row(lines[i]);
    return std::move(table_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& reason) const {
    throw InputError(file_, line, reason);
  }

  void read_header(const TextLine& line) {
    const std::vector<std::string_view> fields = comma_fields(line.text);
    if (fields[0] != "time_s" && fields[0] != "time") {
      fail(line.number, "the first column is " + json_quoted(fields[0]) +
                            "; expected \"time_s\" (or \"time\"), in seconds");
    }
    if (fields.size() < 2) fail(line.number, "the header names no joints");
    std::vector<bool> listed(robot_joints_.size(), false);
    for (std::size_t f = 1; f < fields.size(); ++f) {
      const std::string joint(fields[f]);
      const auto slot = joints_.find(joint);
      if (!slot) fail(line.number, joints_.unknown(joint));
      if (listed[*slot]) fail(line.number, "joint " + json_quoted(joint) + " is listed twice");
      listed[*slot] = true;
      table_.columns.push_back(*slot);
    }
  }

  void read_row(const TextLine& line) {
    const std::vector<std::string_view> fields = comma_fields(line.text);
    const std::size_t width = table_.columns.size() + 1;
    if (fields.size() != width) {
      fail(line.number, "the row has " + std::to_string(fields.size()) + " fields; expected " +
                            std::to_string(width) + " (time and " + std::to_string(width - 1) +
                            " joint angles)");
    }
    const auto t = finite_number(fields[0]);
    if (!t) fail(line.number, "time " + json_quoted(fields[0]) + " is not a finite number");
    if (*t < 0) fail(line.number, "time " + shortest_text(*t) + " s is negative");
    if (!table_.times.empty() && !(*t > table_.times.back())) {
      fail(line.number, "time " + shortest_text(*t) + " s is not after the previous row's " +
                            shortest_text(table_.times.back()) +
                            " s (times must strictly increase)");
    }
    std::vector<double> row;
    for (std::size_t c = 0; c < table_.columns.size(); ++c) {
      const JointLimit& joint = robot_joints_[table_.columns[c]];
      const auto degrees = finite_number(fields[c + 1]);
      if (!degrees) {
        fail(line.number, json_quoted(joint.name) + ": " + json_quoted(fields[c + 1]) +
                              " is not a finite number of degrees");
      }
      const double radians = degrees_to_radians(*degrees);
      if (auto problem = angle_limit_problem(joint, radians, *degrees)) fail(line.number, *problem);
      row.push_back(radians);
    }
    table_.times.push_back(*t);
    table_.rows.push_back(std::move(row));
  }

  const std::string& file_;
  const std::vector<JointLimit>& robot_joints_;
  RobotJointNames joints_;
  CsvTable table_;
};

}  // namespace

std::string motion_csv_text(const Motion& motion, double rate_hz) {
  if (!(rate_hz > 0) || !std::isfinite(rate_hz)) {
    throw std::invalid_argument("the sample rate must be a positive number of Hz, is " +
                                shortest_text(rate_hz));
  }
  const double end = motion.duration();
  if (end * rate_hz > static_cast<double>(kMaxCsvRows)) {
    throw std::invalid_argument("sampling " + shortest_text(end) + " s at " +
                                shortest_text(rate_hz) + " Hz gives more than " +
                                std::to_string(kMaxCsvRows) + " rows");
  }
  std::string text = "time_s";
  for (const std::string& joint : motion.joints) {
    text += ',';
    text += joint;
  }
  text += '\n';
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    if (!(t < end)) break;
    text += csv_row(t, motion.sample(t));
  }
  text += csv_row(end, motion.sample(end));
  return text;
}

ImportedMotion parse_motion_csv(std::string_view text, const std::string& file_label,
                                const std::vector<JointLimit>& robot_joints,
                                const std::string& name, double tolerance_deg) {
  const CsvTable table = CsvReader(file_label, robot_joints).read(text);
  const Decimation decimation =
      decimate_samples(table.times, table.rows, degrees_to_radians(tolerance_deg));

  ImportedMotion result;
  Motion& motion = result.motion;
  motion.name = name;
  for (const JointLimit& joint : robot_joints) motion.joints.push_back(joint.name);
  for (const std::size_t i : decimation.kept) {
    Key key{table.times[i], std::vector<double>(robot_joints.size(), 0.0), Interpolation::Linear,
            std::vector<bool>(robot_joints.size(), false)};
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      key.angles[table.columns[c]] = table.rows[i][c];
      key.set[table.columns[c]] = true;
    }
    motion.keys.push_back(std::move(key));
  }
  result.unkeyed_joints = set_unkeyed_joints_to_rest(motion, robot_joints);
  result.samples = table.times.size();
  result.max_error_deg = radians_to_degrees(decimation.max_error);
  return result;
}

}  // namespace sg
