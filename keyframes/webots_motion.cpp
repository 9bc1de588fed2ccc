// Webots .motion files: reading the pose list into keys, writing a motion as a pose list.
#include "keyframes/webots_motion.h"
#include "keyframes/robot_joint_names.h"

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "keyframes/io/comma_fields.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/json_fields.h"
#include "keyframes/io/number_text.h"
#include "keyframes/motion_validate.h"
#include "keyframes/unkeyed_joints.h"

namespace sg {

namespace {

constexpr std::string_view kUnsetValue = "*";
constexpr long long kMsPerMinute = 60'000;

bool all_digits(std::string_view text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

// "MM:SS:mmm" (minutes of one or more digits, seconds 00-59, milliseconds 000-999) in ms.
std::optional<long long> webots_time_ms(std::string_view text) {
  const auto first = text.find(':');
  const auto second = first == std::string_view::npos ? first : text.find(':', first + 1);
  if (second == std::string_view::npos) return std::nullopt;
  const std::string_view minutes = text.substr(0, first);
  const std::string_view seconds = text.substr(first + 1, second - first - 1);
  const std::string_view millis = text.substr(second + 1);
  if (!all_digits(minutes) || minutes.size() > 6 || !all_digits(seconds) || seconds.size() != 2 ||
      !all_digits(millis) || millis.size() != 3)
    return std::nullopt;
  const long long s = std::stoll(std::string(seconds));
  if (s >= 60) return std::nullopt;
  return std::stoll(std::string(minutes)) * kMsPerMinute + s * 1000 +
         std::stoll(std::string(millis));
}

std::string padded(long long value, std::size_t width) {
  std::string text = std::to_string(value);
  if (text.size() < width) text.insert(0, width - text.size(), '0');
  return text;
}

std::string webots_time_text(long long ms) {
  std::string text = padded(ms / kMsPerMinute, 2);
  text += ':';
  text += padded(ms / 1000 % 60, 2);
  text += ':';
  text += padded(ms % 1000, 3);
  return text;
}

class WebotsReader {
 public:
  WebotsReader(const std::string& file, const std::vector<JointLimit>& robot_joints)
      : file_(file), robot_joints_(robot_joints), joints_(robot_joints) {}

  ImportedMotion read(std::string_view text, const std::string& name) {
    const std::vector<TextLine> lines = non_blank_lines(text);
    if (lines.empty()) fail(0, "the file is empty; a Webots motion starts with \"#WEBOTS_MOTION\"");
    read_header(lines.front());
    if (lines.size() == 1) {
      fail(lines.front().number, "no poses after the header: a motion needs at least one");
    }
    ImportedMotion result;
    Motion& motion = result.motion;
    motion.name = name;
    motion.joints = joints_.names();
    for (std::size_t i = 1; i < lines.size(); ++i) motion.keys.push_back(read_pose(lines[i]));
    result.unkeyed_joints = set_unkeyed_joints_to_rest(motion, robot_joints_);
    return result;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& reason) const {
    throw InputError(file_, line, reason);
  }

  void read_header(const TextLine& line) {
    const std::vector<std::string_view> fields = comma_fields(line.text);
    if (fields[0] != kWebotsMotionMagic) {
      fail(line.number,
           "not a Webots motion: the first line must start with \"#WEBOTS_MOTION,V1.0,\"");
    }
    if (fields.size() < 2 || fields[1] != kWebotsMotionVersion) {
      fail(line.number, "unsupported Webots motion version " +
                            json_quoted(fields.size() < 2 ? "" : fields[1]) +
                            "; expected \"V1.0\"");
    }
    if (fields.size() < 3) fail(line.number, "the header names no joints");
    std::vector<bool> listed(robot_joints_.size(), false);
    for (std::size_t f = 2; f < fields.size(); ++f) {
      const std::string joint(fields[f]);
      const auto slot = joints_.find(joint);
      if (joint.empty()) fail(line.number, "joint " + std::to_string(f - 1) + " has no name");
      if (!slot) fail(line.number, joints_.unknown(joint));
      if (listed[*slot]) fail(line.number, "joint " + json_quoted(joint) + " is listed twice");
      listed[*slot] = true;
      columns_.push_back(*slot);
    }
  }

  Key read_pose(const TextLine& line) {
    const std::vector<std::string_view> fields = comma_fields(line.text);
    if (fields.size() != columns_.size() + 2) {
      fail(line.number, "the pose has " + std::to_string(fields.size()) + " fields; expected " +
                            std::to_string(columns_.size() + 2) + " (time, name and " +
                            std::to_string(columns_.size()) + " joint values)");
    }
    const auto ms = webots_time_ms(fields[0]);
    if (!ms) fail(line.number, "time " + json_quoted(fields[0]) + " is not MM:SS:mmm");
    if (previous_ms_ && *ms <= *previous_ms_) {
      fail(line.number, "time " + std::string(fields[0]) + " is not after the previous pose's " +
                            webots_time_text(*previous_ms_) + " (times must strictly increase)");
    }
    previous_ms_ = *ms;

    Key key{static_cast<double>(*ms) / 1000.0, std::vector<double>(robot_joints_.size(), 0.0),
            Interpolation::Linear, std::vector<bool>(robot_joints_.size(), false)};
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const std::string_view field = fields[c + 2];
      if (field == kUnsetValue) continue;
      const JointLimit& joint = robot_joints_[columns_[c]];
      const auto radians = finite_number(field);
      if (!radians) {
        fail(line.number, json_quoted(joint.name) + ": " + json_quoted(field) +
                              " is not a finite number of radians or \"*\"");
      }
      if (auto problem = angle_limit_problem(joint, *radians)) {
        *problem += " (";
        *problem += field;
        *problem += " rad)";
        fail(line.number, *problem);
      }
      key.angles[columns_[c]] = *radians;
      key.set[columns_[c]] = true;
    }
    if (key.set_count(robot_joints_.size()) == 0) {
      fail(line.number, "the pose sets no joint (every value is \"*\")");
    }
    return key;
  }

  const std::string& file_;
  const std::vector<JointLimit>& robot_joints_;
  RobotJointNames joints_;
  std::vector<std::size_t> columns_;  // the robot joint of each value column
  std::optional<long long> previous_ms_;
};

// The poses of an exported motion, by millisecond. An anchored pose is at a key, a step's hold
// or an end of the motion and keeps its exact time; a cubic sample is at its millisecond.
class PoseList {
 public:
  PoseList(std::size_t joints, long long end_ms) : joints_(joints), end_ms_(end_ms) {}

