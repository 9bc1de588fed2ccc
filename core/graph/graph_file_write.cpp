#include <nlohmann/json.hpp>

#include "core/graph/graph_file.h"
#include "core/graph/online_learning.h"
#include "keyframes/io/atomic_file.h"

namespace sg {

namespace {

using ordered_json = nlohmann::ordered_json;

ordered_json to_array(const Eigen::VectorXd& v) {
  ordered_json a = ordered_json::array();
  for (double x : v) a.push_back(x);
  return a;
}

const char* origin_name(Origin o) {
  return o == Origin::Offline ? "offline" : "online";
}

ordered_json metadata_json(const GraphMetadata& m) {
  ordered_json j;
  j["motion"] = m.motion_name;
  j["robot"] = m.robot_name;
  j["joint_names"] = m.joint_names;
  j["fsr_names"] = m.fsr_names;
  j["encoder_sigma"] = to_array(m.encoder_sigma);
  j["fsr_sigma"] = to_array(m.fsr_sigma);
  j["time_scale"] = m.time_scale;
  j["delta"] = m.Delta;
  j["period"] = m.period;
  j["sample_period"] = m.sample_period;
  j["dwell_bin_width"] = m.dwell_bin_width;
  j["executions"] = m.executions;
  j["pruned"] = m.pruned;
  if (m.online_episodes > 0) {
    j["online_episodes"] = m.online_episodes;
    j["online_rule"] = std::string(learn_rule_name(m.online_rule));
  }
  j["start_rpy"] = {m.start_rpy.x(), m.start_rpy.y(), m.start_rpy.z()};
  return j;
}

ordered_json node_json(const Node& n) {
  ordered_json j;
  j["id"] = n.id;
  j["time"] = n.time;
  j["angles"] = to_array(n.angles);
  if (n.commanded.size() > 0) j["commanded"] = to_array(n.commanded);
  j["forces"] = to_array(n.forces);
  j["created_at"] = n.created_at;
  j["execution"] = n.execution;
  j["origin"] = origin_name(n.origin);
  j["visits"] = n.visits;
  return j;
}

ordered_json edge_json(const Edge& e) {
  ordered_json j;
  j["from"] = e.from;
  j["to"] = e.to;
  j["weight"] = e.weight;
  if (e.online_weight > 0) j["online_weight"] = e.online_weight;
  j["origin"] = origin_name(e.origin);
  ordered_json bins = ordered_json::array();
  for (const auto& [bin, count] : e.dwell.bins()) bins.push_back({bin, count});
  j["dwell"] = bins;
  if (!e.shape.empty()) {
    ordered_json offsets = ordered_json::array();
    for (Eigen::Index k = 0; k < e.shape.offsets().cols(); ++k)
      offsets.push_back(to_array(e.shape.offsets().col(k)));
    j["shape"] = {{"count", e.shape.count()}, {"offsets", offsets}};
  }
  return j;
}

// Writes a list with one compact element per line.
template <class Items, class ToJson>
void append_list(std::string& out, const char* key, const Items& items, ToJson to_json, bool last) {
  out += "  \"";
  out += key;
  out += "\": [";
  bool first = true;
  for (const auto& item : items) {
    out += first ? "\n    " : ",\n    ";
    out += to_json(item).dump();
    first = false;
  }
  out += first ? "]" : "\n  ]";
  out += last ? "\n" : ",\n";
}

}  // namespace

std::string graph_to_json(const MotionGraph& graph) {
  std::string out = "{\n";
  out += "  \"format\": " + ordered_json(std::string(kGraphFileFormat)).dump() + ",\n";
  out += "  \"version\": " + std::to_string(kGraphFileVersion) + ",\n";
  out += "  \"metadata\": {";
  bool first = true;
  const ordered_json metadata = metadata_json(graph.metadata());  // must outlive items()
  for (const auto& [key, value] : metadata.items()) {
    out += first ? "\n    " : ",\n    ";
    out += ordered_json(key).dump() + ": " + value.dump();
    first = false;
  }
  out += "\n  },\n";
  append_list(out, "nodes", graph.nodes(), node_json, false);
  append_list(out, "edges", graph.edges(), edge_json, true);
  out += "}\n";
  return out;
}

void save_graph(const MotionGraph& graph, const std::string& path) {
  write_file_atomically(path, graph_to_json(graph));
}

}  // namespace sg
