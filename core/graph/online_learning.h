// Online learning without forgetting (Sec. IV: "avoiding the graph pruning and updating the
// graph structure during the on-line phase. However ... care must be taken not to 'forget'").
//
// A learning replay plays the full graph and keeps its trace (replay_trace.h): the same
// GraphRecorder that built the graph offline, with origin Online, so the states that match no
// node within Delta become Online nodes exactly as recording makes nodes, and every transition
// is counted. learn_from_trace() folds that trace into the graph:
//  - Online nodes of the trace are appended (their motor command, Node::commanded, is the
//    servo targets the player was sending when it met the state: PlayerParams::trace_commands);
//  - an Online edge gets its online count as weight, its online dwell histogram and shape;
//  - an Offline edge taken online keeps its weight w_j and dwell histogram as recorded; the
//    count of online traversals goes to Edge::online_weight, apart.
//
// The protection rule (docs/interpretation.md "Online learning"): the player matches a state
// to the nearest Offline node when one is within Delta, so Online nodes only extend the graph
// where the offline one does not reach; and at a node the edge score is
//
//   score(e) = w_off(e) + min(w_on(e), cap * W_off(c))      when W_off(c) > 0
//   score(e) = w_on(e)                                      otherwise (an Online node)
//
// with w_off the recorded weight, w_on the online count, W_off(c) the sum of the recorded
// weights of c's out-edges and cap the online share cap: online experience can move the
// choice among c's edges by at most cap times what the recording saw there, however long the
// robot learns. A graph never learnt on has w_on = 0 everywhere: score = w_j, the paper's rule.
#pragma once

#include <cstdint>
#include <optional>

#include "core/graph/motion_graph.h"
#include "core/graph/virtual_time_rule.h"

namespace sg {

// Fixed before any experiment, not chosen from one (docs/future_work.md, section 1): online
// experience may move a choice by at most half of what the recording saw at that node.
inline constexpr double kDefaultOnlineShareCap = 0.5;

// w_off(e) and w_on(e) above.
std::int64_t offline_count(const Edge& e);
std::int64_t online_count(const Edge& e);
// W_off(c).
std::int64_t offline_out_weight(const MotionGraph& graph, NodeId id);
// score(e) above, for an out-edge of its tail.
double protected_edge_score(const MotionGraph& graph, const Edge& e, double cap);

// arg max of score(e) over the node's out-edges with a positive score whose head is later than
// t_star (ties: the edge created first). With no online counts this is
// heaviest_later_out_edge().
std::optional<EdgeId> protected_later_out_edge(const MotionGraph& graph, NodeId id, double t_star,
                                               const VirtualTimeRule& rule, double cap);

// The graph after a learning replay: `played` plus what its trace (make_trace_graph(played),
// then recorded online) met, as described above; one more online episode; never pruned.
// Throws std::invalid_argument when trace is not a trace of played (fewer nodes or edges, or
// nodes and edges that differ in their ends).
MotionGraph learn_from_trace(const MotionGraph& played, const MotionGraph& trace);

}  // namespace sg
