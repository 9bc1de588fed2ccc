#include <climits>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <set>
#include <string>

#include "core/graph/graph_compatibility.h"
#include "core/graph/graph_file.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/json_document.h"

namespace sg {

namespace {

using json = nlohmann::json;
using Pointer = json::json_pointer;

// Typed access to the document that fails with the line of the offending value.
class Reader {
 public:
  explicit Reader(const JsonDocument& doc) : doc_(doc) {}

  [[noreturn]] void fail(const Pointer& p, const std::string& reason) const {
    doc_.fail(p, reason);
  }

  const json& at(const Pointer& p) const { return doc_.root()[p]; }

  // The object at p, which may hold only the given keys, all of them required.
  void object(const Pointer& p, std::initializer_list<const char*> keys,
              const std::string& what) const {
    const json& v = at(p);
    if (!v.is_object()) fail(p, what + " must be an object");
    for (const char* key : keys) {
      if (!v.contains(key)) fail(p, what + " has no \"" + key + "\"");
    }
    for (const auto& [key, value] : v.items()) {
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) fail(p / key, what + " has an unknown field \"" + key + "\"");
    }
  }

  double number(const Pointer& p, const std::string& what) const {
    const json& v = at(p);
    if (!v.is_number()) fail(p, what + " must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(p, what + " must be finite");
    return x;
  }
  double positive(const Pointer& p, const std::string& what) const {
    const double x = number(p, what);
    if (!(x > 0.0)) fail(p, what + " must be > 0");
    return x;
  }
  std::int64_t integer(const Pointer& p, const std::string& what, std::int64_t min,
                       std::int64_t max = INT64_MAX) const {
    const json& v = at(p);
    if (!v.is_number_integer()) fail(p, what + " must be an integer");
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t{INT64_MAX}) {
      fail(p, what + " is too large");
    }
    const auto x = v.get<std::int64_t>();
    if (x < min) fail(p, what + " must be >= " + std::to_string(min));
    if (x > max) fail(p, what + " must be <= " + std::to_string(max));
    return x;
  }
  std::string string(const Pointer& p, const std::string& what) const {
    const json& v = at(p);
    if (!v.is_string()) fail(p, what + " must be a string");
    return v.get<std::string>();
  }
  bool boolean(const Pointer& p, const std::string& what) const {
    const json& v = at(p);
    if (!v.is_boolean()) fail(p, what + " must be true or false");
    return v.get<bool>();
  }
  std::size_t array(const Pointer& p, const std::string& what) const {
    const json& v = at(p);
    if (!v.is_array()) fail(p, what + " must be an array");
    return v.size();
  }
  // Distinct, non-empty names.
  std::vector<std::string> names(const Pointer& p, const std::string& what) const {
    const std::size_t n = array(p, what);
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < n; ++i) {
      std::string name = string(p / i, what + " entries");
      if (name.empty()) fail(p / i, what + " entries must not be empty");
      if (!seen.insert(name).second) fail(p / i, "duplicate name \"" + name + "\" in " + what);
      out.push_back(std::move(name));
    }
    return out;
  }
  // Numbers, exactly `size` of them (the count of `of`).
  Eigen::VectorXd vector(const Pointer& p, const std::string& what, std::size_t size,
                         const std::string& of) const {
    const std::size_t n = array(p, what);
    if (n != size) {
      fail(p, what + " has " + std::to_string(n) + " values but the graph has " +
                  std::to_string(size) + " " + of);
    }
    Eigen::VectorXd out(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i)
      out[static_cast<Eigen::Index>(i)] = number(p / i, what + " values");
    return out;
  }
  Origin origin(const Pointer& p, const std::string& what) const {
    const std::string s = string(p, what);
    if (s == "offline") return Origin::Offline;
    if (s == "online") return Origin::Online;
    fail(p, what + " must be \"offline\" or \"online\", not \"" + s + "\"");
  }

 private:
  const JsonDocument& doc_;
};

void read_header(const Reader& r) {
  const Pointer root;
  if (!r.at(root).is_object()) r.fail(root, "a graph file must hold a JSON object");
  if (!r.at(root).contains("format")) r.fail(root, "not a sensegraph graph file: no \"format\"");
  const std::string format = r.string(root / "format", "\"format\"");
  if (format != kGraphFileFormat) {
    r.fail(root / "format", "not a sensegraph graph file: format is \"" + format +
                                "\", expected \"" + std::string(kGraphFileFormat) + "\"");
  }
  if (!r.at(root).contains("version")) r.fail(root, "graph file has no \"version\"");
  const std::int64_t version = r.integer(root / "version", "\"version\"", 1);
  if (version > kGraphFileVersion) {
    r.fail(root / "version", "graph file version " + std::to_string(version) +
                                 " is newer than this sensegraph reads (version " +
                                 std::to_string(kGraphFileVersion) +
                                 "); update sensegraph to read this file");
  }
  r.object(root, {"format", "version", "metadata", "nodes", "edges"}, "the graph file");
}

