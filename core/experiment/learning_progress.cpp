#include "core/experiment/learning_progress.h"

#include <algorithm>
#include <cmath>

namespace sg {

double com_x_at(const RunResult& run, double t) {
  const auto& com = run.com_trajectory;
  if (t <= 0.0 || com.empty() || !(run.sample_period_s > 0.0)) return run.com_start.x();
  const long k = std::lround(t / run.sample_period_s) - 1;
  if (k < 0) return run.com_start.x();
  return com[static_cast<std::size_t>(std::min<long>(k, static_cast<long>(com.size()) - 1))].x();
}

std::vector<double> progress_around(const RunResult& run,
                                    const std::vector<TraceTransition>& transitions,
                                    double window_s) {
  std::vector<double> out;
  out.reserve(transitions.size());
  for (const TraceTransition& t : transitions)
    out.push_back(com_x_at(run, t.clock + window_s / 2) - com_x_at(run, t.clock - window_s / 2));
  return out;
}

}  // namespace sg
