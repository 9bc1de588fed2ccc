// The paper's performance measures (Sec. III): the crawling velocity v(t) built from
// centre-of-mass averages over two consecutive windows of T = 4 s, its mean over a run, and
// the variance of the torso roll angle.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <vector>

namespace sg {

// v(t) = || mean X over [t-T, t]  -  mean X over [t-2T, t-T] || / T.
// The paper writes the integrals over each window divided by T once, which is a displacement
// (m), not a velocity; dividing the window means' difference by T makes it cm/s as the paper
// reports (docs/interpretation.md). Defined from t = 2T on.
constexpr double kVelocityWindow = 4.0;  // T, s: the paper's window for v(t)

class VelocityMeter {
 public:
  // sample_period: spacing of the COM samples given to add(); window: T. keep_history: keep
  // v of every sample for the v(t) plots (800 bytes per simulated second at 10 ms); without
  // it memory stays flat however long the run (the soak, hours of replay).
  explicit VelocityMeter(double sample_period, double window = kVelocityWindow,
                         bool keep_history = true);

  void add(const Eigen::Vector3d& com);
  // v at the latest sample, m/s; NaN until 2T of samples exist.
  double current() const;
  // Mean of v over all samples from 2T on (m/s); NaN if the run is shorter than 2T.
  double mean() const;
  // v per sample from 2T, m/s; empty unless keep_history.
  const std::vector<double>& history() const { return history_; }
  double window() const { return window_; }
  double sample_period() const { return period_; }

 private:
  double period_, window_;
  int n_window_;
  // Prefix sums of the last 2T of COM samples (older ones are dropped: memory stays flat).
  std::deque<Eigen::Vector3d> prefix_;
  bool keep_history_;
  std::vector<double> history_;
  double sum_ = 0;  // of v from 2T on, for mean() with or without the history
  long count_ = 0;
};

// Running mean and variance (Welford), for the torso roll angle.
class RunningVariance {
 public:
  void add(double x);
  double mean() const { return mean_; }
  double variance() const;  // population variance; NaN when empty
  long count() const { return n_; }

 private:
  long n_ = 0;
  double mean_ = 0, m2_ = 0;
};

}  // namespace sg
