#include "core/graph/dwell_histogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sg {

DwellHistogram::DwellHistogram(double bin_width) : bin_width_(bin_width) {
  if (!(bin_width_ > 0.0) || !std::isfinite(bin_width_)) {
    throw std::invalid_argument("DwellHistogram: bin width must be finite and > 0");
  }
}

std::int64_t DwellHistogram::total() const {
  std::int64_t sum = 0;
  for (const auto& [bin, count] : bins_) sum += count;
  return sum;
}

void DwellHistogram::record(double dwell) {
  if (!std::isfinite(dwell)) throw std::invalid_argument("DwellHistogram: dwell is not finite");
  const double bins = std::floor(std::max(0.0, dwell) / bin_width_ + 0.5);
  add(static_cast<std::int64_t>(bins), 1);
}

void DwellHistogram::add(std::int64_t bin, std::int64_t count) {
  if (bin < 0 || count <= 0) {
    throw std::invalid_argument("DwellHistogram: bin must be >= 0 and count > 0");
  }
  bins_[bin] += count;
}

std::int64_t DwellHistogram::mode_bin() const {
  if (bins_.empty()) throw std::logic_error("DwellHistogram: mode of an empty histogram");
  auto best = bins_.begin();
  // Strictly greater: the first (shortest) of equally frequent bins wins.
  for (auto it = bins_.begin(); it != bins_.end(); ++it) {
    if (it->second > best->second) best = it;
  }
  return best->first;
}

double DwellHistogram::mode() const {
  return static_cast<double>(mode_bin()) * bin_width_;
}

}  // namespace sg
