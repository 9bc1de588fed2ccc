// The reward of online learning's Progress rule (core/graph/online_learning.h, LearnRule):
// how far the robot went forward around each transition a learning replay's trace recorded.
// It is measured on the simulation's centre of mass, which the graph never senses: a reward
// from outside, as odometry would be on a robot, handed to core/graph as data.
#pragma once

#include <vector>

#include "core/experiment/run_result.h"
#include "core/graph/replay_trace.h"

namespace sg {

// The window the reward is measured over when the motion has no period (s).
inline constexpr double kProgressWindowAperiodic = 1.0;

// The centre of mass's x (the crawl direction, as RunResult::forward_progress_m) at the
// player's clock t: run.com_start at t <= 0, else the trajectory sample at t (the meter's
// sample k is taken after the step that ends at (k + 1) * sample_period_s), clamped to the
// run. Needs the trajectory (RunOptions::keep_trajectory).
double com_x_at(const RunResult& run, double t);

// Per transition, the forward progress (m) over [clock - window/2, clock + window/2], the
// window clamped to the run: one motion period centred on the transition, so the reward looks
// at the crawl cycle around it and not at the sway within one stay.
std::vector<double> progress_around(const RunResult& run,
                                    const std::vector<TraceTransition>& transitions,
                                    double window_s);

}  // namespace sg
