#include <climits>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/graph/graph_compatibility.h"
#include "core/graph/graph_file.h"
#include "core/graph/online_learning.h"
#include "keyframes/io/json_document.h"
#include "keyframes/io/json_fields.h"
#include "keyframes/io/number_text.h"

namespace sg {

namespace {

using Pointer = nlohmann::json::json_pointer;

// Every member of the object must be there, and no other.
void require_exactly(const JsonObject& object, const std::vector<std::string>& fields) {
  for (const std::string& field : fields) object.get(field);
  object.allow_only(fields);
}

// Numbers, exactly `size` of them (the count of `of`, e.g. "joints").
Eigen::VectorXd vector(const JsonField& field, std::size_t size, const std::string& of,
                       const NumberRange& range = {}) {
  const JsonArray array = field.array();
  array.expect_size(size, "the graph has " + std::to_string(size) + " " + of);
  const std::vector<double> numbers = array.numbers(range);
  return Eigen::Map<const Eigen::VectorXd>(numbers.data(),
                                           static_cast<Eigen::Index>(numbers.size()));
}

Origin origin(const JsonField& field) {
  const std::string s = field.string();
  if (s == "offline") return Origin::Offline;
  if (s == "online") return Origin::Online;
  field.fail(field.name() + " must be \"offline\" or \"online\", not " + json_quoted(s));
}

struct Header {
  JsonObject root;
  std::int64_t version;
};

Header read_header(const JsonInput& input) {
  const JsonObject root = json_root_object(input, "graph");
  const std::int64_t version =
      check_json_format(root, "graph", kGraphFileFormat, kGraphFileVersion);
  require_exactly(root, {"format", "version", "metadata", "nodes", "edges"});
  return {root, version};
}

// version: the file's; "online_episodes" (optional) came with version 4, "online_rule"
// (with it) with version 5.
GraphMetadata read_metadata(const JsonObject& root, std::int64_t version) {
  const JsonObject p = root.get("metadata").object().in(" in \"metadata\"");
  std::vector<std::string> fields{"motion",        "robot",         "joint_names",     "fsr_names",
                                  "encoder_sigma", "fsr_sigma",     "time_scale",      "delta",
                                  "period",        "sample_period", "dwell_bin_width", "executions",
                                  "pruned",        "start_rpy"};
  if (version >= 4) fields.push_back("online_episodes");
  if (version >= 5) fields.push_back("online_rule");
  p.allow_only(fields);
  for (const std::string& f : fields)
    if (f != "online_episodes" && f != "online_rule") p.get(f);
  GraphMetadata m;
  m.motion_name = p.get("motion").string();
  m.robot_name = p.get("robot").string();
  const JsonArray joints = p.get("joint_names").array();
  m.joint_names = joints.distinct_names();
  if (m.joint_names.empty()) joints.fail("\"joint_names\" must not be empty");
  m.fsr_names = p.get("fsr_names").array().distinct_names();
  m.encoder_sigma =
      vector(p.get("encoder_sigma"), m.joint_names.size(), "joints", NumberRange::positive());
  m.fsr_sigma = vector(p.get("fsr_sigma"), m.fsr_names.size(), "FSRs", NumberRange::positive());
  m.time_scale = p.get("time_scale").number(NumberRange::positive());
  m.Delta = p.get("delta").number(NumberRange::positive());
  const JsonField period = p.get("period");
  m.period = period.number();
  if (m.period < 0.0) {
    period.fail("\"period\" must be >= 0 (0: not periodic), is " + shortest_text(m.period));
  }
  m.sample_period = p.get("sample_period").number(NumberRange::positive());
  m.dwell_bin_width = p.get("dwell_bin_width").number(NumberRange::positive());
  m.executions = static_cast<int>(p.get("executions").integer(0, INT_MAX));
  m.pruned = p.get("pruned").boolean();
  if (const auto rpy = p.find("start_rpy")) m.start_rpy = vector(*rpy, 3, "angles");
  if (const auto episodes = p.find("online_episodes"))
    m.online_episodes = static_cast<int>(episodes->integer(0, INT_MAX));
  if (const auto rule = p.find("online_rule")) {
    const std::optional<LearnRule> r = learn_rule_from_name(rule->string());
    if (!r) rule->fail("\"online_rule\" must be \"count\" or \"progress\"");
    if (m.online_episodes == 0) rule->fail("\"online_rule\" needs \"online_episodes\" above 0");
    m.online_rule = *r;
  } else if (version >= 5 && m.online_episodes > 0) {
    p.get("online_rule");  // fails: a version 5 file learnt on says with which rule
  }
  return m;
}

// version: the file's; "commanded" (optional) came with version 2.
void read_nodes(const JsonObject& root, std::int64_t version, MotionGraph& g) {
  const JsonArray list = root.get("nodes").array();
  const GraphMetadata& m = g.metadata();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string what = "node " + std::to_string(i);
    const JsonObject p = list[i].named(what).object().with_prefix(what + ": ");
    std::vector<std::string> fields{"id",         "time",      "angles", "forces",
                                    "created_at", "execution", "origin", "visits"};
    for (const std::string& f : fields) p.get(f);
    if (version >= 2) fields.push_back("commanded");
    p.allow_only(fields);
    const JsonField id = p.get("id");
    if (static_cast<std::size_t>(id.integer(0)) != i) {
      id.fail("\"id\" is " + id.json().dump() +
              "; nodes must be listed in creation order, ids 0, 1, 2, ...");
    }
    SensoryState s;
    const JsonField time = p.get("time");
    s.time = time.number();
    if (s.time < 0.0 || (m.period > 0.0 && s.time >= m.period)) {
      time.fail("\"time\" must lie in [0, period), is " + shortest_text(s.time));
    }
    s.angles = vector(p.get("angles"), m.joint_names.size(), "joints");
    s.forces = vector(p.get("forces"), m.fsr_names.size(), "FSRs");
    const double created_at = p.get("created_at").number();
    const auto execution = p.get("execution").integer(0, INT_MAX);
    const Origin o = origin(p.get("origin"));
    Eigen::VectorXd commanded;
    if (const auto c = p.find("commanded")) commanded = vector(*c, m.joint_names.size(), "joints");
    const NodeId added = g.add_node(s, created_at, static_cast<int>(execution), o, commanded);
    g.node(added).visits = p.get("visits").integer(0);
  }
}

// An edge's "shape" (version 3): the traversals averaged and the interior offsets, each one
// number per joint.
EdgeShape edge_shape(const JsonField& field, std::size_t joints) {
  const JsonObject p = field.object();
  require_exactly(p, {"count", "offsets"});
  const std::int64_t count = p.get("count").integer(1);
  const JsonArray list = p.get("offsets").array();
  list.expect_size(EdgeShape::kSegments - 1,
                   "a shape has " + std::to_string(EdgeShape::kSegments - 1) + " interior offsets");
  Eigen::MatrixXd offsets(static_cast<Eigen::Index>(joints), EdgeShape::kSegments - 1);
  for (std::size_t k = 0; k < list.size(); ++k)
    offsets.col(static_cast<Eigen::Index>(k)) = vector(list[k], joints, "joints");
  EdgeShape shape;
  shape.set(std::move(offsets), count);
  return shape;
}

// version: the file's; "shape" (optional) came with version 3, "online_weight" (optional, on
// Offline edges) with version 4.
void read_edges(const JsonObject& root, std::int64_t version, MotionGraph& g) {
  const JsonArray list = root.get("edges").array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string what = "edge " + std::to_string(i);
    const JsonObject p = list[i].named(what).object().with_prefix(what + ": ");
    std::vector<std::string> fields{"from", "to", "weight", "origin", "dwell"};
    for (const std::string& f : fields) p.get(f);
    if (version >= 3) fields.push_back("shape");
    if (version >= 4) fields.push_back("online_weight");
    p.allow_only(fields);
    NodeId ends[2];
    const char* keys[2] = {"from", "to"};
    for (int k = 0; k < 2; ++k) {
      const JsonField end = p.get(keys[k]);
      const auto id = end.integer(0);
      if (static_cast<std::size_t>(id) >= g.node_count()) {
        end.fail(end.name() + " refers to node " + std::to_string(id) + ", but the graph has " +
                 std::to_string(g.node_count()) + " nodes");
      }
      ends[k] = static_cast<NodeId>(id);
    }
    if (ends[0] == ends[1]) p.fail("a self loop on node " + std::to_string(ends[0]));
    if (const auto dup = g.find_edge(ends[0], ends[1])) {
      p.fail("repeats edge " + std::to_string(*dup) + " (" + std::to_string(ends[0]) + " -> " +
             std::to_string(ends[1]) + ")");
    }
    if (g.metadata().pruned && !g.out_edges(ends[0]).empty()) {
      p.fail("a second out-edge of node " + std::to_string(ends[0]) + " in a graph marked pruned");
    }
    const std::int64_t weight = p.get("weight").integer(0);
    const Origin o = origin(p.get("origin"));
    const EdgeId e = g.add_edge(ends[0], ends[1], o);
    Edge& edge = g.edge(e);
    edge.weight = weight;
    if (const auto online = p.find("online_weight")) {
      edge.online_weight = online->integer(0);
      if (o == Origin::Online && edge.online_weight > 0)
        online->fail("\"online_weight\" on an online edge (its weight is all online)");
    }

    const JsonArray dwell = p.get("dwell").array();
    std::int64_t previous = -1;
    std::int64_t total = 0;
    for (std::size_t b = 0; b < dwell.size(); ++b) {
      const JsonArray pair = dwell[b].array("a [bin, count] pair");
      if (pair.size() != 2) {
        pair.fail(pair.self().name() + " must be a [bin, count] pair, has " +
                  std::to_string(pair.size()) + " values");
      }
      const std::int64_t bin = pair[0].integer(0);
      const std::int64_t count = pair[1].integer(1);
      if (bin <= previous) pair.fail("dwell bins must be strictly increasing");
      previous = bin;
      // Counts up to INT64_MAX each are valid on their own; their sum must not overflow.
      if (count > INT64_MAX - total) {
        pair.fail("dwell counts add up to more than " + std::to_string(INT64_MAX));
      }
      total += count;
      edge.dwell.add(bin, count);
    }
    if (total != weight) {
      dwell.fail("dwell counts add up to " + std::to_string(total) + " but the weight is " +
                 std::to_string(weight));
    }
    if (g.metadata().pruned && dwell.size() > 1) {
      dwell.fail(std::to_string(dwell.size()) +
                 " dwell bins in a graph marked pruned (only the mode is kept)");
    }
    if (const auto shape = p.find("shape")) {
      edge.shape = edge_shape(*shape, g.metadata().joint_names.size());
      if (edge.shape.count() > weight)
        shape->fail("the shape averages " + std::to_string(edge.shape.count()) +
                    " traversals but the weight is " + std::to_string(weight));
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
  const JsonInput input(doc);
  const auto [root, version] = read_header(input);
  MotionGraph graph(read_metadata(root, version));
  if (robot) {
    if (const auto m = graph_robot_mismatch(graph.metadata(), robot->joints, robot->fsrs)) {
      Pointer at = Pointer("/metadata") / m->field;
      if (m->index) at /= *m->index;
      doc.fail(at, m->reason);
    }
  }
  read_nodes(root, version, graph);
  read_edges(root, version, graph);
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
