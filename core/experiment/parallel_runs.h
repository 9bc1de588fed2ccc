// Independent runs on several threads. Each job carries its own seed, so results do not depend
// on the number of threads or on which thread ran which job (every Simulation has its own ODE
// random state, core/sim/ode_runtime.h); results come back in submission order.
#pragma once

#include <functional>
#include <vector>

namespace sg {

template <typename Result>
using Job = std::function<Result()>;

// Runs jobs on `threads` threads (at least 1). progress(done, total) is called after each job
// from the thread that finished it, one call at a time.
template <typename Result>
std::vector<Result> run_in_parallel(const std::vector<Job<Result>>& jobs, int threads,
                                    const std::function<void(int, int)>& progress = {});

// The machine's hardware threads (at least 1).
int available_threads();

}  // namespace sg

#include "core/experiment/parallel_runs_impl.h"