GraphMetadata read_metadata(const Reader& r) {
  const Pointer p = Pointer("/metadata");
  r.object(
      p,
      {"motion", "robot", "joint_names", "fsr_names", "encoder_sigma", "fsr_sigma", "time_scale",
       "delta", "period", "sample_period", "dwell_bin_width", "executions", "pruned", "start_rpy"},
      "\"metadata\"");
  GraphMetadata m;
  m.motion_name = r.string(p / "motion", "\"motion\"");
  m.robot_name = r.string(p / "robot", "\"robot\"");
  m.joint_names = r.names(p / "joint_names", "\"joint_names\"");
  if (m.joint_names.empty()) r.fail(p / "joint_names", "\"joint_names\" must not be empty");
  m.fsr_names = r.names(p / "fsr_names", "\"fsr_names\"");
  m.encoder_sigma =
      r.vector(p / "encoder_sigma", "\"encoder_sigma\"", m.joint_names.size(), "joints");
  m.fsr_sigma = r.vector(p / "fsr_sigma", "\"fsr_sigma\"", m.fsr_names.size(), "FSRs");
  for (std::size_t i = 0; i < m.joint_names.size(); ++i)
    r.positive(p / "encoder_sigma" / i, "encoder sigma");
  for (std::size_t i = 0; i < m.fsr_names.size(); ++i) r.positive(p / "fsr_sigma" / i, "FSR sigma");
  m.time_scale = r.positive(p / "time_scale", "\"time_scale\"");
  m.Delta = r.positive(p / "delta", "\"delta\"");
  m.period = r.number(p / "period", "\"period\"");
  if (m.period < 0.0) r.fail(p / "period", "\"period\" must be >= 0 (0: not periodic)");
  m.sample_period = r.positive(p / "sample_period", "\"sample_period\"");
  m.dwell_bin_width = r.positive(p / "dwell_bin_width", "\"dwell_bin_width\"");
  m.executions = static_cast<int>(r.integer(p / "executions", "\"executions\"", 0, INT_MAX));
  m.pruned = r.boolean(p / "pruned", "\"pruned\"");
  if (r.at(p).contains("start_rpy"))
    m.start_rpy = r.vector(p / "start_rpy", "\"start_rpy\"", 3, "angles");
  return m;
}

void read_nodes(const Reader& r, MotionGraph& g) {
  const Pointer list("/nodes");
  const std::size_t n = r.array(list, "\"nodes\"");
  const GraphMetadata& m = g.metadata();
  for (std::size_t i = 0; i < n; ++i) {
    const Pointer p = list / i;
    const std::string what = "node " + std::to_string(i);
    r.object(p, {"id", "time", "angles", "forces", "created_at", "execution", "origin", "visits"},
             what);
    const std::int64_t id = r.integer(p / "id", what + " \"id\"", 0);
    if (static_cast<std::size_t>(id) != i) {
      r.fail(p / "id", what + " has id " + std::to_string(id) +
                           "; nodes must be listed in creation order, ids 0, 1, 2, ...");
    }
    SensoryState s;
    s.time = r.number(p / "time", what + " \"time\"");
    if (s.time < 0.0 || (m.period > 0.0 && s.time >= m.period)) {
      r.fail(p / "time", what + " time must lie in [0, period)");
    }
    s.angles = r.vector(p / "angles", what + " \"angles\"", m.joint_names.size(), "joints");
    s.forces = r.vector(p / "forces", what + " \"forces\"", m.fsr_names.size(), "FSRs");
    const double created_at = r.number(p / "created_at", what + " \"created_at\"");
    const auto execution = r.integer(p / "execution", what + " \"execution\"", 0, INT_MAX);
    const Origin origin = r.origin(p / "origin", what + " \"origin\"");
    const NodeId added = g.add_node(s, created_at, static_cast<int>(execution), origin);
    g.node(added).visits = r.integer(p / "visits", what + " \"visits\"", 0);
  }
}

