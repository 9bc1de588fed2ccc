#include "core/experiment/metrics.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace sg {

VelocityMeter::VelocityMeter(double sample_period, double window, bool keep_history)
    : period_(sample_period),
      window_(window),
      n_window_(static_cast<int>(std::lround(window / sample_period))),
      keep_history_(keep_history) {
  if (!(sample_period > 0) || n_window_ < 1)
    throw std::invalid_argument("VelocityMeter: bad sample period or window");
  prefix_.push_back(Eigen::Vector3d::Zero());
}

void VelocityMeter::add(const Eigen::Vector3d& com) {
  prefix_.push_back(prefix_.back() + com);
  if (prefix_.size() > static_cast<size_t>(2 * n_window_ + 1)) prefix_.pop_front();
  const double v = current();
  if (std::isnan(v)) return;
  sum_ += v;
  ++count_;
  if (keep_history_) history_.push_back(v);
}

double VelocityMeter::current() const {
  const long n = static_cast<long>(prefix_.size()) - 1;  // samples so far
  if (n < 2L * n_window_) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d recent = (prefix_[n] - prefix_[n - n_window_]) / n_window_;
  const Eigen::Vector3d older = (prefix_[n - n_window_] - prefix_[n - 2 * n_window_]) / n_window_;
  return (recent - older).norm() / window_;
}

double VelocityMeter::mean() const {
  if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
  return sum_ / static_cast<double>(count_);
}

void RunningVariance::add(double x) {
  ++n_;
  const double d = x - mean_;
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (x - mean_);
}

double RunningVariance::variance() const {
  return n_ > 0 ? m2_ / static_cast<double>(n_) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace sg
