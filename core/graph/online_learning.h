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
// robot learns (cap = infinity: no cap, score = w_off + w_on). A graph never learnt on has
// w_on = 0 everywhere: score = w_j, the paper's rule.
//
// The learning rule (LearnRule, docs/interpretation.md "Online learning: a rule with a
// reward") decides which of the trace's transitions are learnt:
//  - Count: all of them, as above: the graph learns what the robot did.
//  - Progress: only the transitions around which the robot went forward: a transition counts
//    when the forward progress the caller measured around it (TraceProgress) is above
//    kProgressThresholdM; an Online node is kept only when a counted transition enters or
//    leaves it. Progress is not a sensor of the graph: it is a reward from outside (the
//    simulation's centre of mass here, odometry on a robot), passed in as data.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "core/graph/motion_graph.h"
#include "core/graph/replay_trace.h"
#include "core/graph/virtual_time_rule.h"

namespace sg {

// Chosen on the training seeds 1-5 among 0, 0.5 and no cap (docs/future_work.md, section 1;
// docs/interpretation.md "Online learning: the rule and the cap chosen"): no cap, the online
// counts simply added at offline nodes (the differences were within the seeds' spread).
inline constexpr double kDefaultOnlineShareCap = std::numeric_limits<double>::infinity();

// The Progress rule's threshold (metres of progress around a transition), fixed before any
// experiment: any forward progress at all.
inline constexpr double kProgressThresholdM = 0.0;

// "count", "progress" (the graph file's "online_rule", --learn-rule).
std::string_view learn_rule_name(LearnRule rule);
std::optional<LearnRule> learn_rule_from_name(std::string_view name);

// The reward of the Progress rule: per transition of a trace (ReplayTrace::transitions(), in
// order), the forward progress in metres the robot made around it.
struct TraceProgress {
  std::vector<TraceTransition> transitions;
  std::vector<double> progress_m;
};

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
// The Count rule. Also throws when played was learnt with another rule (online_rule).
MotionGraph learn_from_trace(const MotionGraph& played, const MotionGraph& trace);

// The Progress rule: learn_from_trace(played, credited_trace(played, trace, progress)), the
// result marked online_rule Progress.
MotionGraph learn_from_trace(const MotionGraph& played, const MotionGraph& trace,
                             const TraceProgress& progress);

// The trace as if only its transitions with progress_m > kProgressThresholdM had been
// recorded: the nodes and edges of played kept (in order, counts of the counted transitions
// only), the Online nodes no counted transition touches and the Online edges none took
// dropped (the rest renumbered in order). A kept edge's dwell histogram holds its counted
// traversals; its shape keeps the mean over all its traversals (the trace does not keep them
// apart), counted as many times as it was credited. Throws std::invalid_argument when the
// sizes differ or a transition names an edge the trace does not have.
MotionGraph credited_trace(const MotionGraph& played, const MotionGraph& trace,
                           const TraceProgress& progress);

}  // namespace sg