void read_edges(const Reader& r, MotionGraph& g) {
  const Pointer list("/edges");
  const std::size_t n = r.array(list, "\"edges\"");
  for (std::size_t i = 0; i < n; ++i) {
    const Pointer p = list / i;
    const std::string what = "edge " + std::to_string(i);
    r.object(p, {"from", "to", "weight", "origin", "dwell"}, what);
    NodeId ends[2];
    const char* keys[2] = {"from", "to"};
    for (int k = 0; k < 2; ++k) {
      const auto id = r.integer(p / keys[k], what + " \"" + keys[k] + "\"", 0);
      if (static_cast<std::size_t>(id) >= g.node_count()) {
        r.fail(p / keys[k], what + " refers to node " + std::to_string(id) +
                                ", but the graph has " + std::to_string(g.node_count()) + " nodes");
      }
      ends[k] = static_cast<NodeId>(id);
    }
    if (ends[0] == ends[1]) r.fail(p, what + " is a self loop on node " + std::to_string(ends[0]));
    if (const auto dup = g.find_edge(ends[0], ends[1])) {
      r.fail(p, what + " repeats edge " + std::to_string(*dup) + " (" + std::to_string(ends[0]) +
                    " -> " + std::to_string(ends[1]) + ")");
    }
    if (g.metadata().pruned && !g.out_edges(ends[0]).empty()) {
      r.fail(p, what + " is a second out-edge of node " + std::to_string(ends[0]) +
                    " in a graph marked pruned");
    }
    const std::int64_t weight = r.integer(p / "weight", what + " \"weight\"", 0);
    const Origin origin = r.origin(p / "origin", what + " \"origin\"");
    const EdgeId e = g.add_edge(ends[0], ends[1], origin);
    Edge& edge = g.edge(e);
    edge.weight = weight;

    const Pointer dp = p / "dwell";
    const std::size_t bins = r.array(dp, what + " \"dwell\"");
    std::int64_t previous = -1;
    std::int64_t total = 0;
    for (std::size_t b = 0; b < bins; ++b) {
      const Pointer bp = dp / b;
      if (r.array(bp, what + " dwell entries") != 2) {
        r.fail(bp, what + " dwell entries must be [bin, count] pairs");
      }
      const std::int64_t bin = r.integer(bp / 0, what + " dwell bin", 0);
      const std::int64_t count = r.integer(bp / 1, what + " dwell count", 1);
      if (bin <= previous) r.fail(bp, what + " dwell bins must be strictly increasing");
      previous = bin;
      // Counts up to INT64_MAX each are valid on their own; their sum must not overflow.
      if (count > INT64_MAX - total) {
        r.fail(bp, what + " dwell counts add up to more than " + std::to_string(INT64_MAX));
      }
      total += count;
      edge.dwell.add(bin, count);
    }
    if (total != weight) {
      r.fail(dp, what + " dwell counts add up to " + std::to_string(total) + " but the weight is " +
                     std::to_string(weight));
    }
    if (g.metadata().pruned && bins > 1) {
      r.fail(dp, what + " has " + std::to_string(bins) +
                     " dwell bins in a graph marked pruned (only the mode is kept)");
    }
  }
}

struct RobotNames {
  const std::vector<std::string>& joints;
  const std::vector<std::string>& fsrs;
};

// robot: also check, right after the metadata, that the graph was recorded on this robot, so
// that a graph of another robot is named as such at its "joint_names" line rather than being
// read to the end first.
MotionGraph graph_from_document(const JsonDocument& doc, const RobotNames* robot = nullptr) {
  const Reader reader(doc);
  read_header(reader);
  MotionGraph graph(read_metadata(reader));
  if (robot) {
    if (const auto m = graph_robot_mismatch(graph.metadata(), robot->joints, robot->fsrs)) {
      Pointer at = Pointer("/metadata") / m->field;
      if (m->index) at /= *m->index;
      doc.fail(at, m->reason);
    }
  }
  read_nodes(reader, graph);
  read_edges(reader, graph);
  return graph;
}

}  // namespace

MotionGraph graph_from_json(std::string_view text, const std::string& file_label) {
  return graph_from_document(JsonDocument::parse(text, file_label));
}

MotionGraph load_graph(const std::string& path) {
  return graph_from_document(JsonDocument::load_file(path));
}

MotionGraph load_graph_for_robot(const std::string& path,
                                 const std::vector<std::string>& joint_names,
                                 const std::vector<std::string>& fsr_names) {
  const RobotNames robot{joint_names, fsr_names};
  return graph_from_document(JsonDocument::load_file(path), &robot);
}

}  // namespace sg
