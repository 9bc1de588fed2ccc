// All of the paper's figures for one experiment, into one folder:
//
//   fig2_graph.{png,svg}            the offline graph (Fig. 2)
//   fig3_postures.{png,svg}         part of the graph with postures (Fig. 3), pictures in
//                                   postures/posture_<id>.png beside it
//   fig4_<condition>.{png,svg}      each replay trace on the offline layout (Fig. 4 a-e)
//   velocity_bars.{png,svg}         mean velocity per condition, ours and the paper's
//   velocity_<condition>.{png,svg}  v(t) of the runs of each condition
//   decisions.{png,svg}             the replay's decision shares per condition
//
// Everything is rendered in memory first and then written file by file atomically, so a
// failure while drawing leaves no figure half-written (the posture pictures are written
// before Fig. 3, which reads them, each atomically too). `sensegraph figures` and `sensegraph
// paper` both call write_paper_figures.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/graph/motion_graph.h"
#include "render/decision_shares.h"
#include "render/figure_region.h"
#include "render/graph_figures.h"
#include "render/posture_provider.h"
#include "render/velocity_results.h"

namespace sg {

struct ConditionTrace {
  std::string condition;     // as sensegraph paper names it ("friction=0.1") or a file stem
  const MotionGraph* trace;  // a replay trace of the offline graph
};

// Fig. 3's part of the graph: the transition region between two nodes when `between` is set,
// else the heaviest-edge walk of `steps` edges from `start` (figure_region.h).
struct Fig3Choice {
  std::optional<std::pair<NodeId, NodeId>> between;
  NodeId start = 0;
  int steps = 8;
};

// "friction=0.1" -> "friction_0.1": the part of a file name a condition gets (as
// sensegraph paper names its trace files).
std::string figure_file_stem(const std::string& condition);

// Throws std::invalid_argument with a reason unless trace is a replay trace of graph: its
// first nodes are graph's nodes (same count of offline nodes, same times), every other node
// is Online.
void check_trace_matches(const MotionGraph& graph, const MotionGraph& trace);

// The part of the graph Fig. 3 shows. Throws std::invalid_argument for ids outside the graph
// or a `to` that cannot be reached from `from`.
GraphRegion fig3_region(const MotionGraph& graph, const Fig3Choice& choice);

// The folder write_paper_figures creates for the posture pictures: out_dir/postures. Build the
// PostureProvider to write there (posture_sketch.h) so the SVG of Fig. 3 finds them.
std::string posture_folder(const std::string& out_dir);

// Writes the figures listed above into out_dir (which must exist) and returns the paths
// written, in that order. traces may be empty (no Fig. 4), results null (no velocity plots),
// decisions null (no decision chart), postures empty (Fig. 3 without pictures). Throws
// std::invalid_argument for a trace that does not match graph or a bad Fig3Choice (nothing written
// then), std::runtime_error when a file cannot be written.
std::vector<std::string> write_paper_figures(
    const std::string& out_dir, const MotionGraph& graph, const std::vector<ConditionTrace>& traces,
    const VelocityResults* results, const std::vector<DecisionShares>* decisions,
    const Fig3Choice& fig3, const PostureProvider& postures, const FigureStyle& style = {});

}  // namespace sg