  // joint: the joint that needs the pose, or every joint.
  void anchor(long long ms, double t, std::optional<std::size_t> joint) {
    if (ms < 0 || ms > end_ms_) return;
    auto [it, inserted] = poses_.try_emplace(ms, Pose{t, std::vector<bool>(joints_), true});
    Pose& pose = it->second;
    if (!inserted && pose.anchored && pose.t != t) {
      throw std::invalid_argument("poses at " + rounded_text(pose.t, 6) + " s and " +
                                  rounded_text(t, 6) + " s would both fall on " +
                                  webots_time_text(ms) + " (Webots times are whole milliseconds)");
    }
    pose.t = t;
    pose.anchored = true;
    need(pose, joint);
  }

  void sample(long long ms, std::size_t joint) {
    if (ms < 0 || ms > end_ms_) return;
    const double t = static_cast<double>(ms) / 1000.0;
    need(poses_.try_emplace(ms, Pose{t, std::vector<bool>(joints_), false}).first->second, joint);
  }

  std::string text(const Motion& motion) const {
    std::string out(kWebotsMotionMagic);
    out += ',';
    out += kWebotsMotionVersion;
    for (const std::string& joint : motion.joints) {
      out += ',';
      out += joint;
    }
    out += '\n';
    int number = 0;
    for (const auto& [ms, pose] : poses_) {
      const Eigen::VectorXd q = motion.sample(pose.t);
      out += webots_time_text(ms);
      out += ",Pose";
      out += std::to_string(++number);
      for (std::size_t j = 0; j < joints_; ++j) {
        out += ',';
        out += pose.needed[j] ? shortest_text(q[static_cast<Eigen::Index>(j)]) : kUnsetValue;
      }
      out += '\n';
    }
    return out;
  }

