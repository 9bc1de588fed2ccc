// The time spent on an edge's tail node before the transition was taken (Sec. II-A: "a
// histogram of the time spent on node n_A before taking the transition between node n_A and
// node n_B"). Replay moves the servo targets over the histogram's mode (Sec. II-B).
//
// Bin k holds durations in [(k - 1/2) w, (k + 1/2) w) for bin width w, so with w equal to the
// sample period a dwell of exactly k samples lands in bin k however the clock's rounding
// falls, and the mode is a whole number of samples.
#pragma once

#include <cstdint>
#include <map>

namespace sg {

class DwellHistogram {
 public:
  // bin_width in seconds, finite and > 0.
  explicit DwellHistogram(double bin_width);

  double bin_width() const { return bin_width_; }
  bool empty() const { return bins_.empty(); }
  // Sum of all counts: the number of recorded transitions.
  std::int64_t total() const;
  // Bin index -> count (> 0), in increasing bin order.
  const std::map<std::int64_t, std::int64_t>& bins() const { return bins_; }

  // Records one dwell (seconds, >= 0; negative values are clamped to 0).
  void record(double dwell);
  // Adds count (> 0) to bin k (>= 0); what loading a file and pruning use.
  void add(std::int64_t bin, std::int64_t count);

  // Bin of the most frequent dwell; ties go to the shorter dwell, so that when two durations
  // are equally common replay does not slow the motion down. Throws std::logic_error if empty.
  std::int64_t mode_bin() const;
  // The mode as a duration: mode_bin() * bin_width().
  double mode() const;

  bool operator==(const DwellHistogram&) const = default;

 private:
  double bin_width_;
  std::map<std::int64_t, std::int64_t> bins_;
};

}  // namespace sg
