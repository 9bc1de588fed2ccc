// The graph file: JSON, versioned, with everything needed to replay the motion on the robot it
// was recorded on. Node centres are not stored: they are recomputed from the raw angles,
// forces and time with the stored sigmas and time scale, so a file cannot hold centres that
// disagree with its own normalisation.
//
//   {
//     "format": "sensegraph-graph", "version": 5,
//     "metadata": {motion, robot, joint_names, fsr_names, encoder_sigma, fsr_sigma,
//                  time_scale, delta, period, sample_period, dwell_bin_width, executions,
//                  pruned, start_rpy, [online_episodes, online_rule]},
//     "nodes": [{id, time, angles, [commanded,] forces, created_at, execution, origin, visits},
//               ...],
//     "edges": [{from, to, weight, [online_weight,] origin, dwell: [[bin, count], ...],
//                [shape: {count, offsets: [[per joint], ...]}]}, ...]
//   }
//
// Version 5 added the metadata's "online_rule" ("count" or "progress", LearnRule), written
// with "online_episodes" (when above 0): the rule the online counts were learnt with. A
// version 4 file learnt on was learnt by counting.
// Version 4 added online learning (online_learning.h): the metadata's optional
// "online_episodes" (replays learnt from) and the Offline edges' optional "online_weight"
// (times replay took them, kept apart from the recorded "weight"); both are written only when
// above 0, so a graph never learnt on differs from version 3 only in its version number.
// Version 2 added the nodes' optional "commanded" servo targets (Node::commanded); version 3
// the edges' optional "shape" (Edge::shape: EdgeShape::kSegments - 1 interior offsets from the
// straight line, one number per joint each, and the traversals averaged). Files of versions 1
// and 2 are still read, without them.
//
// One node or edge per line, so that diffs and error lines point at one element. Writing is
// deterministic and numbers round-trip exactly: save -> load -> save gives the same bytes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/graph/motion_graph.h"

namespace sg {

inline constexpr std::string_view kGraphFileFormat = "sensegraph-graph";
inline constexpr int kGraphFileVersion = 5;

std::string graph_to_json(const MotionGraph& graph);

// Parses and validates; any problem throws InputError(file_label, line, reason): malformed
// JSON, another format or a newer version, missing or wrongly typed fields, non-finite
// numbers, sizes that disagree with the joint and FSR lists, edges to missing nodes, self
// loops, duplicate edges, negative weights, histograms that disagree with their weight.
MotionGraph graph_from_json(std::string_view text, const std::string& file_label);

// Atomic: the file at path is either the old one or the complete new one. Throws
// std::runtime_error when the file cannot be written.
void save_graph(const MotionGraph& graph, const std::string& path);
MotionGraph load_graph(const std::string& path);

// load_graph() for driving a robot with these joints and FSRs: a graph recorded with other
// names, another order or another count throws InputError at the line of the file's
// "joint_names" (or "fsr_names"), with check_compatible()'s reason.
MotionGraph load_graph_for_robot(const std::string& path,
                                 const std::vector<std::string>& joint_names,
                                 const std::vector<std::string>& fsr_names);

// For a graph in memory: throws InputError(file, 0, reason) unless the graph was recorded with
// exactly these joints and FSRs, in this order: a graph from another robot would command the wrong
// servos.
void check_compatible(const MotionGraph& graph, const std::vector<std::string>& joint_names,
                      const std::vector<std::string>& fsr_names, const std::string& file);

}  // namespace sg