 private:
  struct Pose {
    double t;
    std::vector<bool> needed;
    bool anchored;
  };

  void need(Pose& pose, std::optional<std::size_t> joint) const {
    if (joint) {
      pose.needed[*joint] = true;
    } else {
      pose.needed.assign(joints_, true);
    }
  }

  std::size_t joints_;
  long long end_ms_;
  std::map<long long, Pose> poses_;
};

long long to_ms(double seconds) {
  return std::llround(seconds * 1000.0);
}

// One segment of a joint's curve, from a key that sets it to the next one that does.
struct JointSegment {
  double start, end;  // seconds; for a loop, possibly shifted by a period
  long long start_ms, end_ms;
  Interpolation interp;
};

// The segments of joint j that overlap [0, duration()]; for a loop those of the period before
// and of the seam too.
std::vector<JointSegment> joint_segments(const Motion& motion, std::size_t j) {
  std::vector<std::size_t> setting;
  for (std::size_t k = 0; k < motion.keys.size(); ++k) {
    if (motion.keys[k].sets(j)) setting.push_back(k);
  }
  struct Point {
    double t;
    long long ms;
    Interpolation interp;
  };
  std::vector<Point> points;
  const int copies = motion.loop ? 2 : 1;  // a loop: the period before (-1) and this one
  const long long period_ms = to_ms(motion.period);
  for (int copy = 1 - copies; copy <= 0; ++copy) {
    for (const std::size_t k : setting) {
      const Key& key = motion.keys[k];
      points.push_back(
          {key.time + copy * motion.period, to_ms(key.time) + copy * period_ms, key.interp});
    }
  }
  if (motion.loop) {
    const Key& first = motion.keys[setting.front()];
    points.push_back({first.time + motion.period, to_ms(first.time) + period_ms, first.interp});
  }
  std::vector<JointSegment> segments;
  for (std::size_t p = 0; p + 1 < points.size(); ++p) {
    segments.push_back(
        {points[p].t, points[p + 1].t, points[p].ms, points[p + 1].ms, points[p].interp});
  }
  return segments;
}

}  // namespace

ImportedMotion parse_webots_motion(std::string_view text, const std::string& file_label,
                                   const std::vector<JointLimit>& robot_joints,
                                   const std::string& name) {
  return WebotsReader(file_label, robot_joints).read(text, name);
}

std::string webots_motion_text(const Motion& motion) {
  if (motion.keys.empty()) throw std::invalid_argument("the motion has no keys");
  const double end = motion.duration();
  PoseList poses(motion.joints.size(), to_ms(end));
  poses.anchor(0, 0.0, std::nullopt);
  poses.anchor(to_ms(end), end, std::nullopt);
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    for (const Key& key : motion.keys) {
      if (key.sets(j)) poses.anchor(to_ms(key.time), key.time, j);
    }
    for (const JointSegment& s : joint_segments(motion, j)) {
      if (s.interp == Interpolation::Step) {
        poses.anchor(s.end_ms - 1, static_cast<double>(s.end_ms - 1) / 1000.0, j);
      } else if (s.interp == Interpolation::Cubic) {
        for (long long ms = s.start_ms + kWebotsCubicStepMs; ms < s.end_ms;
             ms += kWebotsCubicStepMs)
          poses.sample(ms, j);
      }
    }
  }
  return poses.text(motion);
}

}  // namespace sg
