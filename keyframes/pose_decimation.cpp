#include "keyframes/pose_decimation.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sg {

namespace {

// Deviation of sample i from the line between samples a and b.
double deviation(const std::vector<double>& times, const std::vector<std::vector<double>>& rows,
                 std::size_t a, std::size_t b, std::size_t i) {
  const double s = (times[i] - times[a]) / (times[b] - times[a]);
  double worst = 0;
  for (std::size_t v = 0; v < rows[i].size(); ++v) {
    const double line = rows[a][v] + s * (rows[b][v] - rows[a][v]);
    worst = std::max(worst, std::fabs(rows[i][v] - line));
  }
  return worst;
}

}  // namespace

Decimation decimate_samples(const std::vector<double>& times,
                            const std::vector<std::vector<double>>& rows, double tolerance) {
  Decimation result;
  if (times.empty()) return result;
  std::vector<bool> keep(times.size(), false);
  keep.front() = keep.back() = true;
  // An explicit stack: a recursion as deep as a long recording could overflow.
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  if (times.size() > 2) spans.emplace_back(0, times.size() - 1);
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    std::size_t worst_at = a;
    double worst = -1;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = deviation(times, rows, a, b, i);
      if (d > worst) {
        worst = d;
        worst_at = i;
      }
    }
    if (worst <= tolerance) {
      result.max_error = std::max(result.max_error, worst);
      continue;
    }
    keep[worst_at] = true;
    if (worst_at - a > 1) spans.emplace_back(a, worst_at);
    if (b - worst_at > 1) spans.emplace_back(worst_at, b);
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (keep[i]) result.kept.push_back(i);
  }
  return result;
}

}  // namespace sg
