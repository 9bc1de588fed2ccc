// Online learning without forgetting (issue 16, item 1; Sec. IV): a learning replay plays the
// full graph (no pruning) and folds what it met into it (core/graph/online_learning.h); the
// study repeats that for episodes in a row on each condition and seed, then replays every
// learnt graph on flat ground beside the unlearnt one (the forgetting check).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/experiment/graph_runs.h"
#include "core/graph/motion_graph.h"
#include "core/graph/online_learning.h"
#include "core/robot/robot_model.h"

namespace sg {

struct LearningReplay {
  ReplayResult replay;  // its run and trace
  MotionGraph learned;  // the graph played, unchanged when the run blew up
  long nodes_added = 0, edges_added = 0;
};

// One replay of `graph` as it is (a pruned file is played pruned; the study and `replay
// --learn` pass the full graph) that learns. The player keeps its trace with the targets it
// sent (PlayerParams::trace_commands); options.player's online_share_cap is the protection
// rule's cap. rule: what is learnt (LearnRule); Progress keeps the run's centre-of-mass
// trajectory and credits each transition with the progress over one motion period around it
// (learning_progress.h). A run that blew up learns nothing: its states are the blow-up's.
LearningReplay learning_replay(const RobotModel& robot, const MotionGraph& graph,
                               const Condition& condition, const SimConfig& config,
                               RunOptions run_options, ReplayOptions options = {},
                               LearnRule rule = LearnRule::Count);

struct LearnChain;

struct LearnStudyOptions {
  std::vector<std::string> conditions{"friction=0.1", "slope=20", "rough"};
  std::string check_condition = "flat";  // where forgetting is looked for
  std::vector<std::uint64_t> seeds{101, 102, 103, 104, 105};
  int episodes = 10;
  double duration = 60;                              // s per episode
  double online_share_cap = kDefaultOnlineShareCap;  // infinity: no cap
  LearnRule rule = LearnRule::Count;
  int threads = 1;
  // Called with each condition and seed's episodes as soon as they are done (from the thread
  // that ran them, possibly several at once): what a long study shows before its table.
  std::function<void(const LearnChain&)> on_chain;
};

struct LearnEpisode {
  double velocity_cm_s = 0;  // RunResult::mean_velocity_cm_s
  double progress_m = 0;     // RunResult::forward_progress_m
  bool ok = true;
  long nodes = 0, edges = 0;  // of the graph played in this episode
  long nodes_added = 0, edges_added = 0;
  double edge_share = 0;  // decisions that took an edge
};

// One condition and seed: the episodes in order, then the learnt graph on the check condition.
struct LearnChain {
  std::string condition;
  std::uint64_t seed = 0;
  std::vector<LearnEpisode> episodes;
  LearnEpisode check;  // the graph after the last episode, on options.check_condition
  std::string error;   // the first run that blew up, if any
};

struct LearnStudy {
  LearnStudyOptions options;
  std::vector<LearnChain> chains;        // condition-major, seeds in order
  std::vector<LearnEpisode> check_base;  // the unlearnt graph on the check condition, per seed
};

// offline: the full (unpruned) graph recorded offline. Throws InputError for a bad condition.
LearnStudy run_learn_study(const RobotModel& robot, const MotionGraph& offline,
                           const LearnStudyOptions& options,
                           const std::function<void(int, int)>& progress = {});

// Means over seeds: the table (Markdown) and everything as CSV (one row per run).
std::string learn_study_markdown(const LearnStudy& study);
std::string learn_study_csv(const LearnStudy& study);

}  // namespace sg
